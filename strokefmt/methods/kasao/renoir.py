"""Renoir (Kasao and Miyata 4.4.2): "two levels of detail ... the important parts are drawn in detail, and the
others are drawn roughly".

- the rough areas: connected segments of the homogeneous areas, each with duplicated strokes placed along
  its secondary principal axis (styles.duplicate), drawn as soft overlapping dabs so the duplicates show (in
  a partition brush they vanished: each pixel goes to one stroke);
- the first-level areas ("the sky and the white shirt"): round strokes from single segments.  The paper's
  rule, level 1, selects nothing on ordinary photos (no area is fixed before the third or fourth merging), so
  the first levels are read as what the paper means by them: the earliest-fixed homogeneous areas, the levels
  that together hold FIRST_LEVELS of the homogeneous segments' area;
- the important parts, edges and high contrast (Figure 12 (c)'s black and white) and faces (found by
  imaging/faces.py): single segments, drawn last and crisp;
- "a color is faded into white according to the length of the stroke", by at most FADE (dark colours barely:
  dark stays dark).

Under them all, the chosen strokes as a partition, so no canvas shows through.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.painting import Painting
from strokefmt.methods.kasao.layers import as_layer, layered_header, lighter, painting

#: The share of the homogeneous area the "first-level" areas hold (the earliest-fixed levels).
FIRST_LEVELS = 0.25
#: Most a stroke fades to white, reached by strokes as long as a third of the canvas diagonal.
FADE = 0.35


def first_levels(strokes: np.ndarray) -> int:
    """The highest merging level of the first-level areas: the smallest level L such that the homogeneous
    single segments fixed at levels <= L hold FIRST_LEVELS of their area (0 when there are none).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.4 and 4.4.2.
    """
    single = strokes[(strokes["unit"] == 0) & (strokes["class"] == 2)]
    if len(single) == 0:
        return 0
    levels = np.unique(single["level"])
    share = np.array([single["area"][single["level"] <= v].sum() for v in levels]) / single["area"].sum()
    return int(levels[np.argmax(share >= FIRST_LEVELS)])


def faded(strokes: np.ndarray, diagonal: float) -> np.ndarray:
    """The strokes faded towards white by their length: L* raised (as layers.lighter), chroma lowered.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.2.
    """
    amount = np.clip(strokes["size"].astype(np.float64) / (diagonal / 3), 0, 1) * FADE
    out = lighter(strokes, amount)
    out["g"] = strokes["g"] * (1 - 0.5 * amount)
    out["b"] = strokes["b"] * (1 - 0.5 * amount)
    return out


def renoir(photo: np.ndarray) -> Painting:
    """Renoir (4.4.2): rough areas as duplicated dabs, the first-level areas round, the important parts fine.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.2.
    """
    from strokefmt.imaging.faces import face_boxes, in_boxes
    from strokefmt.methods.kasao.painter import AlgorithmicOptions, paint
    from strokefmt.methods.kasao.style_operators import duplicate

    rgb = np.asarray(photo, np.float64)[..., :3]
    analysis = paint(rgb, AlgorithmicOptions(ta=150, units="all"))
    s = faded(analysis.strokes, float(np.hypot(analysis.header.width, analysis.header.height)))
    first = first_levels(s)
    faces = in_boxes(face_boxes(rgb), s["x"], s["y"])  # faces are important parts, drawn in detail too
    single, homogeneous = s["unit"] == 0, (s["class"] == 2) & ~faces
    rounds = s[single & homogeneous & (s["level"] <= first)].copy()
    rounds["thinness"] = 0.0
    details = s[single & ~homogeneous]
    rough = s[(s["unit"] == 2) & (s["level"] > first) & ~faces]
    dabs = duplicate(Painting(analysis.header, rough), np.ones(len(rough), bool), copies=2).strokes.copy()
    dabs["a"] = 0.6
    header = layered_header(analysis)
    base = np.concatenate([rough, rounds, details])
    layers = [as_layer(header, base, 0, "legacy"), as_layer(header, dabs, 1, "ellipse"),
              as_layer(header, rounds, 2, "circle"), as_layer(header, details, 3, "ellipse")]
    result = painting(header, layers)
    result.header.meta["painter"] = "renoir"
    return result
