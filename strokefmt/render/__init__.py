"""Rendering paintings to images at any resolution (strokes-render).

The painter's algorithm over a premultiplied RGBA canvas in linear light:
stamp brushes (circle, ellipse, rect, line, points, polygon, curve,
texture:NAME) are drawn one after another, anti-aliased, by skia or by the
pure-numpy rasterizer; the partition brushes (cone, legacy, curved) give
every pixel to the stroke of least distance (Haeberli's z-buffered cones,
Kasao and Miyata's Equations 4-9), so no pixel stays unpainted.

Only this subpackage imports the heavy libraries, and only when used.
"""

__all__ = ["output_size", "render"]


def __getattr__(name: str):
    """``render`` and ``output_size`` loaded on first use: importing a light module of this package (the backend
    registry strokes-render's options list) loads no numpy."""
    if name in __all__:
        from strokefmt.render import compose
        return getattr(compose, name)
    raise AttributeError(f"module 'strokefmt.render' has no attribute {name!r}")
