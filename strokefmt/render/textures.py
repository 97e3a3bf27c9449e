"""Texture brushes: brush images rotated, scaled and tinted by each stroke.

A brush image is grey (its value is the brush's alpha) or RGBA (its colour
multiplies the stroke's; its alpha is the brush's).  Built-in brushes are
made by code, so ``texture:bristle`` works with no files; others are read
from the brush table's ``path``, relative to the stroke file's folder or to
a ``--brushes`` folder, and never from anywhere else (:func:`resolve_brush`).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.brush_files import resolve_brush
from strokefmt.format.colorspace import srgb_to_linear
from strokefmt.format.errors import StrokeError

BUILTIN = ("bristle", "bristle-dry", "bristle-wide", "flat", "dab")


def builtin_brush(name: str, size: int = 128) -> np.ndarray:
    """A procedural bristle brush: (h, w) alpha in [0, 1], long axis along x.

    Parallel bristle marks of random strength under a soft elliptical
    envelope that tapers at both ends, like Haeberli's scanned brush stroke
    (Figure 8).  Deterministic: the same name gives the same image.
    """
    seed = sum(ord(c) * 31 ** i for i, c in enumerate(name)) % (2 ** 32)
    rng = np.random.default_rng(seed)
    h = size // 3 if name != "bristle-wide" else size // 2
    w = size
    y = (np.arange(h) + 0.5) / h * 2 - 1
    x = (np.arange(w) + 0.5) / w * 2 - 1
    X, Y = np.meshgrid(x, y)
    if name == "dab":
        h = w = size // 2
        y = x = (np.arange(h) + 0.5) / h * 2 - 1
        X, Y = np.meshgrid(x, y)
        r = np.hypot(X, Y)
        base = np.clip((1 - r) * 3, 0, 1)
        grain = 0.75 + 0.25 * rng.random((h, w))
        return (base * grain).astype(np.float32)
    envelope = np.clip((1 - X ** 2) * 4, 0, 1) * np.clip((1 - Y ** 2) * 3, 0, 1)
    bristles = h // 2 if name != "bristle-dry" else h // 3
    rows = np.interp(np.linspace(0, bristles - 1, h), np.arange(bristles), 0.4 + 0.6 * rng.random(bristles))
    streak = rows[:, None] * np.ones((1, w))
    if name == "bristle-dry":
        # paint running out towards the end of the stroke
        fade = np.clip(1.2 - (X + 1) / 2 * rng.uniform(0.8, 1.2, (h, 1)), 0, 1)
        streak = streak * (rng.random((h, w)) < fade)
    if name == "flat":
        streak = np.full((h, w), 0.9)
    grain = 0.85 + 0.15 * rng.random((h, w))
    return np.clip(envelope * streak * grain, 0, 1).astype(np.float32)


#: Largest brush image a renderer decodes (pixels); a small file can claim a huge image.
MAX_BRUSH_PIXELS = 4096 * 4096
#: How a brush image is read (:func:`read_brush`): a grey image by its border (auto), as light paint on dark, or
#: as dark paint on light; any image by its grey value alone, as the brush's alpha (grey-alpha) or as a tint of
#: the stroke's colour wherever it is not black (grey-tint): the two ways Image Painter draws its brushes.
INKS = ("auto", "light", "dark", "grey-alpha", "grey-tint")
#: Quarter turns (degrees, clockwise as displayed) a brush image may be given before it is laid along a stroke.
TURNS = (0, 90, 180, 270)
#: How a brush image is sampled (a brush's ``sample``): bilinearly, or at the texel Image Painter takes (its
#: renderer's default, brush_antialiasing off): floor(x (n - 1)) of the image as stored, x from 0 to 1 across it.
SAMPLES = ("bilinear", "nearest")
#: Which axes (columns, rows) of a brush image each turn reverses: the nearest texel is the stored image's.
REVERSED = {0: (False, False), 90: (True, False), 180: (True, True), 270: (False, True)}
#: A brush's flags in the atlas the kernels read (csrc/kernels.h, BRUSH_*): grey (no colour of its own), sampled
#: at its nearest texel, and the stored image's axes its turn reversed.
BRUSH_GREY, BRUSH_NEAREST, BRUSH_COLUMNS_REVERSED, BRUSH_ROWS_REVERSED = 1, 2, 4, 8
#: The grey of a colour brush image as Image Painter reads it (OpenCV's, ITU-R BT.601).
GREY = np.array([0.299, 0.587, 0.114], np.float32)


class Textures:
    """The brush images a painting's texture brushes use, loaded once.

    ``kinds`` holds (kind, name, path, ink) per brush-table entry (strokefmt.render.geometry.brush_kinds); ``ink``
    overrides how a grey image is read (see :func:`read_brush`).
    """

    def __init__(self, kinds, *, folders=(), blend: str = "linear", ink: str | None = None):
        self.images = {}
        self.index = []
        self.atlas = None  # the images packed for the compiled kernel (stamp_texture), made on first use
        self.padded = {}  # the images padded for the numpy path's sampling (coverage), made on first use
        self.nearest = {}  # name -> the turn of a brush sampled at its nearest texel (``sample`` "nearest")
        for kind, name, path, settings in kinds:
            if not isinstance(name, str):
                self.index.append(None)
                continue
            brush_ink, turn, sample = (*settings, SAMPLES[0])[:3] if isinstance(settings, tuple) else (settings, 0,
                                                                                                        SAMPLES[0])
            if name not in self.images:
                self.images[name] = self._load(name, path, folders, blend, ink or brush_ink or "auto", turn)
                if sample == "nearest":
                    self.nearest[name] = turn
            self.index.append(name)

    def _load(self, name, path, folders, blend, ink, turn=0):
        from strokefmt.format.cache import libraries_folder

        found = resolve_brush(name, path, [*folders, libraries_folder()])
        if found is not None:
            return read_brush(found, blend, ink=ink, turn=turn)
        if name in BUILTIN:
            return np.ascontiguousarray(np.rot90(builtin_brush(name), -(turn // 90)))
        where = f" (looked for {path!r})" if path else ""
        raise StrokeError("io", f"texture brush {name!r} not found in the brush folders{where}; built-in brushes "
                                f"are {', '.join(BUILTIN)}; give a folder with --brushes")

    def coverage(self, ps, i, x0, y0, x1, y1):
        """(coverage, tint or None) of textured stroke ``i`` over a pixel box."""
        name = self.index[ps.param[i]]
        img = self.images[name]
        if name not in self.padded:  # once a brush, not once a stroke
            self.padded[name] = pad_planes(img)
        u, v = brush_uv((x0, y0, x1, y1), ps.cx[i], ps.cy[i], ps.ux[i], ps.uy[i], ps.length[i], ps.width[i],
                        img.shape[:2])
        if name in self.nearest:
            sampled = nearest_planes(self.padded[name], u, v, REVERSED[self.nearest[name]])
        else:
            sampled = bilinear_planes(self.padded[name], u, v)
        if img.ndim == 2:
            return sampled[..., 0].astype(np.float32), None
        # the colour is premultiplied (read_brush), so filtered it keeps a soft edge's colour: the colour of the
        # transparent texels past it, whatever they hold, tints nothing
        cov = sampled[..., 3]
        return cov.astype(np.float32), unpremultiply(sampled[..., :3], cov) * ps.colour[i, :3]


def brush_uv(box, cx, cy, ux, uy, length, width, shape):
    """The brush image's pixel coordinates (u along, v across; (h, w) its ``shape``) at the centres of the pixels
    of ``box`` (x0, y0, x1, y1), for a stroke about (cx, cy) along (ux, uy), ``length`` by ``width``."""
    x0, y0, x1, y1 = box
    th, tw = shape
    dx, dy = np.meshgrid(np.arange(x0, x1) + 0.5 - cx, np.arange(y0, y1) + 0.5 - cy)
    along = dx * ux + dy * uy
    across = dx * uy - dy * ux
    return (along / max(length, 1e-9) + 0.5) * tw - 0.5, (0.5 - across / max(width, 1e-9)) * th - 0.5


def unpremultiply(rgb: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """The tint of a premultiplied sample ``rgb`` (..., 3) of coverage ``cov``: 0 where nothing covers."""
    return np.where(cov[..., None] > 0, rgb / np.where(cov > 0, cov, 1.0)[..., None], 0.0)


def pad_planes(img) -> np.ndarray:
    """``img`` (h, w) or (h, w, planes) as (h + 2, w + 2, planes) with a border of zeros, for
    :func:`bilinear_planes`."""
    planes = img[..., None] if img.ndim == 2 else img
    return np.pad(planes, ((1, 1), (1, 1), (0, 0)))


def bilinear_planes(padded, u, v):
    """Every plane of a :func:`pad_planes` image sampled at fractional pixel coordinates of the image, zero
    outside: the four taps' weights ``(1 - fu) (1 - fv)``, ``fu (1 - fv)``, ``(1 - fu) fv``, ``fu fv`` summed
    in that order from 0.0, each value times its weight in float64 (the same bits for each plane alone)."""
    hp, wp = padded.shape[:2]
    u0 = np.floor(u).astype(np.int64)
    v0 = np.floor(v).astype(np.int64)
    fu, fv = u - u0, v - v0
    out = np.zeros((*np.shape(u), padded.shape[2]), np.float64)
    for du, dv, wgt in ((0, 0, (1 - fu) * (1 - fv)), (1, 0, fu * (1 - fv)), (0, 1, (1 - fu) * fv), (1, 1, fu * fv)):
        uu, vv = np.clip(u0 + du + 1, 0, wp - 1), np.clip(v0 + dv + 1, 0, hp - 1)
        out += padded[vv, uu] * wgt[..., None]
    return out


def nearest_texel(a: np.ndarray, n: int, reversed_axis: bool) -> np.ndarray:
    """Image Painter's texel along an axis of ``n`` at ``a`` (0..1 across the image as laid), -1 off the image:
    floor(x (n - 1)), x along the stored image's axis (csrc/kernels.h, nearest_texel)."""
    inside = (a >= 0) & (a <= 1)
    a = np.where(inside, a, 0.0)
    k = n - 1 - np.floor((1.0 - a) * (n - 1)) if reversed_axis else np.floor(a * (n - 1))
    return np.where(inside, k, -1).astype(np.int64)


