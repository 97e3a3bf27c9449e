"""A debug rendering of the classification, coloured like Kasao and Miyata's Figure 6."""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting

#: Colours of the merging levels 1, 2, 3, ... (Figure 6: light blue, light green, green, dark green, dark red...).
LEVEL_COLOURS = np.array([
    (0.55, 0.80, 1.00), (0.65, 0.95, 0.55), (0.20, 0.70, 0.25), (0.05, 0.40, 0.15), (0.55, 0.10, 0.10),
    (0.95, 0.75, 0.30), (0.60, 0.40, 0.80), (0.30, 0.55, 0.75), (0.85, 0.45, 0.60), (0.50, 0.50, 0.20),
])


def classes_as_colours(painting: Painting) -> Painting:
    """The painting with every stroke coloured by its class (edges black, high contrast white,
    homogeneous areas by the merging level they were fixed at, unclassified grey), in sRGB.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.4.2, Figure 6 (results
    of segment merging).
    """
    names = painting.header.names
    if "class" not in names:
        raise StrokeError("usage", "the strokes have no class column (paint them with the Algorithmic Painter)")
    header = painting.header.copy()
    header.colorspace = "srgb"
    header.background = (1, 1, 1, 1)
    s = painting.strokes.copy()
    klass = s["class"].astype(np.int64)
    level = s["level"].astype(np.int64) if "level" in names else np.ones(len(s), np.int64)
    rgb = np.full((len(s), 3), 0.6)
    homogeneous = klass == 2
    rgb[homogeneous] = LEVEL_COLOURS[(np.maximum(level[homogeneous], 1) - 1) % len(LEVEL_COLOURS)]
    rgb[klass == 1] = 0.0
    rgb[klass == 3] = 1.0
    s["r"], s["g"], s["b"] = rgb.T
    s["a"] = 1
    return Painting(header, s)
