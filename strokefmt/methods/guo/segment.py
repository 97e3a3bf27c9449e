"""Region segmentation by mean shift, then automatic merging (Guo et al., "Region segmentation").

Mean shift (strokefmt.methods.guo.meanshift: compiled, as scikit-learn runs
it; Comaniciu and Meer's joint spatial-range form: features L*a*b* / h_r and
x, y / h_s, one bandwidth) runs on a copy of the photo scaled to ``work_size`` pixels on its long side, as the paper does;
every pixel of the full image then goes to the nearest mode in the same
feature space.  These are the clusters C_j.  The paper pieces the clusters
into regions R_i by hand; here, in two automatic steps: clusters smaller than
``min_share`` of the image join their most similar neighbour, then
neighbouring regions closer in mean colour than ``merge`` (CIE76 Delta E) are
merged, most similar first (scikit-image's hierarchical merging of a region
adjacency graph).  A label image from the user replaces both steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError


@dataclass
class SegmentOptions:
    """Mean shift on a small copy (bandwidths h_s, h_r), then merging of the clusters.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region segmentation".
    """
    work_size: int = 96
    spatial: float = 1 / 8  # h_s, fraction of the work image's long side
    colour: float = 8.0  # h_r, L*a*b* units
    min_share: float = 0.01
    merge: float = 14.0


def mean_shift_clusters(rgb: np.ndarray, o: SegmentOptions | None = None):
    """Cluster labels (h, w) 0..m-1 of the full image, and the image in L*a*b*.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation"; Comaniciu and Meer, "Mean Shift", IEEE PAMI 24(5), 2002.
    """
    o = SegmentOptions() if o is None else o
    from strokefmt.imaging.lab import image_lab
    from strokefmt.methods.guo.segment_cache import cached_labels

    img = np.ascontiguousarray(np.asarray(rgb, np.float32)[..., :3])
    lab = image_lab(img).astype(np.float32)
    clusters, = cached_labels("clusters", img, (o.work_size, o.spatial, o.colour), lambda: (_clusters(img, lab, o),))
    return clusters, lab


def _clusters(img, lab, o: SegmentOptions) -> np.ndarray:
    """:func:`mean_shift_clusters`'s labels: the modes of a small copy, every pixel to its nearest."""
    from strokefmt.imaging.gaussian import resize_down
    from strokefmt.imaging.lab import image_lab
    from strokefmt.methods.guo.meanshift import mean_shift_modes, nearest_modes

    h, w = img.shape[:2]
    scale = min(1.0, o.work_size / max(h, w))
    sh, sw = max(2, round(h * scale)), max(2, round(w * scale))
    small = image_lab(resize_down(img, (sh, sw))).astype(np.float32)
    hs = o.spatial * max(sh, sw)
    yy, xx = np.mgrid[0:sh, 0:sw]
    features = np.column_stack([small.reshape(-1, 3) / o.colour, xx.ravel() / hs, yy.ravel() / hs])
    # seeds: one per occupied cell of twice the bandwidth (sklearn's bin seeding uses cells of one
    # bandwidth; twice as wide finds the same large modes from a third of the seeds, in a third of the time)
    seeds = np.unique(np.round(features / 2.0) * 2.0, axis=0)
    centres = mean_shift_modes(features, seeds, 1.0).astype(np.float32)
    # every full-resolution pixel to its nearest mode, in the same feature space
    labels = nearest_modes(np.ascontiguousarray(lab, np.float32), centres, (centres ** 2).sum(axis=1),
                           np.float32(o.colour), scale, hs)
    _, labels = np.unique(labels, return_inverse=True)
    return labels.reshape(h, w).astype(np.int32)


def merge_clusters(labels: np.ndarray, lab: np.ndarray, o: SegmentOptions | None = None) -> np.ndarray:
    """Regions R_i (h, w) 0..n-1 from clusters: small ones absorbed, similar neighbours merged.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation"; Comaniciu and Meer, "Mean Shift", IEEE PAMI 24(5), 2002.
    """
    o = SegmentOptions() if o is None else o
    labels = _absorb_small(labels, lab, max(1, int(o.min_share * labels.size)))
    if o.merge > 0 and labels.max() > 0:
        labels = _merge_similar(labels, lab, o.merge)
    # a region is connected: stray pieces of one (pixels coloured like it elsewhere) join their surroundings
    from skimage.measure import label as components
    pieces = components(labels, connectivity=1, background=-1) - 1
    labels = _absorb_pieces(pieces, max(1, int(o.min_share * labels.size)))
    _, labels = np.unique(labels, return_inverse=True)
    return labels.reshape(lab.shape[:2]).astype(np.int32)


def segment(rgb: np.ndarray, o: SegmentOptions | None = None, user_labels=None):
    """``(regions, clusters, lab)``: the final regions R_i, the mean-shift clusters C_j, L*a*b*.

    ``user_labels`` (h, w) integers replaces the merging (its distinct values are the regions).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation"; Comaniciu and Meer, "Mean Shift", IEEE PAMI 24(5), 2002.
    """
    o = SegmentOptions() if o is None else o
    img = np.ascontiguousarray(np.asarray(rgb, np.float32)[..., :3])
    clusters, lab = mean_shift_clusters(img, o)
    if user_labels is not None:
        user = np.asarray(user_labels)
        if user.shape != clusters.shape:
            raise StrokeError("usage", f"the label image is {user.shape[1]} x {user.shape[0]}, the photo "
                                       f"{clusters.shape[1]} x {clusters.shape[0]}: they must match")
        _, regions = np.unique(user, return_inverse=True)
        return regions.reshape(user.shape).astype(np.int32), clusters, lab
    from strokefmt.methods.guo.segment_cache import cached_labels
    regions, = cached_labels("regions", img, o, lambda: (merge_clusters(clusters, lab, o),))
    return regions, clusters, lab


