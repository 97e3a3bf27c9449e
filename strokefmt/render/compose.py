"""The painter's algorithm: layers, partitions, stamps, background."""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.render.colour import background_colour, stroke_colours
from strokefmt.render.geometry import FILL, PARTITION_KINDS, PATH, TEXTURE, brush_kinds, to_pixels

#: Largest image rendered without --max-pixels (16 bytes a pixel while rendering).
MAX_PIXELS = 100_000_000
BACKENDS = ("auto", "compiled", "skia", "numpy")


#: Paper sizes in millimetres (ISO 216 and US), portrait.
PAPER = {"A0": (841, 1189), "A1": (594, 841), "A2": (420, 594), "A3": (297, 420), "A4": (210, 297),
         "A5": (148, 210), "letter": (215.9, 279.4), "legal": (215.9, 355.6), "tabloid": (279.4, 431.8)}


def paper_box(name: str, dpi: float):
    """The pixel box of a paper size at ``dpi`` (portrait)."""
    key = {k.lower(): k for k in PAPER}.get(name.lower())
    if key is None:
        raise StrokeError("usage", f"paper {name!r}: use one of {', '.join(PAPER)}")
    w_mm, h_mm = PAPER[key]
    return int(round(w_mm / 25.4 * dpi)), int(round(h_mm / 25.4 * dpi))


#: Canvas units per inch, for the physical units.
UNITS_PER_INCH = {"mm": 25.4, "cm": 2.54, "in": 1.0, "pt": 72.0}


def print_resolution(header, pixel_width: int, dpi: float, *, dpi_asked: bool) -> float | None:
    """Dots per inch to record in a render of ``pixel_width`` pixels, or None when nothing says.

    A physical canvas (mm, cm, in, pt) prints at its own size, so its
    resolution is the pixels over its width in inches, whatever size was
    asked for; otherwise the ``dpi`` the user gave (--dpi, --paper).
    """
    per_inch = UNITS_PER_INCH.get(header.units)
    if per_inch is not None:
        return pixel_width / (header.width / per_inch)
    return dpi if dpi_asked else None


def output_size(header, *, width=None, height=None, scale=None, dpi: float = 150.0, fit=None):
    """Pixel size of a render: the canvas's aspect at the requested size.

    With none of ``width``, ``height``, ``scale``, ``fit``: one pixel per
    canvas unit for ``px`` canvases, ``dpi`` for physical units, 1000 pixels
    on the long side for unitless ones.  ``fit`` = (w, h): as large as fits
    in that box turned to the canvas's orientation (a sheet of paper).
    """
    given = [v is not None for v in (width, height, scale, fit)]
    if sum(given) > 1:
        raise StrokeError("usage", "give at most one of a width, a height, a scale, a box to fit or a paper size")
    per_unit = {"px": 1.0, "mm": dpi / 25.4, "cm": dpi / 2.54, "in": dpi, "pt": dpi / 72.0}
    base = per_unit.get(header.units, 1000.0 / max(header.width, header.height))
    if fit is not None:
        bw, bh = fit
        if (header.width >= header.height) != (bw >= bh):
            bw, bh = bh, bw
        factor = min(bw / header.width, bh / header.height)
    elif width is not None:
        factor = width / header.width
    elif height is not None:
        factor = height / header.height
    else:
        factor = base * (scale if scale is not None else 1.0)
    w = max(1, int(round(header.width * factor)))
    h = max(1, int(round(header.height * factor)))
    return w, h


def check_pixels(w: int, h: int, limit: int) -> None:
    """Refuse a render of more than ``limit`` pixels (the tool's hint names its option)."""
    if w * h > limit:
        raise StrokeError("usage", f"{w} x {h} is {w * h} pixels, more than the limit of {limit}",
                          option="max-pixels")


def render(painting, width: int, height: int, *, backend: str = "auto", brush: str | None = None,
           background=None, blend: str = "linear", brush_folders=(), ground=None,
           max_pixels: int = MAX_PIXELS) -> np.ndarray:
    """Render ``painting`` to a premultiplied RGBA float32 image (height, width, 4).

    Parameters
    ----------
    painting : Painting
    width, height : int
        Output size in pixels; the canvas is mapped onto it.
    backend : {'auto', 'compiled', 'skia', 'numpy'}
        Who draws the stamp brushes: the compiled C kernels, skia, or numpy; 'auto'
        is the compiled kernel, or skia, or numpy, whichever imports first.
    brush : str, optional
        Draw every stroke with this brush, whatever the file says.
    background : 4 floats, optional
        Replaces the header's background wash (r, g, b, a in sRGB).
    blend : {'linear', 'srgb'}
        Blend in linear light, or on sRGB-encoded values like paint programs.
    brush_folders : sequence of str
        Where texture brushes are looked for.
    ground : (h, w, 3 or 4) array, optional
        An image under the strokes, stretched over the canvas.

    Returns
    -------
    numpy.ndarray
        Colour premultiplied by alpha, in the blending space.
    """
    check_pixels(width, height, max_pixels)
    out = []
    render_bands(painting, width, height, lambda y, rows: out.append(rows), band_rows=height, backend=backend,
                 brush=brush, background=background, blend=blend, brush_folders=brush_folders, ground=ground)
    return out[0]


