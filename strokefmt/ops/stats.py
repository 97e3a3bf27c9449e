"""Summaries of a stroke stream, computed chunk by chunk (strokes-info)."""

from __future__ import annotations

import numpy as np

from strokefmt.format.paths import heads


class ColumnStats:
    """Running count of strokes and records (a path stroke has a record a control point, spec 1.7), and the
    minimum, maximum and mean of every column over the records."""

    def __init__(self, header):
        self.header = header
        self.count = 0
        self.records = 0
        self.min = {n: None for n in header.names}
        self.max = {n: None for n in header.names}
        self.sum = {n: 0.0 for n in header.names}
        self.shapes = np.zeros(len(header.brushes), np.int64)

    def add(self, records: np.ndarray) -> None:
        if not len(records):
            return
        first = heads(records)
        self.count += int(np.count_nonzero(first))
        self.records += len(records)
        for name in self.header.names:
            col = records[name]
            lo, hi = col.min().item(), col.max().item()
            self.min[name] = lo if self.min[name] is None else min(self.min[name], lo)
            self.max[name] = hi if self.max[name] is None else max(self.max[name], hi)
            self.sum[name] += float(col.sum(dtype=np.float64))
        shapes = records["shape"][first].astype(np.int64)  # a stroke's brush is its first record's
        self.shapes += np.bincount(shapes, minlength=len(self.shapes))[:len(self.shapes)]

    def summary(self) -> dict:
        """``{column: {"min", "max", "mean"}}`` (``None`` for an empty stream)."""
        out = {}
        for name in self.header.names:
            mean = self.sum[name] / self.records if self.records else None
            out[name] = {"min": self.min[name], "max": self.max[name], "mean": mean}
        return out

    def brush_counts(self) -> dict:
        return {b: int(c) for b, c in zip(self.header.brush_names, self.shapes)}
