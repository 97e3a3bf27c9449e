"""The format's colour spaces (spec 1.4): srgb, linear-srgb, lab; conversion between them, the sRGB
transfer functions, and Haeberli's luminance and the hue of stroke colours.

Plain numpy, so the plumbing tools (strokes-cat --colorspace) pay no image
library at start-up.  sRGB is IEC 61966-2-1; L*a*b* is CIE 1976 with the
D65 white of sRGB, the same white scikit-image and the renderer use.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import COLORSPACES, COLOUR_BOUNDS

#: Linear sRGB to CIE XYZ (D65), IEC 61966-2-1.
RGB_TO_XYZ = np.array([[0.4124564, 0.3575761, 0.1804375],
                       [0.2126729, 0.7151522, 0.0721750],
                       [0.0193339, 0.1191920, 0.9503041]])
XYZ_TO_RGB = np.linalg.inv(RGB_TO_XYZ)
WHITE_D65 = np.array([0.95047, 1.0, 1.08883])
_DELTA = 6.0 / 29.0


def srgb_to_linear(v, dtype=np.float32):
    """Decode sRGB values in [0, 1] to linear light, computed in ``dtype`` (images: float32)."""
    v = np.asarray(v, dtype)
    return np.where(v <= 0.04045, v / 12.92, ((np.maximum(v, 0.04045) + 0.055) / 1.055) ** 2.4).astype(dtype)


def linear_to_srgb(v, dtype=np.float32):
    """Encode linear light as sRGB, clipped to [0, 1] first, computed in ``dtype`` (images: float32)."""
    v = np.clip(np.asarray(v, dtype), 0.0, 1.0)
    return np.where(v <= 0.0031308, v * 12.92, 1.055 * np.maximum(v, 0.0031308) ** (1 / 2.4) - 0.055).astype(dtype)


#: Haeberli's luminance weights: lum = 0.3 r + 0.59 g + 0.11 b (strokes here, images in strokefmt.imaging.spice).
LUMA_WEIGHTS = (0.3, 0.59, 0.11)


def luminance(r, g, b, colorspace: str = "srgb") -> np.ndarray:
    """Haeberli's luminance ``0.3 r + 0.59 g + 0.11 b``; ``L*`` in lab."""
    if colorspace == "lab":
        return np.asarray(r, np.float64)
    wr, wg, wb = LUMA_WEIGHTS
    return wr * np.asarray(r, np.float64) + wg * np.asarray(g, np.float64) + wb * np.asarray(b, np.float64)


def hue(r, g, b, colorspace: str = "srgb") -> np.ndarray:
    """Hue angle in degrees, [0, 360): HSV hue for RGB, ``atan2(b*, a*)`` in lab.

    Grey (no chroma) has hue 0.
    """
    r, g, b = (np.asarray(c, np.float64) for c in (r, g, b))
    if colorspace == "lab":
        return np.degrees(np.arctan2(b, g)) % 360.0
    mx = np.maximum(np.maximum(r, g), b)
    mn = np.minimum(np.minimum(r, g), b)
    c = mx - mn
    safe = np.where(c > 0, c, 1.0)
    h = np.where(mx == r, ((g - b) / safe) % 6.0,
                 np.where(mx == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0))
    return np.where(c > 0, h * 60.0, 0.0) % 360.0


def lab_to_linear(lab: np.ndarray) -> np.ndarray:
    """CIE L*a*b* (n, 3) to linear sRGB (n, 3), unclipped (colours out of gamut fall outside 0..1)."""
    lab = np.asarray(lab, np.float64)
    fy = (lab[:, 0] + 16.0) / 116.0
    f = np.stack([fy + lab[:, 1] / 500.0, fy, fy - lab[:, 2] / 200.0], axis=1)
    xyz = np.where(f > _DELTA, f ** 3, 3 * _DELTA ** 2 * (f - 4 / 29)) * WHITE_D65
    return xyz @ XYZ_TO_RGB.T


def linear_to_lab(rgb: np.ndarray) -> np.ndarray:
    """Linear sRGB (n, 3) to CIE L*a*b* (n, 3)."""
    t = (np.asarray(rgb, np.float64) @ RGB_TO_XYZ.T) / WHITE_D65
    f = np.where(t > _DELTA ** 3, np.cbrt(np.maximum(t, _DELTA ** 3)), t / (3 * _DELTA ** 2) + 4 / 29)
    return np.stack([116 * f[:, 1] - 16, 500 * (f[:, 0] - f[:, 1]), 200 * (f[:, 1] - f[:, 2])], axis=1)


def convert_colours(rgb: np.ndarray, source: str, target: str) -> np.ndarray:
    """Colours (n, 3) of colour space ``source`` in colour space ``target`` (float64), inside its bounds.

    Colours a target cannot hold are clipped to its range (spec 1.4):
    srgb to 0..1, linear-srgb to 0 and above, lab's L* to 0..100.
    """
    for space in (source, target):
        if space not in COLORSPACES:
            raise StrokeError("usage", f"colour space {space!r}: use one of {', '.join(COLORSPACES)}")
    rgb = np.asarray(rgb, np.float64).reshape(-1, 3)
    if source == target:
        return rgb.copy()
    linear = {"srgb": lambda v: srgb_to_linear(v, np.float64), "linear-srgb": np.asarray,
              "lab": lab_to_linear}[source](rgb)
    if target == "srgb":
        out = linear_to_srgb(linear, np.float64)
    elif target == "lab":
        out = linear_to_lab(np.clip(linear, 0.0, None))
    else:
        out = linear
    for column, (lo, hi) in COLOUR_BOUNDS[target].items():
        i = "rgb".index(column)
        out[:, i] = np.clip(out[:, i], lo, hi)
    return out