def _check_options(backend: str, blend: str) -> None:
    if backend not in BACKENDS:
        raise StrokeError("usage", f"backend {backend!r}: use one of {', '.join(BACKENDS)}")
    if blend not in ("linear", "srgb"):
        raise StrokeError("usage", f"blend {blend!r}: use linear or srgb")


def render_pixels(header, ps, kinds, strokes, width, height, *, backend="auto", background=None,
                  blend="linear", row0: int = 0, col0: int = 0, textures=None, ground=None):
    """Render strokes already in pixel space over the pixel window starting at
    (``col0``, ``row0``) (band and tile rendering)."""
    if row0 or col0:
        ps = ps.select(slice(None))
        ps.cy = ps.cy - row0
        ps.cx = ps.cx - col0
        if ps.parts is not None:
            ps.parts = ps.parts.copy()
            ps.parts[:, 1::2] -= row0
            ps.parts[:, 0::2] -= col0
        if ps.paths is not None:
            ps.paths = ps.paths.shifted(col0, row0)
    draw = _stamp_backend(backend)
    canvas = np.empty((height, width, 4), np.float32)
    canvas[:] = background_colour(header, background, blend=blend)
    if ground is not None:
        # the ground image over the wash: its window of rows and columns
        g = ground(row0, col0, height, width)
        alpha = g[..., 3:4]
        canvas *= 1 - alpha
        canvas += g
    layers = strokes["layer"] if "layer" in strokes.dtype.names else np.zeros(len(strokes), np.int64)
    is_partition = np.isin(ps.kind, PARTITION_KINDS)
    on_band = _touches_rows(ps, height, width) | is_partition
    for layer in distinct(layers):
        in_layer = (layers == layer) & on_band
        if (in_layer & is_partition).any():
            from strokefmt.render.partition import draw_partition
            draw_partition(canvas, ps.select(in_layer & is_partition))
        stamps = ps.select(in_layer & ~is_partition)
        if len(stamps):
            _draw_stamps(canvas, stamps, draw, textures)
    return canvas


def distinct(values: np.ndarray) -> np.ndarray:
    """The sorted distinct values (np.unique without its import of numpy.ma, a tenth of a small render's time)."""
    ordered = np.sort(values)
    return ordered[np.concatenate([[True], ordered[1:] != ordered[:-1]])] if len(ordered) else ordered


def resolve_backend(backend: str) -> str:
    """The backend that draws: 'auto' is the compiled kernels, or skia, or numpy, whichever imports first."""
    if backend in ("auto", "compiled"):
        try:
            from strokefmt.render import stamp_compiled  # noqa: F401
            return "compiled"
        except ImportError:
            if backend == "compiled":
                raise StrokeError("usage", "the compiled backend was not built with this installation "
                                           "(strokefmt.kernels): reinstall with a C compiler") from None
    if backend in ("auto", "skia"):
        try:
            import skia  # noqa: F401
            return "skia"
        except ImportError:
            if backend == "skia":
                raise StrokeError("usage", "the skia backend needs skia-python, which cannot be imported") from None
    return "numpy"


def _stamp_backend(backend: str):
    """A function ``draw(canvas, ps)`` compositing stamps in order, or None for numpy."""
    chosen = resolve_backend(backend)
    if chosen == "compiled":
        from strokefmt.render.stamp_compiled import draw
        return draw
    if chosen == "skia":
        from strokefmt.render.stamp_skia import draw_layer

        def draw(canvas, ps):
            layer = draw_layer(ps, canvas.shape[0], canvas.shape[1])
            canvas *= 1 - layer[..., 3:4]
            canvas += layer
        return draw
    return None


def _draw_stamps(canvas, ps, draw, textures):
    """Draw stamps in order: runs of plain shapes by the backend, per-pixel ones by numpy."""
    from strokefmt.render.stamp_numpy import draw_stamps

    if draw is None and not np.isin(ps.kind, (PATH, FILL)).any():
        draw_stamps(canvas, ps, textures)
        return
    # runs of path strokes by the compiled path kernel (or numpy), of plain shapes by the backend, of
    # unshaded textures by the compiled texture kernel (with the compiled backend), of shaded stamps by numpy
    is_path = (ps.kind == PATH) | (ps.kind == FILL)
    group = np.where(is_path, 3, np.where(ps.shade != 0, 2, np.where(ps.kind == TEXTURE, 1, 0)))
    compiled = getattr(draw, "__module__", "").endswith("stamp_compiled")
    edges = np.flatnonzero(np.diff(group)) + 1
    for run in np.split(np.arange(len(ps)), edges):
        if not len(run):
            continue
        part = ps.select(run)
        if group[run[0]] == 3:
            from strokefmt.render.paths import draw_paths
            draw_paths(canvas, part, compiled, textures)
        elif group[run[0]] == 0 and draw is not None:
            draw(canvas, part)
        elif group[run[0]] == 1 and compiled:
            from strokefmt.render.stamp_texture import draw as draw_textures
            draw_textures(canvas, part, textures)
        else:
            draw_stamps(canvas, part, textures)


