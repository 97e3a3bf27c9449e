"""Haeberli 1990: painting by point-sampling under a jittered grid, the image "spice", recolouring strokes
from an image, and approximation by relaxation."""
