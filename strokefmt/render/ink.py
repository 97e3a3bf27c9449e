"""Ink: a marker's or felt pen's transparent dye, a wash (render/media.py, wash) with a felt's noises (csrc/ink.c
and csrc/watercolor.c's wash_row are its compiled twin).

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

from strokefmt.render.media import INK, SALT_STREAK, SALT_WOBBLE, OwnParameters, wash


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



#: A felt pen's noises (csrc/ink.c, ink_init): each one's salt and its scales along (in widths) and across, the
#: edge's wobble's and the felt's lines'.
NOISES = ((SALT_WOBBLE, 4.0, 1.5), (SALT_STREAK, 0.3, 9.0))


def row(params: np.ndarray, mark, u, v, inside, alpha, paper):
    """csrc/watercolor.c, wash_row with ink.c's noises: the density factor (tone) and alpha of a stroke's pixels."""
    return wash(params, mark, u, v, inside, alpha, paper, NOISES)
