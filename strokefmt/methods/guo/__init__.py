"""Guo et al. 2006, example-based painting: brush libraries, mean-shift regions, grounding, direction fields
from key curves or an example, layered painting and YCbCr fusion."""
