"""Paint media: what the strokes are made of, so a print reads as paint rather than as flat shapes.

``oil`` (the one medium so far) gives every stroke, whatever its brush:

- **bristle streaks** along it: a value noise over (across, along) in the stroke's own coordinates, seeded
  by the stroke's own values (not its place in the file, nor the pixel grid), so a render at twice the size
  shows the same brushwork, finer, and reordering a painting keeps its brushwork.  Two octaves, clumps and
  bristles; each fades out when its bristles come closer than about two pixels, so a small render is the
  large one's average instead of its alias;
- **a dry tail and frayed edges**: past 70 % of its length the brush runs out and the low bristles leave
  gaps, as the outer bristles do along its sides;
- **paint as a height field**: a thickness proportional to the stroke's width, thickest where the brush
  first touched, rounded across, thinning to the tail; each stroke covers most of the relief under it
  and adds its own, so paint piles where strokes overlap and is thin where one stroke lies alone;
- **impasto light**: the height field lit from one direction (the upper left by default), a diffuse term
  normalised so that flat paint keeps its colour, and a gloss that only slopes catch;
- **canvas weave**, optional: a plain weave under the paint, showing where the paint is thin.

All sizes are in the stroke's or the canvas's own units, so every resolution paints the same picture.  The
per-stroke work is compiled (strokefmt/kernels/csrc/medium.h) with this module's :func:`paint` as its numpy
twin; the light (:func:`finish`) is numpy over a band.  A band is drawn with one row (and column) more on each
side inside the image, so the relief's slopes at its edges are those of a single pass.

Other media worth having, not built yet: gouache (matte and opaque: the streaks without relief or gloss),
pastel (the paper's tooth catching the pigment: coverage thresholded by a grain), watercolour (transparent
glazes with darkened edges and granulation; it needs a wet layer that spreads, not the painter's "over").
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

import numpy as np

from strokefmt.format.errors import StrokeError

#: Bristle clumps across a stroke, and the fewest and most bristles (csrc/medium.h, MEDIUM_CLUMPS, MEDIUM_BRISTLES_*).
CLUMPS, BRISTLES_MIN, BRISTLES_MAX = 5.0, 6.0, 400.0
#: Widths (pixels) past which paint is no thicker, and length over width past which a stroke streaks no
#: longer (csrc/medium.h, MEDIUM_MAX_BODY, MEDIUM_MAX_ALONG): past them a height or a lattice index overflows.
MAX_BODY, MAX_ALONG = 65536.0, 1.0e6
#: A bristle's width as a fraction of the canvas's longer side (1 mm on a 1 m canvas).
BRISTLE = 1 / 2000
#: Depth of the grooves the bristles leave, over the paint's thickness (csrc/medium.h, GROOVE).
GROOVE = 0.3
#: How far a footprint's rim wanders in, over its half size (csrc/medium.h, RAGGED).
RAGGED = 0.03
#: Of the streaks, the clumps' share (the rest the bristles'; csrc/medium.h, CLUMP_SHARE).
CLUMP_SHARE = 0.3
#: The weave's period as a fraction of the canvas's longer side (a fine linen: 0.8 mm threads on 1 m).
WEAVE_PERIOD = 1 / 360


@dataclass(frozen=True)
class Medium:
    """A paint medium's parameters (``strokes-render --medium``, or a painting's ``meta medium``).

    Parameters
    ----------
    name : str
        'oil'.
    streak : float
        How far the bristles lighten and darken the colour (0..1).
    thickness : float
        Paint thickness over the stroke's width.
    cover : float
        How much of the relief under it a stroke covers (0..1).
    dry : float
        How far the brush runs dry at the tail (0: never).
    relief : float
        Slope gain of the light (0: flat, no impasto).
    gloss : float
        Strength of the highlights on slopes facing the light.
    weave : float
        Height of the canvas weave relative to its period (0: no weave).
    light : float
        Direction the light comes from, degrees counter-clockwise from the right (135: upper left).
    """

    name: str = "oil"
    streak: float = 0.13
    thickness: float = 0.01
    cover: float = 0.7
    dry: float = 0.15
    relief: float = 0.3
    gloss: float = 0.04
    weave: float = 0.0
    light: float = 135.0

    def kernel_params(self, pitch: float) -> np.ndarray:
        """The M_* row of csrc/medium.h, for bristles ``pitch`` pixels wide."""
        return np.array([self.streak, self.thickness, self.cover, self.dry, pitch], np.float64)

    def as_meta(self) -> dict:
        """The ``meta medium`` object that gives this medium back (only what differs from the defaults)."""
        base = MEDIA[self.name]
        return {"name": self.name, **{k: v for k, v in asdict(self).items() if k != "name" and getattr(base, k) != v}}


MEDIA = {"oil": Medium()}
#: The ranges of the numeric parameters (a meta medium is untrusted input).
RANGES = {"streak": (0, 1), "thickness": (0, 1), "cover": (0, 1), "dry": (0, 1), "relief": (0, 10),
          "gloss": (0, 4), "weave": (0, 1), "light": (-360, 360)}


def medium_from(value, source: str = "meta medium", name: str | None = None) -> Medium | None:
    """The medium a painting's ``meta medium`` or a ``--medium`` value names: 'oil', 'none', or an object
    ``{"name": "oil", "weave": 0.3, ...}``; None for 'none'.  ``name`` is the stroke file the errors name.

    Raises
    ------
    StrokeError
        'value' for an unknown medium or parameter, or a number out of its range.
    """
    if value is None or value == "none":
        return None
    if isinstance(value, str):
        value = {"name": value}
    if not isinstance(value, dict) or not isinstance(value.get("name"), str):
        raise StrokeError("value", f"{source}: {value!r} is not a medium name nor an object with a name", name)
    medium = value["name"]
    if medium not in MEDIA:
        raise StrokeError("value", f"{source}: unknown medium {medium!r}: use {', '.join(MEDIA)} or none", name)
    known = {f.name for f in fields(Medium)} - {"name"}
    changes = {}
    for key, number in value.items():
        if key == "name":
            continue
        if key not in known:
            raise StrokeError("value", f"{source}: {medium} has no parameter {key!r} "
                                       f"(it has {', '.join(sorted(known))})", name)
        lo, hi = RANGES[key]
        if isinstance(number, bool) or not isinstance(number, (int, float)) or not lo <= number <= hi:
            raise StrokeError("value", f"{source}: {key} {number!r} is not a number in [{lo}, {hi}]", name)
        changes[key] = float(number)
    return Medium(**{**asdict(MEDIA[medium]), **changes})


def parse_option(text: str) -> Medium | None:
    """``--medium NAME[,KEY=VALUE...]`` (``oil,weave=0.4,light=90``)."""
    name, *pairs = [t.strip() for t in text.split(",")]
    value = {"name": name}
    for pair in pairs:
        key, sep, number = pair.partition("=")
        try:
            value[key.strip()] = float(number)
        except ValueError:
            raise StrokeError("usage", f"--medium: {pair!r} is not KEY=NUMBER") from None
        if not sep:
            raise StrokeError("usage", f"--medium: {pair!r} is not KEY=NUMBER")
    if name == "none" and pairs:
        raise StrokeError("usage", "--medium none takes no parameters")
    try:
        return medium_from(value if name != "none" else "none", "--medium")
    except StrokeError as exc:  # a bad option is a usage error, not bad data
        raise StrokeError("usage", exc.message) from None


def footprint_scale() -> float:
    """How much longer and wider a stroke must be for its oil footprint to cover the area of its rectangle:
    the superellipse |x|^8 + |y|^8 <= 1 holds 4 G(1 + 1/8)^2 / G(1 + 2/8) of the square's 4 (97.8 %), and its
    rim wanders in by RAGGED / 2 of the half size on average (a painter that searched a rectangle of paint
    draws it this much larger in oil)."""
    from math import gamma, sqrt
    area = gamma(1 + 1 / 8) ** 2 / gamma(1 + 2 / 8) * (1 - RAGGED / 2) ** 2
    return 1 / sqrt(area)


def stroke_seeds(strokes) -> np.ndarray:
    """Each stroke's seed (uint32 as float64): a hash of its x, y, size and direction as float32 bits, so the
    grain belongs to the stroke wherever it is drawn or however the painting is ordered."""
    seed = np.full(len(strokes), 0x811C9DC5, np.uint32)
    for name in ("x", "y", "size", "direction"):
        bits = np.ascontiguousarray(strokes[name], dtype=np.float32).view(np.uint32)
        seed = _mix(seed ^ bits)
    return seed.astype(np.float64)


def _mix(x: np.ndarray) -> np.ndarray:
    """lowbias32 (csrc/medium.h, medium_mix), on uint32 arrays."""
    x = np.asarray(x, np.uint32)
    x = x ^ (x >> np.uint32(16))
    x = x * np.uint32(0x7FEB352D)
    x = x ^ (x >> np.uint32(15))
    x = x * np.uint32(0x846CA68B)
    return x ^ (x >> np.uint32(16))


def _cell(seed: np.uint32, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    mixed = i.astype(np.uint32) * np.uint32(0x9E3779B1) + j.astype(np.uint32) * np.uint32(0x85EBCA77)
    return _mix(seed ^ (mixed + np.uint32(0x632BE5AB))) * (1.0 / 4294967296.0)


def _smooth(t):
    return t * t * (3.0 - 2.0 * t)


def _step(lo, hi, x):
    return _smooth(np.clip((x - lo) / (hi - lo), 0.0, 1.0))


def _noise(seed: np.uint32, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    fx, fy = np.floor(x), np.floor(y)
    sx, sy = _smooth(x - fx), _smooth(y - fy)
    i, j = fx.astype(np.int64), fy.astype(np.int64)
    a, b = _cell(seed, i, j), _cell(seed, i + 1, j)
    c, d = _cell(seed, i, j + 1), _cell(seed, i + 1, j + 1)
    top, bottom = a + (b - a) * sx, c + (d - c) * sx
    return top + (bottom - top) * sy


def paint(params: np.ndarray, seed: float, length: float, width: float, u, v, rgb, alpha, height):
    """One stroke's pixels in the medium (csrc/medium.h, medium_paint, to float rounding).

    Parameters
    ----------
    params : (5,) float64
        Medium.kernel_params().
    seed, length, width : float
        The stroke's seed, and its length and width in pixels.
    u, v : arrays
        Where each pixel lies along the stroke (0 at its start, 1 at its end) and across it (-1..1).
    rgb : (..., 3) array
        Straight colours in the blending space.
    alpha : array
        Coverage times the stroke's alpha.
    height : float32 array
        The paint under the stroke, updated in place.

    Returns
    -------
    (rgb, alpha)
        The streaked colours and the alpha left by the dry tail.
    """
    streak_k, thickness, cover, dry_k, pitch = (float(x) for x in params)
    u, v = np.clip(u, 0.0, 1.0), np.clip(v, -1.0, 1.0)
    s = np.uint32(int(seed))
    across, along = (v + 1.0) * 0.5, u * min(length / max(width, 1e-9), MAX_ALONG)
    bristles = min(max(width / pitch, BRISTLES_MIN), BRISTLES_MAX)
    wc, wf = float(_step(0.8, 2.5, width / CLUMPS)), float(_step(0.8, 2.5, width / bristles))
    nc = _noise(s, across * CLUMPS, along * 0.15)
    nf = _noise(s ^ np.uint32(0x5BD1E995), across * bristles, along * 0.35 * bristles / 17.0)
    streak = wc * (2.0 * nc - 1.0) * CLUMP_SHARE + wf * (2.0 * nf - 1.0) * (1.0 - CLUMP_SHARE)
    rgb = rgb * (1.0 + streak_k * streak)[..., None]
    # the bristles run dry past 70 % of the length, and the outer ones leave a frayed edge
    dry = np.where(u > 0.7, (u - 0.7) / 0.3 * dry_k, 0.0)
    edge = np.where(np.abs(v) > 0.8, (np.abs(v) - 0.8) * 2.5, 0.0)
    dry = np.maximum(dry, 0.6 * edge * dry_k)
    alpha = alpha * _step(dry - 0.12, dry + 0.12, 0.5 + 0.5 * streak)
    # a brush's footprint has no corners: a superellipse |2u - 1|^8 + v^8 <= 1 with a ragged rim
    t2 = (2.0 * u - 1.0) * (2.0 * u - 1.0)
    t4, v4 = t2 * t2, v * v * v * v
    r = np.sqrt(np.sqrt(np.sqrt(t4 * t4 + v4 * v4)))
    rim = 1.0 - RAGGED * _noise(s ^ np.uint32(0x27D4EB2D), u * 6.0, (v + 1.0) * 3.0)
    alpha = alpha * np.clip(0.5 - (r - rim) * 0.5 * min(length, width), 0.0, 1.0)
    # a rounded bead of paint, thickest where the brush first touched, thinning to the tail
    taper, v2 = _step(0.0, 0.12, u) * (1.0 - 0.85 * _step(0.8, 1.0, u)), v * v
    profile = 1.0 - v2
    load = (1.0 - 0.5 * u * u) * (1.0 + 0.3 * np.exp(-u / 0.1)) * taper
    groove = wf * (2.0 * nf - 1.0)  # the grooves the bristles leave: fine, so a print shows them, its average not
    laid = thickness * min(width, MAX_BODY) * load * profile * (1.0 + GROOVE * groove)
    covered = alpha * cover * profile * taper  # the relief under it goes as smoothly
    height[...] = (height * (1.0 - covered) + alpha * laid).astype(np.float32)
    return rgb, alpha


def paint_window(params: np.ndarray, mark, u, v, rgb, alpha, height: np.ndarray):
    """:func:`paint` on the pixels of a stamp's or path's window that it covers (``alpha > 0``), ``mark`` its
    (seed, length, width); ``height`` the layer's window, updated in place.  Returns the window's colours and
    alpha, as the kernels leave them."""
    covered = alpha > 0
    rgb = np.array(np.broadcast_to(np.asarray(rgb, np.float64), np.shape(alpha) + (3,)))
    alpha = np.asarray(alpha, np.float64).copy()
    laid = height[covered]
    rgb[covered], alpha[covered] = paint(params, *mark, u[covered], v[covered], rgb[covered], alpha[covered], laid)
    height[covered] = laid
    return rgb, alpha

