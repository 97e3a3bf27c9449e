"""Haeberli's sampling painter: point-sample an image at stroke locations.

"We will point sample the source image at some set of brush stroke
locations, and draw a synthetic brush stroke with the appropriate color"
(Haeberli 1990).  Locations come from a jittered grid; where detail
(edge strength) or a focus image asks for it, a second pass of smaller
strokes is added on top, so detail goes where the viewer should look
(Figure 4).  Directions follow the edges of the blurred luminance (Figure 7),
or come from a second image by its hue (Figure 6) or a normal map (Figure 9).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.imaging import spice
from strokefmt.imaging.directions import detail_map, directions_at, working_scale
from strokefmt.imaging.sampling import jittered_grid, sample_bilinear, sample_rgb
from strokefmt.methods.haeberli.options import SampleOptions

DIRECTIONS = ("gradient", "constant", "hue", "normal")


def paint(image: np.ndarray, options: SampleOptions | None = None, *, focus=None, direction_image=None) -> Painting:
    """Paint ``image`` (h, w, 3 or 4, floats in [0, 1]) into strokes.

    Returns
    -------
    Painting
        Canvas = the image's size in px; big strokes first, the detail pass
        over them.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique"
    and Figures 4-9.
    """
    options = SampleOptions() if options is None else options
    o = options
    img = np.asarray(image, np.float32)
    if img.ndim != 3 or img.shape[2] not in (3, 4) or min(img.shape[:2]) < 2:
        raise StrokeError("usage", f"image of shape {img.shape} cannot be painted (need at least 2x2 pixels)")
    alpha = img[..., 3] if img.shape[2] == 4 else None
    img = img[..., :3]
    if alpha is not None and not (alpha > 0).any():
        raise StrokeError("usage", "the image is fully transparent: nothing to paint")
    h, w = img.shape[:2]
    rng = np.random.default_rng(o.seed)
    spiced, palette = _spiced(img, o, rng)
    spacing, size, blur = stroke_geometry(w, h, o)
    lum = spice.luminance(img)
    detail = _detail_sampler(lum, blur, focus)
    xs, ys, sizes = _locations(w, h, spacing, size, o, rng, detail)
    if alpha is not None:
        inside = sample_bilinear(alpha, xs, ys) > 0.5
        xs, ys, sizes = xs[inside], ys[inside], sizes[inside]

    header = Header(columns=default_columns(), width=w, height=h)
    header.validate()
    strokes = np.zeros(len(xs), header.dtype)
    strokes["x"], strokes["y"] = xs, ys
    colour = _area_colour(spiced, xs, ys, sizes) if o.area_colour else sample_rgb(spiced, xs, ys)
    if palette is not None:
        colour = spice.to_palette(colour, palette)
    strokes["r"], strokes["g"], strokes["b"] = colour.T
    strokes["a"] = 1.0
    strokes["size"] = sizes
    strokes["direction"] = directions_at(lum, xs, ys, o.direction, angle=o.angle, blur=blur,
                                         direction_image=direction_image)
    strokes["shape"] = header.brush_index(o.shape)
    order = np.argsort(-sizes, kind="stable")  # big strokes first, details over them
    strokes = strokes[order]
    bg = o.background
    if bg is None:
        mean = spiced.reshape(-1, 3).mean(axis=0)
        bg = tuple(float(v) for v in np.round(0.5 + 0.5 * mean, 4)) + (1.0,)
    header.background = tuple(bg)
    return Painting(header, strokes)


def _spiced(img, o: SampleOptions, rng):
    """The image after Haeberli's spice, and the palette (None without --palette)."""
    spiced = spice.push_edges(img, o.push_radius, o.push)
    spiced = spice.saturate(spiced, o.saturation)
    spiced = spice.add_noise(spiced, o.noise, rng)
    palette = None
    if o.palette:
        palette = spice.find_palette(spiced, o.palette, rng)
        spiced = spice.to_palette(spiced.reshape(-1, 3), palette).reshape(spiced.shape)
    return spiced, palette


def _detail_sampler(lum, blur: float, focus):
    """``detail(xs, ys)`` in [0, 1]: the edge strength of the luminance, or the focus image stretched over it."""
    h, w = lum.shape
    if focus is None:
        small, factor = working_scale(lum, blur)
        detail_small = detail_map(small, blur / factor)
        return lambda xs, ys: sample_bilinear(detail_small, xs / factor, ys / factor)
    focus_map = np.clip(np.asarray(focus, np.float32), 0, 1)
    if focus_map.shape != (h, w):
        focus_map = ndimage.zoom(focus_map, (h / focus_map.shape[0], w / focus_map.shape[1]), order=1)
    return lambda xs, ys: sample_bilinear(focus_map, xs, ys)


def _locations(w, h, spacing, size, o: SampleOptions, rng, detail):
    """Stroke centres and sizes: a coarse pass everywhere (shorter where detail is high), then a fine pass of
    half-size strokes where detail (or focus) is high (Haeberli, Figure 4)."""
    xs, ys = jittered_grid(w, h, spacing, o.jitter, rng)
    sizes = np.full(len(xs), size, np.float64)
    sizes *= 1 - 0.6 * o.size_by_detail * detail(xs, ys)
    if o.detail > 0:
        fx, fy = jittered_grid(w, h, spacing / 2, o.jitter, rng)
        keep = rng.random(len(fx)) < o.detail * detail(fx, fy) ** 1.5
        fx, fy = fx[keep], fy[keep]
        xs = np.concatenate([xs, fx])
        ys = np.concatenate([ys, fy])
        sizes = np.concatenate([sizes, np.full(len(fx), size * 0.5)])
    return xs, ys, sizes


def stroke_geometry(w: int, h: int, o: SampleOptions):
    """``(spacing, size, blur)`` in pixels for a ``w`` x ``h`` image: the options' or their defaults
    (spacing the diagonal / 180, or from a stroke count; size 3.5 spacings; blur one spacing).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique"
    and Figures 4-9.
    """
    spacing = o.spacing
    if o.count is not None:
        if o.count < 1:
            raise StrokeError("usage", f"the stroke count must be at least 1, not {o.count}")
        spacing = np.sqrt(w * h / o.count)
    if spacing is None:
        spacing = max(float(np.hypot(w, h)) / 180.0, 1.0)
    if not spacing > 0:
        raise StrokeError("usage", f"spacing must be > 0, not {spacing}")
    size = o.size if o.size is not None else 3.5 * spacing
    blur = o.blur if o.blur is not None else max(1.0, spacing)
    return float(spacing), float(size), float(blur)


def _area_colour(img, xs, ys, sizes):
    """Colour averaged over a disc of the stroke's width, via a box-blurred image per size."""
    out = np.empty((len(xs), 3))
    for s in np.unique(np.round(sizes / 3).clip(1)):
        sel = np.round(sizes / 3).clip(1) == s
        blurred = ndimage.uniform_filter(img, size=(int(s), int(s), 1), mode="nearest")
        out[sel] = sample_rgb(blurred, xs[sel], ys[sel])
    return out


