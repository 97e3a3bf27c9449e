"""Rendered pixels to 8-bit sRGB in one table lookup a sample, the same bytes as the formula.

Encoding a render for an 8-bit file (un-premultiply, linear to sRGB, round
to 0..255) cost more than drawing it when done with a power per sample.  A
float32 in [0, 1] is looked up by its top bits instead: the table has a
bucket for every value that shares its exponent and first 11 mantissa bits,
holding the level every value of the bucket encodes to.  The few buckets
that straddle a level boundary are marked, and only their samples are
computed by the formula, so the result is the formula's exactly.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb

#: Mantissa bits dropped in the bucket index: 2**20 buckets cover [0, 1].
SHIFT = 12
_AMBIGUOUS = 256
_table = None


def exact_levels(v: np.ndarray) -> np.ndarray:
    """The formula: ``round(255 * srgb(v))`` for linear values, as uint8 (values clipped to [0, 1])."""
    return np.round(np.clip(linear_to_srgb(v), 0, 1) * 255).astype(np.uint8)


def _levels_table() -> np.ndarray:
    global _table
    if _table is None:
        top = np.float32(1.0).view(np.uint32) >> SHIFT
        idx = np.arange(top + 1, dtype=np.uint32)
        lo = (idx << SHIFT).view(np.float32)
        hi = np.minimum(((idx << SHIFT) | np.uint32((1 << SHIFT) - 1)).view(np.float32), np.float32(1.0))
        a, b = exact_levels(lo), exact_levels(hi)
        _table = np.where(a == b, a.astype(np.uint16), np.uint16(_AMBIGUOUS))
    return _table


def linear_to_srgb8(v: np.ndarray) -> np.ndarray:
    """8-bit sRGB levels of linear values ``v`` (any shape), exactly :func:`exact_levels` of them."""
    flat = np.clip(np.asarray(v, np.float32), 0, 1).ravel()
    flat[np.isnan(flat)] = 0
    out = _levels_table()[flat.view(np.uint32) >> SHIFT]
    ambiguous = np.flatnonzero(out == _AMBIGUOUS)
    if len(ambiguous):
        out[ambiguous] = exact_levels(flat[ambiguous])
    return out.astype(np.uint8).reshape(np.shape(v))


def encode_srgb8(premultiplied: np.ndarray, channels: int) -> np.ndarray:
    """Premultiplied linear RGBA rows (h, w, 4) to straight 8-bit sRGB with ``channels`` channels (3 or 4): the
    bytes of strokefmt.imaging.imageio.encode_pixels followed by its quantization."""
    rgb, alpha = premultiplied[..., :3], premultiplied[..., 3:4]
    straight = np.zeros(rgb.shape, np.float32)
    np.divide(rgb, np.maximum(alpha, 1e-12), out=straight, where=alpha > 0)
    out = np.empty(premultiplied.shape[:2] + (channels,), np.uint8)
    out[..., :3] = linear_to_srgb8(straight)
    if channels == 4:
        out[..., 3:] = np.round(np.clip(alpha, 0, 1) * 255).astype(np.uint8)
    return out