def nearest_planes(padded, u, v, reversed_axes) -> np.ndarray:
    """:func:`bilinear_planes`' nearest twin: the texel Image Painter takes at (u, v) (pixel coordinates of the
    unpadded image, centres at whole numbers plus a half), zero off the image."""
    hp, wp = padded.shape[:2]
    th, tw = hp - 2, wp - 2
    uu = nearest_texel((u + 0.5) / tw, tw, reversed_axes[0])
    vv = nearest_texel((v + 0.5) / th, th, reversed_axes[1])
    off = (uu < 0) | (vv < 0)
    return padded[np.where(off, -1, vv) + 1, np.where(off, -1, uu) + 1].astype(np.float64)  # (-1 + 1: the zero border)


def read_brush(path: str, blend: str = "linear", *, ink: str = "auto", turn: int = 0) -> np.ndarray:
    """A brush image: (h, w) alpha for grey images, (h, w, 4) for RGB(A); turned ``turn`` degrees clockwise.

    How it is read (``ink``, :data:`INKS`):

    - a grey image with an alpha channel: the alpha is the brush and the grey is ignored (the stroke's colour
      tints it); a colour image: its alpha is the brush's, its colour multiplies the stroke's (returned
      premultiplied by its alpha, as it is filtered: :func:`unpremultiply` gives it back);
    - a grey image without alpha: ``light`` reads white as paint (a mask), ``dark`` reads black as paint (a
      scan: dark paint on white paper), and ``auto`` decides by the border: an image whose outermost pixels
      are mostly light (mean above 0.5) is a scan;
    - any image, by its grey value alone (:data:`GREY` of a colour one, its alpha ignored), as Image Painter
      reads its brushes: ``grey-alpha`` takes it for the brush's alpha (its ``-o``), ``grey-tint`` paints the
      stroke's colour times it wherever it is not black, the old paint showing through only by the stroke's
      own alpha (its default).

    Raises
    ------
    StrokeError
        'limit' for an image above :data:`MAX_BRUSH_PIXELS`, before decoding it.
    """
    from strokefmt.imaging.imageio import image_size, read_image

    if ink not in INKS:
        raise StrokeError("usage", f"ink {ink!r}: use one of {', '.join(INKS)}")
    w, h = image_size(path)
    if w * h > MAX_BRUSH_PIXELS:
        raise StrokeError("limit", f"brush image is {w} x {h}, more than the limit of {MAX_BRUSH_PIXELS} pixels",
                          path)
    img = read_image(path, unassociated=True)  # the file's own colour, even where it is transparent
    if ink in ("grey-alpha", "grey-tint"):
        brush = _grey_brush(img, blend, ink)
    elif img.shape[2] == 2:
        brush = np.clip(img[..., 1], 0, 1).astype(np.float32)
    elif img.shape[2] == 1:
        grey = np.clip(img[..., 0], 0, 1)
        if ink == "dark" or (ink == "auto" and _border_mean(grey) > 0.5):
            grey = 1.0 - grey
        brush = grey.astype(np.float32)
    else:
        alpha = img[..., 3] if img.shape[2] == 4 else np.ones(img.shape[:2], np.float32)
        rgb = srgb_to_linear(img[..., :3]) if blend == "linear" else img[..., :3]
        brush = np.dstack([rgb * alpha[..., None], alpha]).astype(np.float32)
    return np.ascontiguousarray(np.rot90(brush, -(turn // 90))) if turn else brush


def _grey_brush(img: np.ndarray, blend: str, ink: str) -> np.ndarray:
    """An image read by its grey value alone (read_brush's ``grey-alpha`` and ``grey-tint``)."""
    grey = np.clip(img[..., 0] if img.shape[2] <= 2 else img[..., :3] @ GREY, 0, 1).astype(np.float32)
    if ink == "grey-alpha":
        return grey
    tint = srgb_to_linear(grey) if blend == "linear" else grey
    return np.dstack([tint, tint, tint, (grey > 0).astype(np.float32)]).astype(np.float32)


def _border_mean(grey: np.ndarray) -> float:
    """Mean of the outermost rows and columns of an image."""
    edge = np.concatenate([grey[0], grey[-1], grey[:, 0], grey[:, -1]])
    return float(edge.mean())
