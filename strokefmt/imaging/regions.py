"""Regions of a label image: which touch which (the region adjacency graph's edges).

Shared by the Algorithmic Painter's merging (Kasao and Miyata 3.4-3.5) and the
example-based painter's region merging (Guo et al. 2006, section 3).
"""

from __future__ import annotations

import numpy as np


def adjacency(labels: np.ndarray, n: int) -> np.ndarray:
    """Pairs (i, j), i < j, of segments that touch (4-neighbourhood)."""
    pairs = []
    for a, b in ((labels[:, :-1], labels[:, 1:]), (labels[:-1, :], labels[1:, :])):
        diff = a != b
        p = np.stack([np.minimum(a[diff], b[diff]), np.maximum(a[diff], b[diff])], axis=1)
        pairs.append(p)
    p = np.concatenate(pairs).astype(np.int64)
    codes = np.unique(p[:, 0] * n + p[:, 1])
    return np.stack([codes // n, codes % n], axis=1)
