"""Path strokes (spec 1.7, format 1.2): a stroke along a curve is a run of records, one per control point.

The run's first record has ``vertex`` 0 and carries the stroke (its brush,
its layer, its place in painter's order); the records after it have
``vertex`` 1, 2, ... and are its further control points, each with its own
position, width (``size``) and colour.  A stream without the column, or a
record with ``vertex`` 0 and no record after it continuing it, is a plain
stroke.  The rule lives here; readers check it (strokefmt.format.values),
editors keep runs whole with these helpers, chunk by chunk.
"""

from __future__ import annotations

import numpy as np

VERTEX = "vertex"
#: Points a path stroke may have: the u16 column's values 0 .. 65535.
MAX_POINTS = 65536


def has_paths(names) -> bool:
    """Whether a stream with these column names can hold path strokes."""
    return VERTEX in names


def heads(records: np.ndarray) -> np.ndarray:
    """Where each stroke starts: every record without the column, else the records with vertex 0."""
    if records.dtype.names is None or VERTEX not in records.dtype.names:
        return np.ones(len(records), bool)
    return records[VERTEX] == 0


def stroke_count(records: np.ndarray) -> int:
    """Strokes (not records) in ``records``, a chunk or a painting that starts with a stroke's first record."""
    return int(np.count_nonzero(heads(records)))


def broken_vertex(vertex: np.ndarray, first_of_stream: bool) -> int | None:
    """The index of the first record whose vertex does not continue the record before it (k follows k - 1,
    0 starts a stroke), checked within ``vertex``; the stream's first record must start a stroke."""
    if len(vertex) == 0:
        return None
    if first_of_stream and vertex[0] != 0:
        return 0
    v = vertex.astype(np.int64)
    bad = (v[1:] != 0) & (v[1:] != v[:-1] + 1)
    return int(np.argmax(bad)) + 1 if bad.any() else None


def runs(records: np.ndarray):
    """(starts, lengths) of the strokes of a whole painting: one run of records each."""
    starts = np.flatnonzero(heads(records))
    lengths = np.diff(np.append(starts, len(records)))
    return starts, lengths


def owner(records: np.ndarray) -> np.ndarray:
    """The index of each record's stroke, counted from 0 in ``records`` (-1 for records that continue a
    stroke begun before them)."""
    return np.cumsum(heads(records)) - 1


class WholeStrokes:
    """Spread a choice made at each stroke's first record to the records that continue it, across chunks.

    ``spread(values)`` takes one value per record (only the heads' count) and
    returns one per record: each continuation record gets its head's value;
    records that continue a stroke from an earlier chunk get the value that
    stroke's head got.
    """

    def __init__(self):
        self.carried = None

    def spread(self, records: np.ndarray, values: np.ndarray) -> np.ndarray:
        values = np.asarray(values)
        if records.dtype.names is None or VERTEX not in records.dtype.names or len(records) == 0:
            return values
        index = owner(records)
        before = index < 0
        starts = np.flatnonzero(heads(records))
        out = values.copy()
        if len(starts):
            out[~before] = values[starts[index[~before]]]
        if before.any():
            if self.carried is None:
                raise ValueError("a stroke's continuation arrived before its first record")
            out[before] = self.carried
        self.carried = out[-1]
        return out
