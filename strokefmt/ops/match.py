"""Matching the strokes of two paintings, for interpolation between them.

Strokes are matched by ``id`` where both paintings carry ids.  Otherwise by
an assignment that minimises the summed distance between the strokes'
features: position and size in units of the canvas diagonal, colour in the
colour space's units, and orientation as the doubled angle (a stroke and the
same stroke turned half a turn look alike).  Up to ``EXACT_LIMIT`` strokes a
side the assignment is optimal (the Hungarian method's successor in
scipy.optimize.linear_sum_assignment); beyond it the canvas is cut in cells
of about ``BUCKET`` strokes, each cell is assigned optimally, and what is
left is matched again in cells twice as wide, so the cost grows with the
number of strokes, not its square.  Strokes left over fade in or out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError

EXACT_LIMIT = 2000
BUCKET = 64

#: Weights of the feature groups in the matching cost.
WEIGHTS = {"position": 1.0, "colour": 0.3, "size": 0.5, "direction": 0.1}


@dataclass
class Matching:
    """Indices of matched strokes (``a[ia[k]]`` goes to ``b[ib[k]]``) and the
    unmatched strokes of each painting."""

    ia: np.ndarray
    ib: np.ndarray
    only_a: np.ndarray
    only_b: np.ndarray
    method: str


def features(painting) -> np.ndarray:
    """(n, 7) matching features of each stroke (see the module's text)."""
    s, h = painting.strokes, painting.header
    diag = float(np.hypot(h.width, h.height)) or 1.0
    theta = np.radians(s["direction"].astype(np.float64)) * 2
    w = WEIGHTS
    return np.column_stack([
        s["x"] / diag * w["position"], s["y"] / diag * w["position"],
        s["r"] * w["colour"], s["g"] * w["colour"], s["b"] * w["colour"],
        s["size"] / diag * w["size"] * 4,
        np.cos(theta) * w["direction"], np.sin(theta) * w["direction"],
    ]).astype(np.float64)


def match(a, b, method: str = "auto") -> Matching:
    """Match the strokes of paintings ``a`` and ``b``.

    Parameters
    ----------
    a, b : Painting
    method : {'auto', 'id', 'exact', 'bucket', 'order'}
        'auto' is 'id' when both carry an ``id`` column, else 'exact' up to
        EXACT_LIMIT strokes a side and 'bucket' beyond; 'order' pairs the
        i-th strokes (Haeberli's equal counts).

    Returns
    -------
    Matching
    """

    na, nb = len(a), len(b)
    has_ids = "id" in a.header.names and "id" in b.header.names
    if method == "auto":
        method = "id" if has_ids else ("exact" if max(na, nb) <= EXACT_LIMIT else "bucket")
    if method == "id":
        if not has_ids:
            raise StrokeError("usage", "matching by id needs an 'id' column in both paintings")
        ia, ib = _match_ids(a.strokes["id"], b.strokes["id"])
    elif method == "order":
        k = min(na, nb)
        ia, ib = np.arange(k), np.arange(k)
    elif method in ("exact", "bucket"):
        fa, fb = features(a), features(b)
        ia, ib = _assign(fa, fb) if method == "exact" else _assign_buckets(fa, fb, a.header)
    else:
        raise StrokeError("usage", f"matching {method!r}: use auto, id, exact, bucket or order")
    only_a = np.setdiff1d(np.arange(na), ia)
    only_b = np.setdiff1d(np.arange(nb), ib)
    return Matching(ia.astype(np.int64), ib.astype(np.int64), only_a, only_b, method)


def _match_ids(ida, idb):
    for name, ids in (("A", ida), ("B", idb)):
        if len(np.unique(ids)) != len(ids):
            raise StrokeError("value", f"painting {name} repeats stroke ids: ids must be unique to match by id")
    _, ia, ib = np.intersect1d(ida, idb, assume_unique=True, return_indices=True)
    order = np.argsort(ia, kind="stable")
    return ia[order], ib[order]


def _assign(fa, fb):
    from scipy.optimize import linear_sum_assignment
    from scipy.spatial.distance import cdist

    if not len(fa) or not len(fb):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    ia, ib = linear_sum_assignment(cdist(fa, fb))
    return ia, ib


def _assign_buckets(fa, fb, header):
    """Optimal assignment within grid cells, then in cells twice as wide for what is left."""
    n = max(len(fa), len(fb))
    wa, wb = np.ones(len(fa), bool), np.ones(len(fb), bool)  # still unmatched
    out_a, out_b = [], []
    # cell side in the features' position units (canvas diagonals), about BUCKET strokes a cell
    span = np.ptp(np.concatenate([fa[:, :2], fb[:, :2]]), axis=0).max() or 1.0
    cell = span / max(1.0, np.sqrt(n / BUCKET))
    while wa.any() and wb.any():
        ra, rb = np.flatnonzero(wa), np.flatnonzero(wb)
        if cell >= span:  # one cell: what is left is few
            if len(ra) * len(rb) > EXACT_LIMIT ** 2:
                cell_ia, cell_ib = _greedy(fa[ra], fb[rb])
            else:
                cell_ia, cell_ib = _assign(fa[ra], fb[rb])
            out_a.append(ra[cell_ia])
            out_b.append(rb[cell_ib])
            break
        ka, kb = _cells(fa[ra], cell), _cells(fb[rb], cell)
        oa, ob = np.argsort(ka, kind="stable"), np.argsort(kb, kind="stable")
        keys = np.intersect1d(ka, kb)
        sa, sb = np.searchsorted(ka[oa], keys), np.searchsorted(kb[ob], keys)
        ea, eb = np.searchsorted(ka[oa], keys, "right"), np.searchsorted(kb[ob], keys, "right")
        for k in range(len(keys)):  # cells of a few dozen strokes: the solver's call dominates
            ca, cb = ra[oa[sa[k]:ea[k]]], rb[ob[sb[k]:eb[k]]]
            i, j = _assign(fa[ca], fb[cb])
            out_a.append(ca[i])
            out_b.append(cb[j])
            wa[ca[i]] = False
            wb[cb[j]] = False
        cell *= 2
    ia = np.concatenate(out_a) if out_a else np.zeros(0, np.int64)
    ib = np.concatenate(out_b) if out_b else np.zeros(0, np.int64)
    order = np.argsort(ia, kind="stable")
    return ia[order], ib[order]


def _cells(f, cell):
    c = np.floor(f[:, :2] / cell).astype(np.int64)
    return c[:, 0] * 1_000_003 + c[:, 1]


def _greedy(fa, fb):
    """Pairs by rank along x, for a remainder too large to assign (rare: strokes far from any partner)."""
    k = min(len(fa), len(fb))
    return np.argsort(fa[:, 0], kind="stable")[:k], np.argsort(fb[:, 0], kind="stable")[:k]


def tracks(frames: list) -> np.ndarray:
    """Each stroke's record in every frame of a sequence, (tracks, frames), -1 where it is absent: by the ``id``
    column when every frame has one, by place when every frame has as many strokes, else by matching each frame
    with the one before (:func:`match`), a stroke left unmatched starting a track of its own."""
    if all("id" in f.header.names for f in frames):
        ids = np.unique(np.concatenate([f.strokes["id"] for f in frames]))
        rows = np.full((len(ids), len(frames)), -1, np.int64)
        for k, f in enumerate(frames):
            rows[np.searchsorted(ids, f.strokes["id"]), k] = np.arange(len(f.strokes))
        return rows
    if len({len(f.strokes) for f in frames}) == 1:
        return np.tile(np.arange(len(frames[0].strokes))[:, None], (1, len(frames)))
    owner = np.arange(len(frames[0].strokes))  # the track of each stroke of the frame before
    columns = [owner.copy()]
    count = len(owner)
    for before, after in zip(frames, frames[1:]):
        m = match(before, after)
        now = np.full(len(after.strokes), -1, np.int64)
        now[m.ib] = owner[m.ia]
        fresh = now < 0
        now[fresh] = count + np.arange(fresh.sum())
        count += int(fresh.sum())
        columns.append(now)
        owner = now
    rows = np.full((count, len(frames)), -1, np.int64)
    for k, track_of in enumerate(columns):
        rows[track_of, k] = np.arange(len(track_of))
    return rows

