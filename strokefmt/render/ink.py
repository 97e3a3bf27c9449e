"""Ink: a marker's or felt pen's transparent dye (csrc/ink.c is its compiled twin).

Its density adds as a glaze's does (render/pigment.py), hiding ``hide`` of what lies under it at full strength
(a quarter: so that a painting made for opaque paint, ten strokes deep, is not black), so where two strokes of
one ink overlap it is 1.7x as dense as one (opaque paint would give the ink's own colour).  It pools a little
where the mark ends (``pool`` more density at the edge, over ``rim`` of the half width), its edge wanders by
``wobble`` of the half width (less than a watercolour's), the felt leaves faint ``lines`` along the stroke, the
paper's grain shows a little through it, and it has no relief.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.render.media import INK, SALT_STREAK, SALT_WOBBLE, OwnParameters, depth, noise2, places
from strokefmt.render.media import rim as rim_of


@dataclass(frozen=True)
class Ink(OwnParameters):
    """Ink's parameters (``--medium ink,KEY=V``)."""

    name: str = "ink"
    pool: float = 0.3
    rim: float = 0.08
    grain: float = 0.15
    lines: float = 0.03
    wobble: float = 0.015
    glaze: float = 1.0
    hide: float = 0.25

    kind = INK
    space = "density"
    ground = 0.0
    ranges = {"pool": (0, 4), "rim": (0.01, 1), "grain": (0, 1), "lines": (0, 1), "wobble": (0, 0.5),
              "glaze": (0, 1), "hide": (0, 1)}



def row(params: np.ndarray, mark, u, v, inside, alpha, paper):
    """csrc/ink.c, ink_row: the density factor (tone) and alpha of a stroke's pixels."""
    pool, rim, grain, lines, wobble = (float(x) for x in params[8:13])
    seed, u, v, along = places(mark, u, v)
    half = 0.5 * max(mark[2], 1e-9)
    rim = max(rim, 1e-6)
    inward = depth(mark, u, v, inside) - wobble * noise2(seed ^ np.uint32(SALT_WOBBLE), along * 4.0, v * 1.5)
    felt = 2.0 * noise2(seed ^ np.uint32(SALT_STREAK), along * 0.3, v * 9.0) - 1.0
    pooled = 1.0 + pool * rim_of(np.maximum(inward, 0.0) * (1.0 / rim))
    tone = pooled * (1.0 + lines * felt) * (1.0 + grain * (1.0 - 2.0 * paper.astype(np.float64)))
    return tone, alpha * np.clip(inward * half + 0.5, 0.0, 1.0)
