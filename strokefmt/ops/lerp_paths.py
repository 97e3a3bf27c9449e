"""Interpolating paintings with path strokes (spec 1.7): a path is matched as one stroke, by its first record,
and the two paths of a pair are resampled to the same number of points, by arc length, so they move point by
point; a plain stroke paired with a path becomes a path of points at one place, which the path grows out of.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.paths import VERTEX, runs


def has_multi_point_paths(strokes: np.ndarray) -> bool:
    return VERTEX in strokes.dtype.names and bool((strokes[VERTEX] > 0).any())


def resample(run: np.ndarray, n: int) -> np.ndarray:
    """The records of one stroke as ``n`` points evenly spaced along its polyline (float columns interpolated,
    the others the nearest point's); a one-record stroke is repeated ``n`` times in place."""
    out = np.empty(n, run.dtype)
    if len(run) == 1:
        out[:] = run[0]
    else:
        steps = np.hypot(np.diff(run["x"].astype(np.float64)), np.diff(run["y"].astype(np.float64)))
        arc = np.concatenate([[0.0], np.cumsum(steps)])
        at = np.linspace(0.0, arc[-1], n) if arc[-1] > 0 else np.zeros(n)
        nearest = np.clip(np.searchsorted(arc, at), 0, len(run) - 1)
        for name in run.dtype.names:
            if run.dtype[name].kind == "f":
                values = run[name].astype(np.float64)
                if name == "direction":
                    values = np.degrees(np.unwrap(np.radians(values)))
                out[name] = np.interp(at, arc, values) if arc[-1] > 0 else values[0]
            else:
                out[name] = run[name][nearest]
    if VERTEX in run.dtype.names:
        out[VERTEX] = np.arange(n)
    return out


def heads(strokes: np.ndarray):
    """(first records, their runs' starts and lengths)."""
    starts, lengths = runs(strokes)
    return strokes[starts], starts, lengths


def paired_runs(sa, sb, ia, ib, starts_a, lengths_a, starts_b, lengths_b):
    """The records of matched strokes ``ia`` of A and ``ib`` of B, each pair resampled to its larger count:
    (records of A, records of B, points of each pair)."""
    out_a, out_b, counts = [], [], []
    for i, j in zip(ia, ib):
        ra = sa[starts_a[i]:starts_a[i] + lengths_a[i]]
        rb = sb[starts_b[j]:starts_b[j] + lengths_b[j]]
        n = max(len(ra), len(rb))
        out_a.append(ra if len(ra) == n else resample(ra, n))  # equal counts move point by point as they are
        out_b.append(rb if len(rb) == n else resample(rb, n))
        counts.append(n)
    empty = sa[:0]
    return (np.concatenate(out_a) if out_a else empty, np.concatenate(out_b) if out_b else sb[:0],
            np.asarray(counts, np.int64))


def whole_runs(strokes, index, starts, lengths):
    """The records of strokes ``index`` (whole runs, in that order) and their lengths."""
    parts = [strokes[starts[k]:starts[k] + lengths[k]] for k in index]
    return (np.concatenate(parts) if parts else strokes[:0]), lengths[np.asarray(index, np.int64)]
