"""Texture brushes in a compiled kernel (strokefmt/kernels/csrc/stamps.c): the
same sampling as Textures.coverage (bilinear, zero outside the brush image),
row band by row band on every core, so the result equals the numpy path's to
float rounding."""

from __future__ import annotations

import numpy as np

from strokefmt.kernels import STAMP_COLUMNS, canvas_buffer, rows, threads
from strokefmt.kernels import _native as _kernels
from strokefmt.render.geometry import pixel_boxes
from strokefmt.render.stamp_compiled import medium_args


def atlas(textures):
    """All brush images of ``textures`` in one (k, H, W, 4) array, colour premultiplied, with their sizes and which
    are grey."""
    names = sorted(textures.images)
    shapes = [textures.images[n].shape[:2] for n in names]
    hmax, wmax = max(s[0] for s in shapes), max(s[1] for s in shapes)
    out = np.zeros((len(names), hmax, wmax, 4), np.float32)
    size = np.zeros((len(names), 3), np.int64)  # height, width, and its flags (csrc/kernels.h, BRUSH_*)
    for k, n in enumerate(names):
        img = textures.images[n]
        h, w = img.shape[:2]
        if img.ndim == 2:
            out[k, :h, :w, 3] = img
        else:
            out[k, :h, :w] = img  # its colour premultiplied (read_brush): the kernels filter it so
        size[k] = h, w, brush_flags(img.ndim == 2, textures.nearest.get(n))
    lookup = np.array([names.index(n) if n is not None else -1 for n in textures.index], np.int64)
    return out, size, lookup


def brush_flags(grey: bool, nearest_turn) -> int:
    """A brush's flags for the kernels (csrc/kernels.h, BRUSH_*): grey; sampled at its nearest texel (its turn
    given, else None), and which axes that turn reversed."""
    from strokefmt.render.textures import BRUSH_COLUMNS_REVERSED, BRUSH_GREY, BRUSH_NEAREST, BRUSH_ROWS_REVERSED, REVERSED
    flags = BRUSH_GREY if grey else 0
    if nearest_turn is not None:
        columns, rows_ = REVERSED[nearest_turn]
        flags |= BRUSH_NEAREST | (BRUSH_COLUMNS_REVERSED if columns else 0) | (BRUSH_ROWS_REVERSED if rows_ else 0)
    return flags


def draw(canvas: np.ndarray, ps, textures, medium=None) -> None:
    """Composite the texture stamps of ``ps`` (all of kind TEXTURE, no shading) over ``canvas`` in order (in
    ``medium``'s paint when given)."""
    n = len(ps)
    if n == 0:
        return
    x0, x1, y0, y1 = pixel_boxes(ps, *canvas.shape[:2])
    if getattr(textures, "atlas", None) is None:  # once per render, not once per band
        textures.atlas = atlas(textures)
    images, size, lookup = textures.atlas
    colour = ps.colour.astype(np.float32)
    # a texture stroke's row: the brush image's index in the kind column, length and width for a and b
    params = rows(STAMP_COLUMNS, cx=ps.cx, cy=ps.cy, ux=ps.ux, uy=ps.uy, a=np.maximum(ps.length, 1e-9),
                  b=np.maximum(ps.width, 1e-9), kind=lookup[ps.param.astype(np.int64)], sides=0, x0=x0, x1=x1,
                  y0=y0, y1=y1, r=colour[:, 0], g=colour[:, 1], b_=colour[:, 2], alpha=colour[:, 3])
    h, w = canvas.shape[:2]
    k, ih, iw = images.shape[:3]
    _kernels.textures(canvas_buffer(canvas), h, w, params, n, images, k, ih, iw, size, threads(),
                      *medium_args(ps, medium))
