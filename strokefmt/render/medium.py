"""Paint media: what the strokes are made of, so a print reads as paint rather than as flat shapes.

``oil`` paints every stroke, whatever its brush, with a brush of bristles
(strokefmt/render/bristles.py tells the model, after Strassmann's hairy brushes and Baxter et al.'s DAB):

- **bristle tracks**: each track lighter or darker, raised or grooved, dashed along; octaves from a few
  clumps to the single bristles, a number across the brush (not a width on the canvas), so a lone stroke
  shows its brushwork at every print size;
- **a ragged mark**: a blunt start, sides that wander, close in as the brush lifts and splay into single
  tracks, and a dry tail whose tracks break up and end apart;
- **grain fixed to the stroke**: seeded by the stroke's own values (:func:`stroke_seeds`), not its place in
  the file nor the pixel grid, so a render at twice the size shows the same marks, finer, and reordering a
  painting keeps them;
- **paint as a height field**: a thickness proportional to the stroke's width, thickest where the brush
  first touched, rounded across, thinning to the tail; each stroke covers most of the relief under it
  and adds its own, so paint piles where strokes overlap and is thin where one stroke lies alone;
- **impasto light**: the height field lit from one direction (the upper left by default), a diffuse term
  normalised so that flat paint keeps its colour, and a gloss that only slopes catch (render/impasto.py);
- **canvas weave**, optional: a plain weave under the paint, showing where the paint is thin.

All sizes are in the stroke's or the canvas's own units, so every resolution paints the same picture.  The
per-stroke work is compiled (strokefmt/kernels/csrc/medium.c) with render/bristles.py as its numpy twin; the
light is compiled too (csrc/light.c) with impasto.light_numpy its twin.  A band is drawn with one row (and
column) more on each side inside the image, so the relief's slopes at its edges are those of a single pass.

Beside oil, ``watercolor``, ``ink`` and ``pastel`` (render/media.py tells the family: one module and one kernel
file each, their registry here); gouache, matte opaque paint, is the next worth having.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from functools import lru_cache

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.render.ink import Ink
from strokefmt.render.media import OIL, _mix, _smooth, _step  # noqa: F401  (bristles.py's, impasto.py's)
from strokefmt.render.pastel import Pastel
from strokefmt.render.watercolor import Watercolor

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
        How far the brush runs dry: its tracks break up over the last 0.6 dry of the stroke (0: never).
    bristles : float
        The finest streaks' number across a brush a fifth of the canvas wide (a real brush has a few dozen to a
        few hundred); a narrower one has as many times the square root of its part of that, at least 48.
    splay : float
        How far the outer bristles splay and the sides wander (0: clean sides).
    relief : float
        Slope gain of the light (0: flat, no impasto).
    gloss : float
        Strength of the highlights on slopes facing the light.
    weave : float
        Height of the canvas weave relative to its period (0: no weave).
    ground : float
        Opacity of the toned ground laid where two strokes or more cover the canvas, so the gaps between
        ragged marks show the painting's own colours, not the wash (render/underpainting.py; 0: none).
    light : float
        Direction the light comes from, degrees counter-clockwise from the right (135: upper left).
    """

    name: str = "oil"
    streak: float = 0.18
    thickness: float = 0.01
    cover: float = 0.7
    dry: float = 0.35
    bristles: float = 256.0
    splay: float = 0.6
    relief: float = 0.3
    gloss: float = 0.04
    weave: float = 0.0
    ground: float = 1.0
    light: float = 135.0
    mix: str = "over"

    kind = OIL
    choices = {"mix": ("over", "pigment")}

    @property
    def space(self) -> str:
        """The canvas's values while it paints: colour, or K/S for paint mixed as pigment (render/pigment.py)."""
        return "ks" if self.mix == "pigment" else "rgb"

    def kernel_params(self, side: float) -> np.ndarray:
        """The M_* row of csrc/medium.h, on a canvas whose longer side is ``side`` pixels (M_P0: mixed as
        pigment)."""
        row = np.zeros(15, np.float64)  # (M_COUNT)
        row[:7] = self.streak, self.thickness, self.cover, self.dry, self.bristles, self.splay, side
        row[8] = self.mix == "pigment"
        return row

    def as_meta(self) -> dict:
        """The ``meta medium`` object that gives this medium back (only what differs from the defaults)."""
        base = MEDIA[self.name]
        return {"name": self.name, **{k: v for k, v in asdict(self).items() if k != "name" and getattr(base, k) != v}}


