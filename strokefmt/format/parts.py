"""A stroke's curvature parts move with it (spec 1.3: the centroids ``xa``..``yc`` of parts A, B and C).

The curved brush bends a stroke through its parts' centroids (Kasao and Miyata, Equations 5-9), measured in
the stroke's own frame; an editor that turns a stroke or changes its size without moving them folds the
parabola into a needle.  Every operator that changes ``direction`` or ``size`` calls :func:`follow` with the
values before and after, so the parts keep their place in the stroke's frame.
"""

from __future__ import annotations

import numpy as np

PARTS = (("xa", "ya"), ("xb", "yb"), ("xc", "yc"))


def has_parts(names) -> bool:
    return all(x in names and y in names for x, y in PARTS)


def follow(records: np.ndarray, direction_before, size_before) -> None:
    """Turn and scale each stroke's part centroids about its centre (x, y) as its direction went from
    ``direction_before`` to ``records["direction"]`` (degrees, counter-clockwise as displayed) and its size from
    ``size_before`` to ``records["size"]``; in place, and nothing without the part columns."""
    if records.dtype.names is None or not has_parts(records.dtype.names) or not len(records):
        return
    turn = np.radians(records["direction"].astype(np.float64) - np.asarray(direction_before, np.float64))
    before = np.asarray(size_before, np.float64)
    scale = np.where(before > 0, records["size"].astype(np.float64) / np.where(before > 0, before, 1.0), 1.0)
    cx, cy = records["x"].astype(np.float64), records["y"].astype(np.float64)
    cos, sin = np.cos(turn) * scale, np.sin(turn) * scale
    for x, y in PARTS:
        dx, dy = records[x] - cx, records[y] - cy
        records[x] = cx + dx * cos + dy * sin  # y grows downwards: a counter-clockwise turn as displayed
        records[y] = cy - dx * sin + dy * cos


def shift_parts(records: np.ndarray, dx, dy) -> None:
    """Move each stroke's part centroids by (dx, dy), as its centre moved; nothing without the part columns."""
    if records.dtype.names is None or not has_parts(records.dtype.names):
        return
    for x, y in PARTS:
        records[x] = records[x] + dx
        records[y] = records[y] + dy
