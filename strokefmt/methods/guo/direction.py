"""Direction fields (Guo et al., "Direction field construction").

Directions here are stroke orientations: a stroke at 10 degrees and at 190
looks the same, so fields are interpolated and compared as doubled-angle
unit vectors (cos 2t, sin 2t), and angles come back in (-90, 90].

* ``rbf_field``: the key curves' tangents interpolated to any point with
  radial basis functions (scipy's RBFInterpolator, thin-plate spline, no
  smoothing: it reproduces the tangents at the curves' samples; the linear
  kernel r when all samples lie on one line, where the spline's plane is
  undetermined).
* ``compass``: the compass operator of Maxwell and Brubaker: in a circular
  window split by a diameter at angle t, the colour distributions of the two
  halves are compared, and the diameter with the largest difference gives
  the orientation.  Colours are quantized to ``bins`` clusters of the
  example (k-means in L*a*b*); the distributions are histograms weighted by
  a Gaussian of the distance to the centre, compared with the chi-squared
  distance (our choice of "robust histogram matching").  On a grid of cells,
  each cell's direction is that of the point and diameter in it with the
  largest response, as the paper does.
* ``synthesize``: the direction grid of a rectangle of the example used as a
  texture (non-parametric synthesis in scan-line order: each new cell takes
  the sample cell whose causal neighbourhood best matches what is already
  made, by the Euclidean distance of the doubled-angle vectors).
* ``idw``: a seed's direction by inverse-distance interpolation of the grid
  centres near it.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError


def to_vectors(degrees):
    """Orientations (degrees, modulo 180) as doubled-angle unit vectors, so they can be averaged.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field construction".
    """
    t = np.radians(np.asarray(degrees, np.float64)) * 2
    return np.stack([np.cos(t), np.sin(t)], axis=-1)


def to_degrees(vectors):
    """Doubled-angle vectors back to orientations in (-90, 90] degrees.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field construction".
    """
    a = np.degrees(np.arctan2(vectors[..., 1], vectors[..., 0])) / 2
    return np.where(a <= -90, a + 180, a)


#: Most key points the RBF is solved on: its dense system costs k**2 memory and k**3 time, so a long or
#: hostile curve file (thousands of points) is thinned evenly to this many (0.3 s and 20 MB here).
MAX_RBF_CENTRES = 1500


def rbf_field(points, angles, query):
    """Angles (degrees) at ``query`` (n, 2) from key directions ``angles`` at ``points`` (k, 2).

    More than :data:`MAX_RBF_CENTRES` distinct key points are thinned to that
    many, evenly along their order (along the curves).

    References
    ----------
    Guo et al., "Example based painting generation", 2006, section 4.1 (RBF interpolation of key directions).
    """
    from scipy.interpolate import RBFInterpolator

    points = np.asarray(points, np.float64)
    unique, first = np.unique(np.round(points, 6), axis=0, return_index=True)
    first = np.sort(first)
    if len(first) > MAX_RBF_CENTRES:
        first = first[np.linspace(0, len(first) - 1, MAX_RBF_CENTRES).round().astype(np.int64)]
    vec = to_vectors(np.asarray(angles)[first])
    if len(first) < 3:
        return np.full(len(query), float(to_degrees(vec.mean(axis=0))))
    pts = points[first]
    if np.linalg.matrix_rank(pts - pts.mean(axis=0), tol=1e-6) < 2:
        # all the key points on one line: a thin-plate spline's plane is undetermined, so take r itself
        # (whose polynomial part is a constant)
        rbf = RBFInterpolator(pts, vec, kernel="linear", smoothing=0.0, degree=0)
    else:
        rbf = RBFInterpolator(pts, vec, kernel="thin_plate_spline", smoothing=0.0, degree=1)
    return to_degrees(rbf(np.asarray(query, np.float64)))


def quantize(lab, bins: int, seed: int = 0):
    """Labels (h, w) of ``bins`` colour clusters of an L*a*b* image (k-means on a sample).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (2. direction synthesis; the compass operator).
    """
    from scipy.cluster.vq import kmeans2

    flat = lab.reshape(-1, 3).astype(np.float64)
    rng = np.random.default_rng(seed)
    sample = flat[rng.choice(len(flat), min(len(flat), 20000), replace=False)]
    distinct = np.unique(np.round(sample, 3), axis=0)
    if len(distinct) <= bins:
        centres = distinct
    else:
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an empty cluster is harmless here
            centres, _ = kmeans2(sample, bins, seed=seed, minit="++")
    d = ((flat[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2)
    return d.argmin(axis=1).reshape(lab.shape[:2]).astype(np.int32)


def compass(lab, rect, cell: int, *, radius: float | None = None, orientations: int = 24, bins: int = 8,
            stride: int = 2, seed: int = 0):
    """Directions (degrees) and responses on the grid of ``cell``-pixel cells of ``rect`` (x, y, w, h).

    Returns
    -------
    angles, responses : (rows, cols) arrays

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (2. direction synthesis; the compass operator).
    """
    x0, y0, w, h = (int(round(v)) for v in rect)
    H, W = lab.shape[:2]
    if w < cell or h < cell or x0 < 0 or y0 < 0 or x0 + w > W or y0 + h > H:
        raise StrokeError("usage", f"rectangle {x0},{y0},{w},{h} must lie inside the {W} x {H} example "
                                   f"and hold at least one {cell}-pixel cell")
    radius = radius or max(2.0, cell / 2)
    # the colours are quantized over the rectangle (and the windows' margin), not the whole painting:
    # a sky of blues then gets all the bins, and its strokes stand apart
    m = int(np.ceil(radius))
    ys, xs = slice(max(y0 - m, 0), min(y0 + h + m, H)), slice(max(x0 - m, 0), min(x0 + w + m, W))
    labels = np.zeros((H, W), np.int32)
    labels[ys, xs] = quantize(lab[ys, xs], bins, seed)
    rows, cols = h // cell, w // cell
    thetas = np.radians(np.arange(orientations) * 180.0 / orientations)
    angles = np.zeros((rows, cols))
    responses = np.zeros((rows, cols))
    from strokefmt.kernels import _native, threads
    _native.compass(labels, H, W, x0, y0, cell, rows, cols, stride, float(radius), np.cos(thetas), np.sin(thetas),
                    orientations, bins, angles, responses, threads())
    return np.degrees(angles), responses


def synthesize(sample_angles, rows: int, cols: int, *, radius: int = 2, seed: int = 0, tolerance: float = 0.1):
    """A (rows, cols) direction grid made from the sample grid ``sample_angles`` (degrees).

    Cells are made in scan-line order; each takes the sample cell whose causal
    neighbourhood (the cells above within ``radius`` and those left of it in
    its row) is nearest; among candidates within ``tolerance`` of the best
    (relative), one is chosen at random (seeded).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (2. direction synthesis; the compass operator).
    """
    sample = to_vectors(sample_angles)
    sr, sc = sample.shape[:2]
    if sr < 1 or sc < 1:
        raise StrokeError("usage", "the direction sample is empty")
    rng = np.random.default_rng(seed)
    out = np.zeros((rows, cols, 2))
    offsets = [(dy, dx) for dy in range(-radius, 1) for dx in range(-radius, radius + 1) if dy < 0 or dx < 0]
    # every sample cell's neighbourhood, NaN outside the sample
    padded = np.full((sr + 2 * radius, sc + 2 * radius, 2), np.nan)
    padded[radius:radius + sr, radius:radius + sc] = sample
    cand = np.stack([padded[radius + dy:radius + dy + sr, radius + dx:radius + dx + sc] for dy, dx in offsets],
                    axis=2).reshape(sr * sc, len(offsets), 2)
    flat = sample.reshape(-1, 2)
    if len(flat) <= 0xFFFFFFFF and rows * cols > 0:
        # compiled (csrc/synthesis.c): the same cells, and the same draws from the same generator
        from strokefmt.kernels import _native
        with rng.bit_generator.lock:
            _native.synthesize(np.ascontiguousarray(flat), np.ascontiguousarray(cand), np.array(offsets, np.int64),
                               len(flat), len(offsets), rows, cols, rng.bit_generator.capsule, float(tolerance), out)
        return to_degrees(out)
    return to_degrees(_synthesized(out, cand, flat, offsets, rng, tolerance))


def _synthesized(out, cand, flat, offsets, rng, tolerance):
    """:func:`synthesize`'s cells in numpy (the compiled synthesis's reference)."""
    rows, cols = out.shape[:2]
    made = np.zeros((rows, cols), bool)
    for y in range(rows):
        for x in range(cols):
            neigh = np.full((len(offsets), 2), np.nan)
            for k, (dy, dx) in enumerate(offsets):
                yy, xx = y + dy, x + dx
                if 0 <= yy < rows and 0 <= xx < cols and made[yy, xx]:
                    neigh[k] = out[yy, xx]
            known = ~np.isnan(neigh[:, 0])
            if not known.any():
                pick = rng.integers(len(flat))
            else:
                diff = cand[:, known] - neigh[None, known]
                d = np.where(np.isnan(diff), 4.0, diff ** 2).sum(axis=(1, 2))
                good = np.flatnonzero(d <= d.min() * (1 + tolerance) + 1e-12)
                pick = good[rng.integers(len(good))]
            out[y, x] = flat[pick]
            made[y, x] = True
    return out


def idw(grid_angles, origin, cell: float, query, *, power: float = 2.0, reach: int = 1):
    """Angles at ``query`` (n, 2) by inverse-distance weighting of the grid centres within ``reach`` cells.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (2. direction synthesis; the compass operator).
    """
    rows, cols = grid_angles.shape
    vec = to_vectors(grid_angles)
    q = np.asarray(query, np.float64)
    gx = (q[:, 0] - origin[0]) / cell - 0.5
    gy = (q[:, 1] - origin[1]) / cell - 0.5
    acc = np.zeros((len(q), 2))
    weight = np.zeros(len(q))
    bx, by = np.floor(gx).astype(int), np.floor(gy).astype(int)
    for dy in range(-reach, reach + 2):
        for dx in range(-reach, reach + 2):
            cx, cy = bx + dx, by + dy
            ok = (cx >= 0) & (cx < cols) & (cy >= 0) & (cy < rows)
            d = np.hypot(gx - cx, gy - cy)
            w = np.where(ok, 1.0 / np.maximum(d, 1e-6) ** power, 0.0)
            acc += w[:, None] * vec[np.clip(cy, 0, rows - 1), np.clip(cx, 0, cols - 1)]
            weight += w
    acc /= np.maximum(weight, 1e-12)[:, None]
    return to_degrees(acc)
