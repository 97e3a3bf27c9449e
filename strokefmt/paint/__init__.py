"""Painting images into strokes (img2strokes): Haeberli's sampling painter
and the image "spice" applied before painting."""
