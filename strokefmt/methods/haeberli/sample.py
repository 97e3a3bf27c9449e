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

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.methods.haeberli import spice

DIRECTIONS = ("gradient", "constant", "hue", "normal")


@dataclass
class SampleOptions:
    """Options of the sampling painter (img2strokes --method sample).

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


def paint(image: np.ndarray, options: SampleOptions = SampleOptions(), *, focus=None, direction_image=None) -> Painting:
    """Paint ``image`` (h, w, 3 or 4, floats in [0, 1]) into strokes.

    Returns
    -------
    Painting
        Canvas = the image's size in px; big strokes first, the detail pass
        over them.
    """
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
    spiced = spice.push_edges(img, o.push_radius, o.push)
    spiced = spice.saturate(spiced, o.saturation)
    spiced = spice.add_noise(spiced, o.noise, rng)
    palette = None
    if o.palette:
        palette = spice.find_palette(spiced, o.palette, rng)
        spiced = spice.to_palette(spiced.reshape(-1, 3), palette).reshape(spiced.shape)

    spacing, size, blur = stroke_geometry(w, h, o)

    lum = spice.luminance(img)
    if focus is None:
        small, factor = working_scale(lum, blur)
        detail_small = _detail_map(small, blur / factor)
        detail = lambda xs, ys: _sample(detail_small, xs / factor, ys / factor)  # noqa: E731
    else:
        focus_map = np.clip(np.asarray(focus, np.float32), 0, 1)
        detail = lambda xs, ys: _sample(focus_map, xs, ys)  # noqa: E731

    # coarse pass: everywhere
    xs, ys = jittered_grid(w, h, spacing, o.jitter, rng)
    sizes = np.full(len(xs), size, np.float64)
    d_here = detail(xs, ys)
    sizes *= 1 - 0.6 * o.size_by_detail * d_here
    # fine pass: where detail (or focus) is high
    if o.detail > 0:
        fx, fy = jittered_grid(w, h, spacing / 2, o.jitter, rng)
        keep = rng.random(len(fx)) < o.detail * detail(fx, fy) ** 1.5
        fx, fy = fx[keep], fy[keep]
        xs = np.concatenate([xs, fx])
        ys = np.concatenate([ys, fy])
        sizes = np.concatenate([sizes, np.full(len(fx), size * 0.5)])
    if alpha is not None:
        inside = _sample(alpha, xs, ys) > 0.5
        xs, ys, sizes = xs[inside], ys[inside], sizes[inside]

    header = Header(columns=default_columns(), width=w, height=h)
    header.validate()
    strokes = np.zeros(len(xs), header.dtype)
    strokes["x"], strokes["y"] = xs, ys
    colour = _area_colour(spiced, xs, ys, sizes) if o.area_colour else _sample_rgb(spiced, xs, ys)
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


def stroke_geometry(w: int, h: int, o: SampleOptions):
    """``(spacing, size, blur)`` in pixels for a ``w`` x ``h`` image: the options' or their defaults
    (spacing the diagonal / 180, or from a stroke count; size 3.5 spacings; blur one spacing)."""
    spacing = o.spacing
    if o.count is not None:
        if o.count < 1:
            raise StrokeError("usage", f"--count must be at least 1, not {o.count}")
        spacing = np.sqrt(w * h / o.count)
    if spacing is None:
        spacing = max(float(np.hypot(w, h)) / 180.0, 1.0)
    if not spacing > 0:
        raise StrokeError("usage", f"spacing must be > 0, not {spacing}")
    size = o.size if o.size is not None else 3.5 * spacing
    blur = o.blur if o.blur is not None else max(1.0, spacing)
    return float(spacing), float(size), float(blur)


def jittered_grid(w, h, spacing, jitter, rng):
    """Centres of the ``spacing`` cells of a ``w`` x ``h`` image, each moved by up to ``jitter`` / 2 spacings
    (points pushed off the image are dropped)."""
    nx, ny = max(1, int(np.ceil(w / spacing))), max(1, int(np.ceil(h / spacing)))
    gy, gx = np.divmod(np.arange(nx * ny), nx)
    x = (gx + 0.5) * spacing + rng.uniform(-0.5, 0.5, nx * ny) * jitter * spacing
    y = (gy + 0.5) * spacing + rng.uniform(-0.5, 0.5, nx * ny) * jitter * spacing
    keep = (x >= 0) & (x < w) & (y >= 0) & (y < h)
    return x[keep], y[keep]


def _sample(channel, xs, ys):
    """Bilinear samples of a 2-D array at pixel coordinates (centres at +0.5)."""
    return ndimage.map_coordinates(channel, [ys - 0.5, xs - 0.5], order=1, mode="nearest")


def _sample_rgb(img, xs, ys):
    return np.stack([_sample(img[..., c], xs, ys) for c in range(3)], axis=1).clip(0, 1)


def _area_colour(img, xs, ys, sizes):
    """Colour averaged over a disc of the stroke's width, via a box-blurred image per size."""
    out = np.empty((len(xs), 3))
    for s in np.unique(np.round(sizes / 3).clip(1)):
        sel = np.round(sizes / 3).clip(1) == s
        blurred = ndimage.uniform_filter(img, size=(int(s), int(s), 1), mode="nearest")
        out[sel] = _sample_rgb(blurred, xs[sel], ys[sel])
    return out


