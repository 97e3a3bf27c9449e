"""Litwinowicz 1997: painted video whose strokes move along the optical flow, added where they thin out and
removed where they crowd (video2strokes)."""
