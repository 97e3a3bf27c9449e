"""Rendered pixels to 8-bit sRGB in one table lookup a sample, the same bytes as the formula.

Encoding a render for an 8-bit file (un-premultiply, linear to sRGB, round
to 0..255) cost more than drawing it when done with a power per sample.  A
float32 in [0, 1] is looked up by its top bits instead: the table has a
bucket for every value that shares its exponent and first 11 mantissa bits,
holding the level every value of the bucket encodes to.  The few buckets
that straddle a level boundary are marked, and only their samples are
computed by the formula, so the result is the formula's exactly.

The compiled encoder (strokefmt/kernels/csrc/encode.c) does it all in one pass
per sample (un-premultiply, look up, compute the straddling ones, round the
alpha) on every core; the numpy version here is its reference and fallback.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb

#: Mantissa bits dropped in the bucket index: 2**20 buckets cover [0, 1].
SHIFT = 12
_AMBIGUOUS = 256
_table = None
_untabled = 0  # samples encoded before the table was made (_encode_compiled)


def exact_levels(v: np.ndarray) -> np.ndarray:
    """The formula: ``round(255 * srgb(v))`` for linear values, as uint8 (values clipped to [0, 1]), in float32
    as csrc/encode.c computes it, the power correctly rounded to float32 (numpy's own float32 power differs
    from C's powf by an ulp between releases, which moves a level where a value lies on a half)."""
    v = np.clip(np.asarray(v, np.float32), 0, 1)
    power = (np.maximum(v, np.float32(0.0031308)).astype(np.float64) ** np.float64(np.float32(1 / 2.4)))
    curve = np.float32(1.055) * power.astype(np.float32) - np.float32(0.055)
    srgb = np.where(v <= np.float32(0.0031308), v * np.float32(12.92), curve)
    return np.round(np.clip(srgb, 0, 1) * np.float32(255)).astype(np.uint8)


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


def _compiled():
    try:
        from strokefmt.kernels import _native as _kernels
        from strokefmt.kernels import threads_for
    except ImportError:
        return None
    return lambda pixels, out, h, w, *rest: _kernels.encode(pixels, out, h, w, *rest, threads_for(h * w))


def encode_srgb8(premultiplied: np.ndarray, channels: int, *, compiled: bool = True) -> np.ndarray:
    """Premultiplied linear RGBA rows (h, w, 4) to straight 8-bit sRGB with ``channels`` channels (3 or 4): the
    bytes of strokefmt.imaging.imageio.encode_pixels followed by its quantization (``compiled``: by the compiled
    kernel when it is built, else in numpy)."""
    kernel = _compiled() if compiled else None
    if kernel is not None:
        return _encode_compiled(kernel, premultiplied, channels, over_black=False, linear=True)
    rgb, alpha = premultiplied[..., :3], premultiplied[..., 3:4]
    straight = np.zeros(rgb.shape, np.float32)
    np.divide(rgb, np.maximum(alpha, 1e-12), out=straight, where=alpha > 0)
    out = np.empty(premultiplied.shape[:2] + (channels,), np.uint8)
    out[..., :3] = linear_to_srgb8(straight)
    if channels == 4:
        out[..., 3:] = np.round(np.clip(alpha, 0, 1) * 255).astype(np.uint8)
    return out


#: Until this many samples are encoded the compiled encoder computes the formula for each (the table costs a
#: million).
TABLE_SAMPLES = 1 << 21


def _encode_compiled(kernel, premultiplied, channels, *, over_black, linear):
    pixels = np.ascontiguousarray(premultiplied, np.float32)
    h, w = pixels.shape[:2]
    out = np.empty((h, w, channels), np.uint8)
    # the table once the samples encoded without it come to what it costs (one large image, or a process video's
    # many small tiles); once made, it serves every size
    global _untabled
    _untabled += h * w * 3 if _table is None else 0
    table = _levels_table() if _untabled >= TABLE_SAMPLES or _table is not None else np.zeros(0, np.uint16)
    kernel(pixels, out, h, w, channels, table, len(table), SHIFT, _AMBIGUOUS, int(over_black), int(linear))
    return out


def encode_over_black(premultiplied: np.ndarray, *, linear: bool) -> np.ndarray:
    """A rendered frame (premultiplied RGBA) as 8-bit sRGB over black (a video frame has no alpha):
    ``round(255 alpha srgb(straight))``, sRGB-encoded first when ``linear``."""
    kernel = _compiled()
    if kernel is not None:
        return _encode_compiled(kernel, premultiplied, 3, over_black=True, linear=linear)
    rgb, alpha = premultiplied[..., :3], np.clip(premultiplied[..., 3:4], 0, 1)
    straight = np.zeros(rgb.shape, np.float32)
    np.divide(rgb, np.maximum(premultiplied[..., 3:4], 1e-12), out=straight, where=premultiplied[..., 3:4] > 0)
    straight = np.clip(straight, 0, 1)
    if linear:
        straight = np.clip(linear_to_srgb(straight), 0, 1)
    return np.round(straight * alpha * np.float32(255)).astype(np.uint8)
