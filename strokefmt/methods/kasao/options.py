"""The Algorithmic Painter's options (img2strokes --method kasao), apart from its numpy work so that a tool
can build them without loading it."""

from __future__ import annotations

from dataclasses import dataclass

#: A merged area filling less of its stroke's ellipse than this is cut in pieces (kasao/split.py).
MIN_FILL = 0.8


@dataclass
class AlgorithmicOptions:
    """Options of the Algorithmic Painter: segmentation, merging threshold Ta, units and cuts.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.2-3.5.
    """
    segments: int | None = None
    compactness: float = 5.0
    ta: float = 80.0
    adaptive: bool = True
    units: str = "figure11"
    bend: float = 1.0
    min_fill: float = MIN_FILL
