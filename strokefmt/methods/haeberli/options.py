"""The sampling painter's options (img2strokes --method haeberli), apart from its numpy work so that a tool
can build them without loading it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class SampleOptions:
    """Options of the sampling painter (img2strokes --method haeberli).

    Attributes
    ----------
    spacing : float or None
        Grid spacing in image pixels; default: the image diagonal / 180.
    count : int or None
        Target number of strokes instead of a spacing.
    jitter : float
        Random offset of each grid point, fraction of the spacing.
    size : float or None
        Stroke length, pixels; default 3.5 x spacing.
    size_by_detail : float
        0 keeps sizes constant; 1 makes strokes up to 60 % shorter where the
        detail is greatest.
    detail : float
        Density of the second, finer pass where detail (or ``focus``) is
        high: 0 none, 1 up to one fine stroke per half-spacing cell.
    direction : str
        'gradient' (along edges), 'constant', 'hue' or 'normal' (from
        ``direction_image``).
    angle : float
        The constant direction, and the fallback where edges are too weak.
    blur : float
        Standard deviation (pixels) of the blur before the gradient.
    shape : str
        Brush name.
    area_colour : bool
        Average the colour over the stroke's footprint instead of point
        sampling.
    push, push_radius, saturation, noise, palette : spice (see spice.py).
    background : 4 floats or None
        The wash; default the image's mean colour, lightened.
    seed : int

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique"
    and Figures 4-9.
    """

    spacing: float | None = None
    count: int | None = None
    jitter: float = 1.0
    size: float | None = None
    size_by_detail: float = 0.5
    detail: float = 0.8
    direction: str = "gradient"
    angle: float = 45.0
    blur: float | None = None
    shape: str = "rect"
    area_colour: bool = False
    push: float = 0.0
    push_radius: float = 9.0
    saturation: float = 1.0
    noise: float = 0.0
    palette: int = 0
    background: tuple | None = None
    seed: int = 0
