"""Summaries of a stroke stream, computed chunk by chunk (strokes-info)."""

from __future__ import annotations

import numpy as np


class ColumnStats:
    """Running count, minimum, maximum and mean of every column."""

    def __init__(self, header):
        self.header = header
        self.count = 0
        self.min = {n: None for n in header.names}
        self.max = {n: None for n in header.names}
        self.sum = {n: 0.0 for n in header.names}
        self.shapes = np.zeros(len(header.brushes), np.int64)

    def add(self, records: np.ndarray) -> None:
        if not len(records):
            return
        self.count += len(records)
        for name in self.header.names:
            col = records[name]
            lo, hi = col.min().item(), col.max().item()
            self.min[name] = lo if self.min[name] is None else min(self.min[name], lo)
            self.max[name] = hi if self.max[name] is None else max(self.max[name], hi)
            self.sum[name] += float(col.sum(dtype=np.float64))
        self.shapes += np.bincount(records["shape"].astype(np.int64), minlength=len(self.shapes))[:len(self.shapes)]

    def summary(self) -> dict:
        """``{column: {"min", "max", "mean"}}`` (``None`` for an empty stream)."""
        out = {}
        for name in self.header.names:
            mean = self.sum[name] / self.count if self.count else None
            out[name] = {"min": self.min[name], "max": self.max[name], "mean": mean}
        return out

    def brush_counts(self) -> dict:
        return {b: int(c) for b, c in zip(self.header.brush_names, self.shapes)}