def _touches_rows(ps, height, width=None):
    """Stamps whose footprint reaches the window (the others cannot paint in it)."""
    from strokefmt.render.geometry import extent
    r = extent(ps)
    inside = (ps.cy + r > 0) & (ps.cy - r < height)
    if width is not None:
        inside &= (ps.cx + r > 0) & (ps.cx - r < width)
    return inside


#: Rows (and columns) skia draws beyond a band's or tile's edge, so that a stamp
#: crossing it is rasterized whole, as in a single pass (skia's anti-aliasing
#: depends on where a shape is clipped).  The compiled and numpy rasterizers
#: give each pixel from its own distances, so they draw no margin.
MARGIN = 256


def render_bands(painting, width: int, height: int, write_rows, *, band_rows: int = 256, progress=None,
                 window=None, **options):
    """Render in bands of ``band_rows`` rows, calling ``write_rows(y, rows)`` for each.

    Parameters
    ----------
    painting : Painting
    width, height : int
        Size of the whole image the canvas maps onto.
    write_rows : callable
        Gets the first row (relative to the window) and the band's pixels.
    window : (x0, y0, w, h), optional
        Only this pixel rectangle of the whole image (a tile).

    Memory holds the strokes and one band; each band (and tile) is drawn with
    margins inside the whole image, so its pixels equal a single pass's.
    """
    header, strokes = painting.header, painting.strokes
    kinds = brush_kinds(header, options.get("brush"))
    blend = options.get("blend", "linear")
    _check_options(options.get("backend", "auto"), blend)
    colours = stroke_colours(header, strokes, blend=blend)
    ps = to_pixels(strokes, width / header.width, height / header.height, colours, kinds)
    from strokefmt.render.paths import path_strokes
    ps, strokes, _ = path_strokes(ps, strokes)
    textures = None
    if any(k[0] == TEXTURE for k in kinds):
        from strokefmt.render.textures import Textures
        textures = Textures(kinds, folders=options.get("brush_folders", ()), blend=blend)
    wx, wy, ww, wh = window if window is not None else (0, 0, width, height)
    ground = options.get("ground")
    ground_at = None
    if ground is not None:
        ground_at = _ground_sampler(ground, width, height, blend)
    from strokefmt.render.geometry import extent
    stamps = ~np.isin(ps.kind, PARTITION_KINDS)
    reach = int(min(MARGIN, np.ceil(extent(ps)[stamps].max()) + 1)) if stamps.any() else 0
    if resolve_backend(options.get("backend", "auto")) != "skia":
        reach = 0
    left, right = min(reach, wx), min(reach, width - wx - ww)
    bands = range(0, wh, band_rows)
    for y in (progress(bands) if progress else bands):
        rows = min(band_rows, wh - y)
        top, bottom = min(reach, wy + y), min(reach, height - (wy + y + rows))
        band = render_pixels(header, ps, kinds, strokes, ww + left + right, rows + top + bottom,
                             row0=wy + y - top, col0=wx - left, textures=textures,
                             backend=options.get("backend", "auto"), background=options.get("background"),
                             blend=blend, ground=ground_at)
        write_rows(y, band[top:top + rows, left:left + ww])


def _ground_sampler(image: np.ndarray, width: int, height: int, blend: str):
    """A function giving the ground image, stretched over the whole output, for a window
    (premultiplied, in the blending space)."""
    from scipy import ndimage

    from strokefmt.format.colorspace import srgb_to_linear
    img = np.asarray(image, np.float32)
    if img.shape[2] == 3:
        img = np.dstack([img, np.ones(img.shape[:2], np.float32)])
    gh, gw = img.shape[:2]

    def window(row0, col0, rows, cols):
        ys = (np.arange(row0, row0 + rows) + 0.5) * gh / height - 0.5
        xs = (np.arange(col0, col0 + cols) + 0.5) * gw / width - 0.5
        yy, xx = np.meshgrid(np.clip(ys, 0, gh - 1), np.clip(xs, 0, gw - 1), indexing="ij")
        out = np.stack([ndimage.map_coordinates(img[..., c], [yy, xx], order=1) for c in range(4)], axis=-1)
        rgb = srgb_to_linear(np.clip(out[..., :3], 0, 1)) if blend == "linear" else out[..., :3]
        alpha = np.clip(out[..., 3:4], 0, 1)
        return np.concatenate([rgb * alpha, alpha], axis=-1).astype(np.float32)
    return window
