"""Noise on stroke attributes (Haeberli: "adding noise to brush stroke
locations, color, size or direction")."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.parts import follow, shift_parts
from strokefmt.format.paths import WholeStrokes, has_paths
from strokefmt.format.schema import colour_range

DISTRIBUTIONS = ("gaussian", "uniform")
_ATTRIBUTES = ("position", "color", "alpha", "size", "direction")


@dataclass
class NoiseAmounts:
    """How much noise each attribute gets; 0 leaves it untouched.

    Attributes
    ----------
    position : float
        Canvas units: the standard deviation (gaussian) or half-width
        (uniform) of the offset added to ``x`` and ``y``.
    color : float
        Added to each colour component, in the colour space's units
        (sRGB: 0..1); results are clipped to the valid range.
    alpha : float
        Added to ``a``, clipped to [0, 1].
    size : float
        Relative: ``size *= 1 + n``, kept >= 0.
    direction : float
        Degrees added to ``direction``.
    """

    position: float = 0.0
    color: float = 0.0
    alpha: float = 0.0
    size: float = 0.0
    direction: float = 0.0


class Noiser:
    """Add noise chunk by chunk, independent of how the stream is chunked.

    Every attribute draws from its own generator (spawned from ``seed``), so
    the noise a stroke gets depends only on its position in the stream and
    the seed, not on chunk boundaries.
    """

    def __init__(self, header, amounts: NoiseAmounts, *, seed: int = 0, distribution: str = "gaussian"):
        if distribution not in DISTRIBUTIONS:
            raise StrokeError("usage", f"distribution {distribution!r}: use gaussian or uniform")
        for name in _ATTRIBUTES:
            value = getattr(amounts, name)
            if not np.isfinite(value) or value < 0:
                raise StrokeError("usage", f"--{name} amount must be a finite number >= 0, not {value}")
        self.header = header
        self.amounts = amounts
        self.distribution = distribution
        seqs = np.random.SeedSequence(seed).spawn(len(_ATTRIBUTES) + 4)
        self.rngs = {name: np.random.default_rng(s) for name, s in
                     zip(("x", "y", "r", "g", "b", "alpha", "size", "direction"), seqs)}
        self.ranges = colour_range(header.colorspace)
        self.paths = has_paths(header.names)
        self.whole = {key: WholeStrokes() for key in (*self.rngs, "hx", "hy")}

    def _draw(self, key, records, amount):
        rng, n = self.rngs[key], len(records)
        values = rng.normal(0.0, amount, n) if self.distribution == "gaussian" else rng.uniform(-amount, amount, n)
        # a path stroke (spec 1.7) takes its first record's draw at every point: it moves as a whole
        return self.whole[key].spread(records, values) if self.paths else values

    def __call__(self, records: np.ndarray, *, in_place: bool = False) -> np.ndarray:
        """Noisy strokes; with ``in_place`` the given array is changed and returned.

        A path stroke moves, turns, changes size and colour as a whole: every
        point gets its first record's offsets, and its direction noise turns
        the path about its first point.
        """
        a = self.amounts
        out = records if in_place else records.copy()
        direction_before, size_before = records["direction"].copy(), records["size"].copy()
        if a.direction:
            turn = self._draw("direction", records, a.direction)
            if self.paths:
                self._turn_paths(out, records, turn)
            out["direction"] = records["direction"] + turn
        if a.size:
            out["size"] = records["size"] * np.maximum(0.0, 1.0 + self._draw("size", records, a.size))
        if a.direction or a.size:
            follow(out, direction_before, size_before)  # curvature parts turn and scale with their stroke
        if a.position:
            dx, dy = self._draw("x", records, a.position), self._draw("y", records, a.position)
            out["x"] = out["x"] + dx
            out["y"] = out["y"] + dy
            shift_parts(out, dx, dy)
        if a.color:
            for key, (lo, hi) in zip("rgb", self.ranges):
                out[key] = np.clip(records[key] + self._draw(key, records, a.color), lo, hi)
        if a.alpha:
            out["a"] = np.clip(records["a"] + self._draw("alpha", records, a.alpha), 0.0, 1.0)
        return out

    def _turn_paths(self, out, records, turn) -> None:
        """Turn each path's points about its first point by ``turn`` degrees (counter-clockwise as displayed)."""
        hx = self.whole["hx"].spread(records, records["x"].astype(np.float64))
        hy = self.whole["hy"].spread(records, records["y"].astype(np.float64))
        t = np.radians(turn)
        dx, dy = records["x"] - hx, records["y"] - hy
        out["x"] = hx + dx * np.cos(t) + dy * np.sin(t)
        out["y"] = hy - dx * np.sin(t) + dy * np.cos(t)
