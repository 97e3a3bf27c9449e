"""Stroke and background colours in the blending space of a render (the transfer functions are in
strokefmt.format.colorspace)."""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb, srgb_to_linear

#: The blending spaces; a painting may name the one it was made for in ``meta`` (spec 1.6, key ``blend``).
BLENDS = ("linear", "srgb")


def painting_blend(header) -> str:
    """The blending a painting was made for: its ``meta`` ``blend`` when that names one of :data:`BLENDS`
    (strokes-relax and strokes-import record ``srgb``, as their peers blend), else ``linear``."""
    asked = header.meta.get("blend")
    return asked if asked in BLENDS else "linear"


def stroke_colours(header, strokes, *, blend: str = "linear") -> np.ndarray:
    """(n, 4) straight-alpha colours in the blending space.

    ``blend='linear'`` blends in linear light (physically right: a 50 %
    black stroke over white looks mid-grey); ``'srgb'`` blends the encoded
    values, as ordinary paint programs do.
    """
    rgb = np.stack([strokes["r"], strokes["g"], strokes["b"]], axis=1).astype(np.float32)
    if header.colorspace == "lab":
        rgb = lab_to_srgb(rgb)
    elif header.colorspace == "linear-srgb":
        rgb = linear_to_srgb(np.clip(rgb, 0, 1)) if blend == "srgb" else rgb
        return np.concatenate([rgb, strokes["a"].astype(np.float32)[:, None]], axis=1)
    if blend == "linear":
        rgb = srgb_to_linear(np.clip(rgb, 0, 1))
    return np.concatenate([rgb, strokes["a"].astype(np.float32)[:, None]], axis=1)


def background_colour(header, override=None, *, blend: str = "linear") -> np.ndarray:
    """The background wash as a premultiplied RGBA in the blending space."""
    bg = np.array(override if override is not None else header.background, np.float32)
    rgb = bg[:3]
    if header.colorspace == "lab" and override is None:
        rgb = lab_to_srgb(rgb[None])[0]
    elif header.colorspace == "linear-srgb" and override is None:
        rgb = linear_to_srgb(rgb) if blend == "srgb" else rgb
        return np.concatenate([rgb * bg[3], bg[3:]]).astype(np.float32)
    if blend == "linear":
        rgb = srgb_to_linear(np.clip(rgb, 0, 1))
    return np.concatenate([rgb * bg[3], bg[3:]]).astype(np.float32)


def lab_to_srgb(lab: np.ndarray) -> np.ndarray:
    """CIE L*a*b* (D65) to sRGB-encoded values, clipped to [0, 1] (strokefmt.format.colorspace holds the conversion)."""
    from strokefmt.format.colorspace import lab_to_linear
    return linear_to_srgb(np.clip(lab_to_linear(lab), 0, 1))
