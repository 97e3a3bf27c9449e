"""Pastel, chalk and crayon: a dry, opaque pigment that catches on the paper's tooth (csrc/pastel.c is its
compiled twin).

The stroke's pressure is its alpha, falling off over the outer ``soft`` of its half width and streaked along it
(by ``smudge``) as the stick drags and smudges the pigment along its direction; the paper's grain (render/paper.py,
fixed to the canvas) gives each pixel the pressure it needs, ``tooth`` times its depth below the peaks.  A pixel
takes pigment where the pressure passes that, over a window ``catch`` wide, at ``opacity``: a light stroke covers
only the peaks, a heavy one fills the valleys too, and two strokes over one place show the same paper.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.render.media import PASTEL, SALT_STREAK, OwnParameters, _smooth, depth, noise2, places

#: A full stroke's pressure over the deepest valley's: it fills the tooth (csrc/pastel.c, PASTEL_REACH).
REACH = 1.2
#: The pigment on a peak is this much lighter than in a valley, so a full stroke still shows the paper
#: (csrc/pastel.c, PASTEL_SHEEN).
SHEEN = 0.16


@dataclass(frozen=True)
class Pastel(OwnParameters):
    """Pastel's parameters (``--medium pastel,KEY=V``)."""

    name: str = "pastel"
    tooth: float = 1.0
    soft: float = 0.25
    smudge: float = 0.25
    opacity: float = 0.95
    catch: float = 0.12

    kind = PASTEL
    space = "rgb"
    ground = 0.0
    ranges = {"tooth": (0, 1), "soft": (0.01, 1), "smudge": (0, 1), "opacity": (0, 1), "catch": (0.001, 1)}



def row(params: np.ndarray, mark, u, v, inside, alpha, paper):
    """csrc/pastel.c, pastel_row: the tone and alpha of a stroke's pixels."""
    tooth, soft, smudge, opacity, catch = (float(x) for x in params[8:13])
    seed, u, v, along = places(mark, u, v)
    half = 0.5 * max(mark[2], 1e-9)
    inward = depth(mark, u, v, inside)
    streak = 2.0 * noise2(seed ^ np.uint32(SALT_STREAK), along * 0.6, v * 7.0) - 1.0
    pressure = alpha * (0.5 + 0.5 * _smooth(np.clip(inward * (1.0 / max(soft, 1e-6)), 0.0, 1.0))) * (REACH + smudge * streak)
    needs = tooth * (1.0 - paper.astype(np.float64))
    caught = np.clip((pressure - needs) * (1.0 / max(catch, 1e-3)) + 0.5, 0.0, 1.0)
    tone = (1.0 + 0.04 * streak) * (1.0 + SHEEN * tooth * (paper.astype(np.float64) - 0.5))
    return tone, opacity * caught * np.clip(inward * half + 0.5, 0.0, 1.0)