#: The ranges of oil's numeric parameters (a meta medium is untrusted input).
RANGES = {"streak": (0, 1), "thickness": (0, 1), "cover": (0, 1), "dry": (0, 1), "bristles": (6, 1024),
          "splay": (0, 1), "relief": (0, 10),
          "gloss": (0, 4), "weave": (0, 1), "ground": (0, 1), "light": (-360, 360)}
Medium.ranges = RANGES
#: The media ``--medium`` and ``meta medium`` name, each at its defaults (render/media.py tells the family).
MEDIA = {"oil": Medium(), "watercolor": Watercolor(), "ink": Ink(), "pastel": Pastel()}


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
    base = MEDIA[medium]
    known = {f.name for f in fields(base)} - {"name"}
    changes = {}
    for key, number in value.items():
        if key == "name":
            continue
        if key not in known:
            raise StrokeError("value", f"{source}: {medium} has no parameter {key!r} "
                                       f"(it has {', '.join(sorted(known))})", name)
        changes[key] = _parameter(base, key, number, source, name)
    return replace(base, **changes)


def _parameter(base, key: str, value, source: str, name):
    """A medium's parameter ``key`` checked: one of its words (``mix``), or a number in its range."""
    choices = getattr(base, "choices", {}).get(key)
    if choices is not None:
        if value not in choices:
            raise StrokeError("value", f"{source}: {key} {value!r} is not one of {', '.join(choices)}", name)
        return value
    lo, hi = base.ranges[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not lo <= value <= hi:
        raise StrokeError("value", f"{source}: {key} {value!r} is not a number in [{lo}, {hi}]", name)
    return float(value)


def parse_option(text: str) -> Medium | None:
    """``--medium NAME[,KEY=VALUE...]`` (``oil,weave=0.4,light=90``, ``oil,mix=pigment``)."""
    name, *pairs = [t.strip() for t in text.split(",")]
    value = {"name": name}
    words = set().union(*(getattr(m, "choices", {}) for m in MEDIA.values()))
    for pair in pairs:
        key, sep, number = (t.strip() for t in pair.partition("="))
        if not sep:
            raise StrokeError("usage", f"--medium: {pair!r} is not KEY=NUMBER")
        try:
            value[key] = number if key in words else float(number)
        except ValueError:
            raise StrokeError("usage", f"--medium: {pair!r} is not KEY=NUMBER") from None
    if name == "none" and pairs:
        raise StrokeError("usage", "--medium none takes no parameters")
    try:
        return medium_from(value if name != "none" else "none", "--medium")
    except StrokeError as exc:  # a bad option is a usage error, not bad data
        raise StrokeError("usage", exc.message) from None


#: footprint_scale of the built-in media as measure_footprint gives it (tests/test_medium_marks.py measures it
#: again, so a change to the brush that moves it fails until this is updated): measuring costs 0.2-1.3 s, and a
#: painter for the medium pays it in every process.
FOOTPRINT_SCALE = {"oil": 1.1793688857429823}


def footprint_scale(name: str = "oil") -> float:
    """How much longer and wider a stroke must be for its mark in the medium to cover the area of its rectangle
    (a painter that searched a rectangle of paint draws it this much larger): :func:`measure_footprint`, as
    recorded for the built-in media."""
    return FOOTPRINT_SCALE[name] if name in FOOTPRINT_SCALE else measure_footprint(name)


@lru_cache(maxsize=None)
def measure_footprint(name: str = "oil") -> float:
    """One over the square root of a mark's mean coverage in the medium ``name``, measured on the numpy brush
    (render/bristles.py) over 64 seeds at 192 x 64 pixels."""
    from strokefmt.render.bristles import paint
    params = MEDIA[name].kernel_params(64 / 0.2)  # a brush of 64 px, a fifth of the canvas
    u, v = np.meshgrid((np.arange(192) + 0.5) / 192, (np.arange(64) + 0.5) / 32 - 1)
    covered = [paint(params, seed * 7919.0, 192.0, 64.0, u, v, np.ones(u.shape + (3,)), np.ones(u.shape),
                     np.zeros(u.shape, np.float32))[1].mean() for seed in range(64)]
    return float(1 / np.sqrt(np.mean(covered)))


def stroke_seeds(strokes) -> np.ndarray:
    """Each stroke's seed (uint32 as float64): a hash of its x, y, size and direction as float32 bits, so the
    grain belongs to the stroke wherever it is drawn or however the painting is ordered."""
    seed = np.full(len(strokes), 0x811C9DC5, np.uint32)
    for name in ("x", "y", "size", "direction"):
        bits = np.ascontiguousarray(strokes[name], dtype=np.float32).view(np.uint32)
        seed = _mix(seed ^ bits)
    return seed.astype(np.float64)
