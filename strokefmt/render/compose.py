"""The painter's algorithm: layers, partitions, stamps, background."""

from __future__ import annotations

import math

import numpy as np

from ..errors import StrokeError
from .colour import background_colour, stroke_colours
from .geometry import PARTITION_KINDS, TEXTURE, brush_kinds, to_pixels

#: Largest image rendered without --max-pixels (16 bytes a pixel while rendering).
MAX_PIXELS = 100_000_000
BACKENDS = ("auto", "skia", "numpy")


def output_size(header, *, width=None, height=None, scale=None, dpi: float = 150.0):
    """Pixel size of a render: the canvas's aspect at the requested size.

    With none of ``width``, ``height``, ``scale``: one pixel per canvas unit
    for ``px`` canvases, ``dpi`` for physical units, 1000 pixels on the long
    side for unitless ones.
    """
    given = [v is not None for v in (width, height, scale)]
    if sum(given) > 1:
        raise StrokeError("usage", "give at most one of --width, --height, --scale")
    per_unit = {"px": 1.0, "mm": dpi / 25.4, "cm": dpi / 2.54, "in": dpi, "pt": dpi / 72.0}
    base = per_unit.get(header.units, 1000.0 / max(header.width, header.height))
    if width is not None:
        factor = width / header.width
    elif height is not None:
        factor = height / header.height
    else:
        factor = base * (scale if scale is not None else 1.0)
    w = max(1, int(round(header.width * factor)))
    h = max(1, int(round(header.height * factor)))
    return w, h


def render(painting, width: int, height: int, *, backend: str = "auto", brush: str | None = None,
           background=None, blend: str = "linear", brush_folders=(), region=None,
           max_pixels: int = MAX_PIXELS) -> np.ndarray:
    """Render ``painting`` to a premultiplied RGBA float32 image (height, width, 4).

    Parameters
    ----------
    painting : Painting
    width, height : int
        Output size in pixels; the canvas (or ``region``) is mapped onto it.
    backend : {'auto', 'skia', 'numpy'}
        Who draws the stamp brushes; 'auto' is skia when it imports.
    brush : str, optional
        Draw every stroke with this brush, whatever the file says.
    background : 4 floats, optional
        Replaces the header's background wash (r, g, b, a in sRGB).
    blend : {'linear', 'srgb'}
        Blend in linear light, or on sRGB-encoded values like paint programs.
    brush_folders : sequence of str
        Where texture brushes are looked for.
    region : (x, y, w, h), optional
        The part of the canvas to render (canvas units).

    Returns
    -------
    numpy.ndarray
        Colour premultiplied by alpha, in the blending space.
    """
    if width * height > max_pixels:
        raise StrokeError("usage", f"{width} x {height} is {width * height} pixels, more than the limit of "
                                   f"{max_pixels}; raise it with --max-pixels")
    if backend not in BACKENDS:
        raise StrokeError("usage", f"backend {backend!r}: use one of {', '.join(BACKENDS)}")
    if blend not in ("linear", "srgb"):
        raise StrokeError("usage", f"blend {blend!r}: use linear or srgb")
    header, strokes = painting.header, painting.strokes
    x0, y0, rw, rh = region if region is not None else (0.0, 0.0, header.width, header.height)
    kinds = brush_kinds(header, brush)
    colours = stroke_colours(header, strokes, blend=blend)
    ps = to_pixels(strokes, width / rw, height / rh, colours, kinds, offset=(x0, y0))
    textures = None
    if any(k[0] == TEXTURE for k in kinds):
        from .textures import Textures
        textures = Textures(kinds, folders=brush_folders, blend=blend)
    draw_layer = _stamp_backend(backend)
    canvas = np.empty((height, width, 4), np.float32)
    canvas[:] = background_colour(header, background, blend=blend)
    layers = strokes["layer"] if "layer" in strokes.dtype.names else np.zeros(len(strokes), np.int64)
    is_partition = np.isin(ps.kind, PARTITION_KINDS)
    for layer in np.unique(layers):
        in_layer = layers == layer
        if (in_layer & is_partition).any():
            from .partition import draw_partition
            draw_partition(canvas, ps.select(in_layer & is_partition))
        stamps = ps.select(in_layer & ~is_partition)
        if len(stamps):
            _draw_stamps(canvas, stamps, draw_layer, textures)
    return canvas


def _stamp_backend(backend: str):
    if backend in ("auto", "skia"):
        try:
            from .stamp_skia import draw_layer
            return draw_layer
        except ImportError:
            if backend == "skia":
                raise StrokeError("usage", "the skia backend needs skia-python, which cannot be imported") from None
    return None


def _draw_stamps(canvas, ps, draw_layer, textures):
    """Draw stamps in order: runs of shapes by the backend, textures by numpy."""
    from .stamp_numpy import draw_stamps

    if draw_layer is None:
        draw_stamps(canvas, ps, textures)
        return
    textured = ps.kind == TEXTURE
    # split into runs of textured / untextured strokes, keeping painter's order
    edges = np.flatnonzero(np.diff(textured.astype(np.int8))) + 1
    for run in np.split(np.arange(len(ps)), edges):
        if not len(run):
            continue
        part = ps.select(run)
        if textured[run[0]]:
            draw_stamps(canvas, part, textures)
        else:
            layer = draw_layer(part, canvas.shape[0], canvas.shape[1])
            alpha = layer[..., 3:4]
            canvas *= 1 - alpha
            canvas += layer
