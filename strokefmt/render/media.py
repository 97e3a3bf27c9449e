"""What the media beside oil share (csrc/media.h is its compiled twin): the parameters' row the kernels read, a
value noise fixed to the stroke, how far a pixel lies inside its mark, and how a medium lays pigment on the
canvas.

A medium is a dataclass of its parameters with a ``kind`` (the kernels' M_KIND), a ``space`` (the canvas's
values while it paints: 'rgb', or 'density' for a transparent medium, render/pigment.py), its ``ranges`` and
``kernel_params``; its pixels are a function ``row(params, mark, u, v, inside, alpha, paper) -> (tone, alpha)``
in its own module, the numpy twin of its kernel file.  strokefmt/render/medium.py keeps the registry that
``--medium`` and ``meta medium`` read, so a new medium (gouache, say) is a module, a kernel file and a line of
the registry.

The media lay their pigment on the stroke's own coordinates (u along from 0 at its start to 1 at its end, v
across from -1 to 1) over the paper's grain, fixed to the canvas (render/paper.py).
"""

from __future__ import annotations

from dataclasses import asdict, fields

import numpy as np

#: M_KIND of each medium (csrc/media.h).
OIL, WATERCOLOR, INK, PASTEL = 0, 1, 2, 3
#: Where the media's own parameters start in the kernels' row (csrc/medium.h, M_P0), and how many it holds.
OWN, OWN_COUNT = 8, 7
#: The salts of the media's noises (csrc/media.h).
SALT_PAPER, SALT_WOBBLE, SALT_FLOW, SALT_STREAK = 0x2C1B3C6D, 0x297A2D39, 0x3C6EF372, 0x1B873593


def kernel_row(kind: int, side: float, own) -> np.ndarray:
    """The M_* row of csrc/medium.h for a medium beside oil: its kind, the canvas's longer side in pixels, its own
    parameters at M_P0."""
    row = np.zeros(OWN + OWN_COUNT, np.float64)
    row[6], row[7] = side, kind
    row[OWN:OWN + len(own)] = own
    return row


class OwnParameters:
    """What a medium beside oil's dataclass shares: its parameters after ``name`` are its own row of the kernels
    (M_P0 on, in the order of its fields), and its ``meta medium`` is what differs from its defaults."""

    def kernel_params(self, side: float) -> np.ndarray:
        """The M_* row of csrc/medium.h, on a canvas whose longer side is ``side`` pixels."""
        return kernel_row(self.kind, side, [getattr(self, f.name) for f in fields(self) if f.name != "name"])

    def as_meta(self) -> dict:
        """The ``meta medium`` object that gives this medium back: its name, and what differs from the defaults."""
        base = type(self)()
        return {"name": self.name,
                **{k: v for k, v in asdict(self).items() if k != "name" and getattr(base, k) != v}}


def cell2(seed, ix, iy) -> np.ndarray:
    """csrc/media.h, media_cell2: a value in [0, 1) for the lattice point (ix, iy), on arrays."""
    x = np.asarray(ix).astype(np.int64).astype(np.uint32) * np.uint32(0x9E3779B1)
    y = _mix(np.asarray(iy).astype(np.int64).astype(np.uint32) * np.uint32(0x85EBCA77))
    return _mix(np.uint32(seed) ^ _mix(x ^ y)) * (1.0 / 4294967296.0)


def noise2(seed, x, y) -> np.ndarray:
    """csrc/media.h, media_noise2: the smoothstep blend of the hashed lattice at (x, y), in [0, 1)."""
    ix, iy = np.floor(x), np.floor(y)
    fx, fy = x - ix, y - iy
    fx, fy = fx * fx * (3.0 - 2.0 * fx), fy * fy * (3.0 - 2.0 * fy)
    a, b = cell2(seed, ix, iy), cell2(seed, ix + 1.0, iy)
    c, d = cell2(seed, ix, iy + 1.0), cell2(seed, ix + 1.0, iy + 1.0)
    left, right = a + (c - a) * fy, b + (d - b) * fy
    return left + (right - left) * fx


def rim_of(x) -> np.ndarray:
    """csrc/media.h, media_rim: how much of a rim's pigment lies ``x`` rims inside the edge."""
    t = np.where(x < 3.0, 1.0 - x * (1.0 / 3.0), 0.0)
    return t * t * t


#: A stroke's length over its width past which its noises' lattices grow no longer (csrc/medium.h,
#: MEDIUM_MAX_ALONG): no printable stroke comes near it, and past it a lattice's index overflows.
MAX_ALONG = 1.0e6


def size(mark) -> tuple:
    """A stroke's length and width in pixels as the kernels keep them (medium.c, medium_brush_init)."""
    length, width = max(float(mark[1]), 1e-9), max(float(mark[2]), 1e-9)
    return (length if length / width < MAX_ALONG else width * MAX_ALONG), width