def working_scale(lum, blur: float):
    """The luminance at a reduced scale for analysis, and the reduction factor.

    Detail finer than the blur is removed anyway, so edge strength and
    direction are measured where the blur is about two pixels: on a
    12-megapixel photo this makes the filters a few hundred times cheaper.
    """
    factor = max(1, int(blur // 2))
    if factor == 1:
        return lum, 1
    h, w = lum.shape
    ph, pw = -h % factor, -w % factor
    padded = np.pad(lum, ((0, ph), (0, pw)), mode="edge")
    small = padded.reshape(padded.shape[0] // factor, factor, padded.shape[1] // factor, factor).mean(axis=(1, 3))
    return small, factor


def _detail_map(lum, blur):
    """Edge strength in [0, 1]: gradient magnitude of the luminance blurred by
    half the direction blur (so features of a face count), normalised by its
    90th percentile (so the strongest edges do not dwarf them)."""
    smooth = ndimage.gaussian_filter(lum, blur / 2)
    mag = np.hypot(ndimage.sobel(smooth, axis=1), ndimage.sobel(smooth, axis=0))
    top = np.percentile(mag, 90)
    return np.clip(mag / top, 0, 1) if top > 0 else np.zeros_like(mag)


def directions_at(lum, xs, ys, mode: str, *, angle: float = 45.0, blur: float = 2.0, direction_image=None):
    """Stroke directions at pixel positions, degrees counter-clockwise as displayed.

    Parameters
    ----------
    lum : (h, w) array
        Luminance of the image.
    xs, ys : arrays
        Positions in pixels.
    mode : {'gradient', 'constant', 'hue', 'normal'}
        Along the edges of the blurred luminance; ``angle``; from the hue of
        ``direction_image`` (0..360 degrees); or across the slope of the
        normal map ``direction_image`` (x, y of the normal in red, green).
    """
    if mode == "constant":
        return np.full(len(xs), angle)
    if mode == "gradient":
        lum, factor = working_scale(lum, blur)
        xs, ys, blur = xs / factor, ys / factor, blur / factor
        # Structure tensor of the blurred luminance: its dominant orientation is the
        # gradient's (as Haeberli's Figure 7, after Kass and Witkin), stable where a
        # plain gradient flips sign; strokes run across it, along the edges.
        smooth = ndimage.gaussian_filter(lum, blur)
        gx = ndimage.sobel(smooth, axis=1)
        gy = ndimage.sobel(smooth, axis=0)
        window = 2.0 * blur
        jxx = ndimage.gaussian_filter(gx * gx, window)
        jxy = ndimage.gaussian_filter(gx * gy, window)
        jyy = ndimage.gaussian_filter(gy * gy, window)
        sxx, sxy, syy = (_sample(j, xs, ys) for j in (jxx, jxy, jyy))
        grad_angle = 0.5 * np.arctan2(2 * sxy, sxx - syy)  # pixel coordinates, y down
        # tangent = gradient turned a quarter; displayed counter-clockwise angle = -pixel angle
        theta = -np.degrees(grad_angle + np.pi / 2)
        strength = np.sqrt((sxx - syy) ** 2 + 4 * sxy ** 2)
        top = np.percentile(strength, 90) if len(strength) else 0
        weak = strength < 0.05 * top if top > 0 else np.ones(len(xs), bool)
        theta = np.where(weak, angle, theta)
        return np.mod(theta, 180.0)
    if direction_image is None:
        raise StrokeError("usage", f"--direction {mode} needs a direction image")
    d = np.asarray(direction_image, np.float32)
    if d.ndim == 2:
        d = np.repeat(d[..., None], 3, axis=2)
    if d.shape[:2] != lum.shape:
        d = _resize(d[..., :3], lum.shape)
    if mode == "hue":
        from strokefmt.ops.colour import hue
        r, g, b = (_sample(d[..., c], xs, ys) for c in range(3))
        return hue(r, g, b)
    # a normal map: x and y of the normal in the red and green channels, 0.5 = zero;
    # strokes run across the surface's slope, wrapping around the shape (Figure 9)
    nx = _sample(d[..., 0], xs, ys) * 2 - 1
    ny = _sample(d[..., 1], xs, ys) * 2 - 1
    return np.mod(np.degrees(np.arctan2(ny, nx)) + 90.0, 360.0)


def _resize(img, shape):
    zoom = (shape[0] / img.shape[0], shape[1] / img.shape[1], 1)
    return ndimage.zoom(img, zoom, order=1)