def _absorb_small(labels, lab, min_pixels):
    """Merge the smallest cluster into its most similar neighbour until none is below ``min_pixels``."""
    from strokefmt.imaging.regions import adjacency

    n = int(labels.max()) + 1
    counts = np.bincount(labels.ravel(), minlength=n).astype(np.float64)
    sums = np.stack([np.bincount(labels.ravel(), lab[..., c].ravel(), n) for c in range(3)], axis=1)
    pairs = adjacency(labels, n)
    target = np.arange(n)
    while True:  # one merge a turn: clusters are a few hundred
        alive = counts > 0
        small = np.flatnonzero(alive & (counts < min_pixels))
        if not len(small) or alive.sum() == 1 or not len(pairs):
            break
        i = small[np.argmin(counts[small])]
        neighbours = np.concatenate([pairs[pairs[:, 0] == i, 1], pairs[pairs[:, 1] == i, 0]])
        if not len(neighbours):
            counts[i] = min_pixels  # an island with no neighbour stays as it is
            continue
        means = sums / np.maximum(counts, 1)[:, None]
        j = neighbours[np.argmin(np.linalg.norm(means[neighbours] - means[i], axis=1))]
        pairs = _join(i, j, counts, sums, target, pairs)
    return target[labels]


def _join(i, j, counts, sums, target, pairs):
    """Cluster ``i`` into ``j``: sizes, colour sums and the label map updated; the new adjacency."""
    counts[j] += counts[i]
    sums[j] += sums[i]
    counts[i], sums[i] = 0, 0
    target[target == i] = j
    pairs = np.where(pairs == i, j, pairs)
    return np.unique(np.sort(pairs[pairs[:, 0] != pairs[:, 1]], axis=1), axis=0)


def _absorb_pieces(labels, min_pixels, rounds=20, neighbours=None):
    """Each piece under ``min_pixels`` joins the neighbour it shares the longest border with (all at once);
    ``neighbours(labels, small)`` gives those neighbours (by default the compiled count, csrc/pieces.c)."""
    neighbours = _compiled_neighbours if neighbours is None else neighbours
    for _ in range(rounds):
        n = int(labels.max()) + 1
        counts = np.bincount(labels.ravel(), minlength=n)
        small = counts < min_pixels
        if not small[labels].any() or (counts > 0).sum() == 1:
            break
        chosen = neighbours(labels, small)
        if not (chosen >= 0).any():
            break
        target = np.where(chosen >= 0, chosen, np.arange(n))
        # two small pieces choosing each other: the larger keeps its label
        mutual = target[target] == np.arange(n)
        swap = mutual & (target != np.arange(n)) & (counts > counts[target])
        target[swap] = np.flatnonzero(swap)
        labels = target[labels]
    return labels


def _compiled_neighbours(labels, small):
    from strokefmt.kernels import _native

    flat = np.ascontiguousarray(labels, np.int64)
    chosen = np.empty(len(small), np.int64)
    _native.piece_neighbours(flat, flat.shape[0], flat.shape[1], len(small), small.astype(np.uint8), chosen)
    return chosen


def _numpy_neighbours(labels, small):
    """Each small piece's neighbour of the longest border (non-small neighbours first, then the lowest
    label), -1 for the rest: :func:`_compiled_neighbours` in numpy."""
    n = len(small)
    a = np.concatenate([labels[:, :-1].ravel(), labels[:-1, :].ravel()])
    b = np.concatenate([labels[:, 1:].ravel(), labels[1:, :].ravel()])
    cross = a != b
    a, b = np.concatenate([a[cross], b[cross]]), np.concatenate([b[cross], a[cross]])
    keep = small[a]
    a, b = a[keep], b[keep]
    chosen = np.full(n, -1, np.int64)
    if not len(a):
        return chosen
    codes, length = np.unique(a.astype(np.int64) * n + b, return_counts=True)
    pa, pb = codes // n, codes % n
    score = length + np.where(small[pb], 0, labels.size)
    order = np.lexsort([-score, pa])
    first = np.r_[True, pa[order][1:] != pa[order][:-1]]
    chosen[pa[order][first]] = pb[order][first]
    return chosen


def _merge_similar(labels, lab, thresh):
    """Merge the most similar pair of neighbours (mean-colour distance) while it is below ``thresh``.

    The hierarchical merging of a region adjacency graph (as scikit-image's
    merge_hierarchical), on the cluster level: a few hundred clusters, so a
    merge a turn costs little, where building the graph from the pixels in
    Python cost seconds.
    """
    from strokefmt.imaging.regions import adjacency

    _, labels = np.unique(labels, return_inverse=True)
    labels = labels.reshape(lab.shape[:2])
    n = int(labels.max()) + 1
    counts = np.bincount(labels.ravel(), minlength=n).astype(np.float64)
    sums = np.stack([np.bincount(labels.ravel(), lab[..., c].ravel(), n) for c in range(3)], axis=1)
    pairs = adjacency(labels, n)
    target = np.arange(n)
    while len(pairs):
        means = sums / np.maximum(counts, 1)[:, None]
        d = np.linalg.norm(means[pairs[:, 0]] - means[pairs[:, 1]], axis=1)
        k = int(np.argmin(d))
        if d[k] >= thresh:
            break
        i, j = pairs[k]
        pairs = _join(j, i, counts, sums, target, pairs)
    return target[labels]
