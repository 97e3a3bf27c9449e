"""Texture brushes: brush images rotated, scaled and tinted by each stroke.

A brush image is grey (its value is the brush's alpha) or RGBA (its colour
multiplies the stroke's; its alpha is the brush's).  Built-in brushes are
made by code, so ``texture:bristle`` works with no files; others are read
from the brush table's ``path``, relative to the stroke file's folder or to
a ``--brushes`` folder.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import StrokeError
from .colour import srgb_to_linear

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


class Textures:
    """The brush images a painting's texture brushes use, loaded once."""

    def __init__(self, kinds, *, folders=(), blend: str = "linear"):
        self.images = {}
        self.index = []
        self.atlas = None  # the images packed for the compiled kernel (stamp_texture), made on first use
        for kind, name, path in kinds:
            if not isinstance(name, str):
                self.index.append(None)
                continue
            if name not in self.images:
                self.images[name] = self._load(name, path, folders, blend)
            self.index.append(name)

    def _load(self, name, path, folders, blend):
        candidates = []
        if path:
            candidates += [os.path.join(folder, path) for folder in folders] + [path]
        for folder in folders:
            for ext in (".png", ".tif", ".exr", ".jpg"):
                candidates.append(os.path.join(folder, name + ext))
        for candidate in candidates:
            if os.path.isfile(candidate):
                return read_brush(candidate, blend)
        if name in BUILTIN:
            return builtin_brush(name)
        where = f" (looked for {path!r})" if path else ""
        raise StrokeError("io", f"texture brush {name!r} not found{where}; built-in brushes are "
                                f"{', '.join(BUILTIN)}; give a folder with --brushes")

    def coverage(self, ps, i, x0, y0, x1, y1):
        """(coverage, tint or None) of textured stroke ``i`` over a pixel box."""
        img = self.images[self.index[ps.param[i]]]
        alpha = img if img.ndim == 2 else img[..., 3]
        th, tw = alpha.shape
        xs = np.arange(x0, x1) + 0.5 - ps.cx[i]
        ys = np.arange(y0, y1) + 0.5 - ps.cy[i]
        dx, dy = np.meshgrid(xs, ys)
        along = dx * ps.ux[i] + dy * ps.uy[i]
        across = dx * ps.uy[i] - dy * ps.ux[i]
        u = (along / max(ps.length[i], 1e-9) + 0.5) * tw - 0.5
        v = (0.5 - across / max(ps.width[i], 1e-9)) * th - 0.5
        cov = bilinear(alpha, u, v)
        tint = None
        if img.ndim == 3:
            rgb = np.stack([bilinear(img[..., c], u, v) for c in range(3)], axis=-1)
            tint = rgb * ps.colour[i, :3]
        return cov.astype(np.float32), tint


def bilinear(img, u, v):
    """Sample ``img`` at fractional pixel coordinates, zero outside."""
    h, w = img.shape
    u0 = np.floor(u).astype(np.int64)
    v0 = np.floor(v).astype(np.int64)
    fu, fv = u - u0, v - v0
    out = np.zeros(u.shape, np.float64)
    for du, dv, wgt in ((0, 0, (1 - fu) * (1 - fv)), (1, 0, fu * (1 - fv)), (0, 1, (1 - fu) * fv), (1, 1, fu * fv)):
        uu, vv = u0 + du, v0 + dv
        ok = (uu >= 0) & (uu < w) & (vv >= 0) & (vv < h)
        out[ok] += img[vv[ok], uu[ok]] * wgt[ok]
    return out


def read_brush(path: str, blend: str = "linear") -> np.ndarray:
    """A brush image: (h, w) alpha for grey images, (h, w, 4) for RGB(A)."""
    from .imageio import read_image
    img = read_image(path)
    if img.shape[2] in (1, 2):
        return img[..., 0].astype(np.float32)
    rgb = img[..., :3]
    if blend == "linear":
        rgb = srgb_to_linear(rgb)
    alpha = img[..., 3] if img.shape[2] == 4 else np.ones(img.shape[:2], np.float32)
    return np.dstack([rgb, alpha]).astype(np.float32)
