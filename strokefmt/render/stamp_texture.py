"""Texture brushes in a compiled kernel (numba): the same sampling as
Textures.coverage (bilinear, zero outside the brush image), row band by row
band on every core, so the result equals the numpy path's to float rounding."""

from __future__ import annotations

import numba
import numpy as np

from strokefmt.render.geometry import pixel_boxes


def atlas(textures):
    """All brush images of ``textures`` in one (k, H, W, 4) array, with their sizes and which are grey."""
    names = sorted(textures.images)
    shapes = [textures.images[n].shape[:2] for n in names]
    hmax, wmax = max(s[0] for s in shapes), max(s[1] for s in shapes)
    out = np.zeros((len(names), hmax, wmax, 4), np.float32)
    size = np.zeros((len(names), 3), np.int64)  # height, width, and 1 for a grey brush (no colour of its own)
    for k, n in enumerate(names):
        img = textures.images[n]
        h, w = img.shape[:2]
        if img.ndim == 2:
            out[k, :h, :w, 3] = img
        else:
            out[k, :h, :w] = img
        size[k] = h, w, img.ndim == 2
    lookup = np.array([names.index(n) if n is not None else -1 for n in textures.index], np.int64)
    return out, size, lookup


def draw(canvas: np.ndarray, ps, textures) -> None:
    """Composite the texture stamps of ``ps`` (all of kind TEXTURE, no shading) over ``canvas`` in order."""
    n = len(ps)
    if n == 0:
        return
    x0, x1, y0, y1 = pixel_boxes(ps, *canvas.shape[:2])
    if getattr(textures, "atlas", None) is None:  # once per render, not once per band
        textures.atlas = atlas(textures)
    images, size, lookup = textures.atlas
    tex = lookup[ps.param.astype(np.int64)]
    _kernel(canvas, ps.cx.astype(np.float64), ps.cy.astype(np.float64), ps.ux.astype(np.float64),
            ps.uy.astype(np.float64), np.maximum(ps.length, 1e-9).astype(np.float64),
            np.maximum(ps.width, 1e-9).astype(np.float64), ps.colour.astype(np.float32), tex, images, size,
            x0, x1, y0, y1)


@numba.njit(cache=True, fastmath=True, inline="always")
def _bilinear(images, t, th, tw, c, u, v):
    u0 = int(np.floor(u))
    v0 = int(np.floor(v))
    fu, fv = u - u0, v - v0
    out = 0.0
    for du in range(2):
        for dv in range(2):
            uu, vv = u0 + du, v0 + dv
            if uu < 0 or uu >= tw or vv < 0 or vv >= th:
                continue
            wgt = (fu if du else 1.0 - fu) * (fv if dv else 1.0 - fv)
            out += images[t, vv, uu, c] * wgt
    return out


@numba.njit(cache=True, fastmath=True, parallel=True)
def _kernel(canvas, cx, cy, ux, uy, length, width, colour, tex, images, size, x0, x1, y0, y1):
    h = canvas.shape[0]
    nbands = (h + 15) // 16
    n = cx.shape[0]
    for band in numba.prange(nbands):
        by0 = band * 16
        by1 = min(h, by0 + 16)
        for j in range(n):
            if y1[j] <= by0 or y0[j] >= by1 or tex[j] < 0:
                continue
            t = tex[j]
            th, tw = size[t, 0], size[t, 1]
            for py in range(max(y0[j], by0), min(y1[j], by1)):
                dy = py + 0.5 - cy[j]
                for px in range(x0[j], x1[j]):
                    dx = px + 0.5 - cx[j]
                    along = dx * ux[j] + dy * uy[j]
                    across = dx * uy[j] - dy * ux[j]
                    u = (along / length[j] + 0.5) * tw - 0.5
                    v = (0.5 - across / width[j]) * th - 0.5
                    if u <= -1.0 or u >= tw or v <= -1.0 or v >= th:
                        continue
                    cov = _bilinear(images, t, th, tw, 3, u, v)
                    if cov <= 0.0:
                        continue
                    alpha = cov * colour[j, 3]
                    keep = 1.0 - alpha
                    for c in range(3):
                        rgb = colour[j, c]
                        if size[t, 2] == 0:  # an RGBA brush tints the stroke's colour
                            rgb *= _bilinear(images, t, th, tw, c, u, v)
                        canvas[py, px, c] = rgb * alpha + canvas[py, px, c] * keep
                    canvas[py, px, 3] = alpha + canvas[py, px, 3] * keep
