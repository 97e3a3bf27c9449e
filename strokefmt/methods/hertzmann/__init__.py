"""Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998: layers of
long curved strokes, from the largest brush to the smallest, each layer only where the canvas still differs
from the photo blurred to that brush's scale (path strokes of format 1.2)."""
