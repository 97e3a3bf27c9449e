"""Fast row selection on packed record arrays.

numpy gathers packed structured arrays field by field, which is several
times slower than moving whole rows as bytes; these helpers move rows as
bytes.
"""

from __future__ import annotations

import numpy as np


def _as_bytes(records: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(records).view(np.uint8).reshape(len(records), records.dtype.itemsize)


def take(records: np.ndarray, index) -> np.ndarray:
    """``records[index]`` for an integer index array, as a new array."""
    index = np.asarray(index)
    if records.dtype.itemsize == 0 or len(records) == 0:
        return records[index]
    rows = np.take(_as_bytes(records), index, axis=0)
    return rows.view(records.dtype).reshape(len(index))


def compress(records: np.ndarray, mask) -> np.ndarray:
    """``records[mask]`` for a boolean mask, as a new array."""
    return take(records, np.flatnonzero(mask))