def depth(mark, u, v, inside) -> np.ndarray:
    """How far inside its mark a pixel lies, over the half width (csrc/media.h, media_depth): ``inside`` its
    distance inside the outline in pixels, or None for the nearest side of the stroke's rectangle."""
    length, width = size(mark)
    if inside is not None:
        return inside * (2.0 / width)
    return np.minimum(1.0 - np.abs(v), np.minimum(u, 1.0 - u) * length / (0.5 * width))


def places(mark, u, v):
    """The stroke's seed as uint32, u and v clipped, and u in widths along (the media's noises run on it)."""
    length, width = size(mark)
    u, v = np.clip(u, 0.0, 1.0), np.clip(v, -1.0, 1.0)
    return np.uint32(int(mark[0]) & 0xFFFFFFFF), u, v, u * (length / width)


def wash(params: np.ndarray, mark, u, v, inside, alpha, paper, noises):
    """csrc/watercolor.c, wash_row: the density factor (tone) and alpha of a transparent wash's pixels, for
    watercolour and ink alike.  ``params[8:13]``: the rim's extra density, its width over the half width,
    granulation, the second noise's strength, the wobble; ``noises``: each of the stroke's two noises' (salt,
    scale along in widths, scale across), the first moving the edge in, the second thickening the pigment."""
    edge, rim, grain, second, wobble = (float(x) for x in params[8:13])
    seed, u, v, along = places(mark, u, v)
    (salt0, sx0, sy0), (salt1, sx1, sy1) = noises
    half = 0.5 * max(mark[2], 1e-9)
    inward = depth(mark, u, v, inside) - wobble * noise2(seed ^ np.uint32(salt0), along * sx0, v * sy0)
    thicker = 2.0 * noise2(seed ^ np.uint32(salt1), along * sx1, v * sy1) - 1.0
    settle = 1.0 - 2.0 * paper.astype(np.float64)  # the paper's valleys (low grain) gather more
    darker = 1.0 + edge * rim_of(np.maximum(inward, 0.0) * (1.0 / max(rim, 1e-6)))
    tone = darker * (1.0 + second * thicker) * (1.0 + grain * settle)
    return tone, alpha * np.clip(inward * half + 0.5, 0.0, 1.0)


#: The module whose ``row`` paints each medium beside oil (imported when it paints: they import this one).
ROWS = {WATERCOLOR: "strokefmt.render.watercolor", INK: "strokefmt.render.ink", PASTEL: "strokefmt.render.pastel"}


def paint_window(medium, params, mark, u, v, inside, rgb, alpha, paper):
    """A medium's ``row`` on the pixels of a stamp's or path's window that it covers (``alpha > 0``): the
    window's colours (or densities) and alpha, as the kernels leave them."""
    from importlib import import_module
    row = import_module(ROWS[medium.kind]).row
    covered = alpha > 0
    rgb = np.array(np.broadcast_to(np.asarray(rgb, np.float64), np.shape(alpha) + (3,)))
    alpha = np.asarray(alpha, np.float64).copy()
    tone, alpha[covered] = row(params, mark, u[covered], v[covered], None if inside is None else inside[covered],
                               alpha[covered], paper[covered])
    rgb[covered] *= tone[:, None]
    return rgb, alpha


def lay(region: np.ndarray, rgb, alpha, space: str, glaze: float = 1.0, hide: float = 0.0) -> None:
    """Lay a medium's pigment on ``region`` (h, w, 4) in place (csrc/media.h, medium_lay): in a transparent
    medium's density (the alpha lane keeps the paper's) hiding ``hide`` of what lies under it, ``glaze`` of its
    pigment added and the rest up to its own density where what is left holds less; else "over"."""
    a = alpha[..., None]
    if space == "density":
        left = region[..., :3] * (1.0 - hide * a)
        short_of = np.maximum(rgb - left, 0.0)
        region[..., :3] = left + a * (glaze * rgb + (1.0 - glaze) * short_of)
        return
    region[..., :3] = rgb * a + region[..., :3] * (1 - a)
    region[..., 3] = alpha + region[..., 3] * (1 - alpha)


def _mix(x: np.ndarray) -> np.ndarray:
    """lowbias32 (csrc/medium.h, medium_mix), on uint32 arrays."""
    x = np.asarray(x, np.uint32)
    x = x ^ (x >> np.uint32(16))
    x = x * np.uint32(0x7FEB352D)
    x = x ^ (x >> np.uint32(15))
    x = x * np.uint32(0x846CA68B)
    return x ^ (x >> np.uint32(16))


def _smooth(t):
    return t * t * (3.0 - 2.0 * t)


def _step(lo, hi, x):
    return _smooth(np.clip((x - lo) / (hi - lo), 0.0, 1.0))
