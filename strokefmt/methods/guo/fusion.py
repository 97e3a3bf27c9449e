"""Fusion of a painting with the photo's luminance, in YCbCr (Guo et al., "Fusion with image").

For a pixel p of the result, with (Y_e, Cb_e, Cr_e) the painting's colour
there and (Ybar_p, Cbbar_p, Crbar_p) the mean colour of the photo over the
mean-shift cluster C_j that p belongs to:

    Y  = m_e (Y_e - Ybar_e) + Ybar_p
    Cb = m_cb Cb_e + (1 - m_cb) Cbbar_p
    Cr = m_cr Cr_e + (1 - m_cr) Crbar_p
    m_e = k sin(pi/2 min(Ybar_p, 255 - Ybar_p) / 255),   k = 0.7, m_cb = m_cr = 0.2

Readings.  Ybar_e, "the average luminance of brushes in the same brush
class", is the painting's mean Y over the same cluster (the strokes that
paint it).  The paper says the formula keeps Y in [0, 255]; that holds only
while |Y_e - Ybar_e| <= 255 / (k pi / 2) = 231.9: with k = 0.7, since
sin x <= x, |m_e (Y_e - Ybar_e)| <= k (pi/2) u / 255 * 231.9 = u for
u = min(Ybar_p, 255 - Ybar_p), so Y stays in [Ybar_p - u, Ybar_p + u], a
subset of [0, 255].  Beyond that bound (a white stroke in a cluster painted
black on average) Y could leave the range by up to 10 % of u, so the
deviation is clipped to the bound first (tests/test_example.py checks every
case).  Cb and Cr are convex combinations of values in [0, 255], so they stay
in it.  The cluster means are laid out as an image and smoothed over ``soften``
pixels along the photo's own edges (:func:`melted`, a guided filter): the steps
between clusters that cut a smooth gradient (a sky) melt, while the edge of a
pylon against that sky stays sharp and a small bright star casts no halo (by
default 1.5 % of the photo's diagonal; 0 keeps the paper's hard cluster means).
The smoothed means are clipped to [0, 255], so the proof holds.  YCbCr is the
full-range BT.601 of JPEG; converting back to RGB can still leave the RGB cube
for saturated colours, and is clipped there.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.limits import MAX_PHOTO_PIXELS

K = 0.7
CHROMA = 0.2
#: The cluster means are smoothed over this fraction of the photo's diagonal by default.
SOFTEN = 0.015
#: The guided filter's edge: luminance differences (0..255) well above it are kept as edges.
EDGE = 6.0
#: A cluster is fused for deviations of its brushes up to this many times their RMS: the brush marks' own light
#: shows in full up to there and is held beyond it (2.3, about the 98th percentile, left a star field's sky at
#: 1.06x the photo's high-pass; 1.2 gives 1.21x, the strongest marks flat-topped).
SPREAD = 1.2
#: No fused pixel is lighter than the photo's lightest within SNOW_RADIUS photo pixels by more than SNOW_MARGIN
#: (0..255): a light brush mark on a dark sky would be a fleck of snow the photo does not have.
SNOW_RADIUS, SNOW_MARGIN = 7, 6.0
#: A pixel of the photo further from its cluster's mean than this many times the cluster's RMS difference keeps
#: its own light (:func:`outliers`).
OUTLIER_FROM = 2.0


def rgb_to_ycbcr(rgb):
    """Full-range BT.601 (JPEG) Y'CbCr, 0..255, from sRGB in [0, 1].

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    r, g, b = (rgb[..., i] * 255.0 for i in range(3))
    y = 0.299 * r + 0.587 * g + 0.114 * b
    cb = 128 - 0.168736 * r - 0.331264 * g + 0.5 * b
    cr = 128 + 0.5 * r - 0.418688 * g - 0.081312 * b
    return np.stack([y, cb, cr], axis=-1)


def ycbcr_to_rgb(ycc):
    """sRGB in [0, 1] (clipped) from full-range Y'CbCr.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    y, cb, cr = ycc[..., 0], ycc[..., 1] - 128, ycc[..., 2] - 128
    r = y + 1.402 * cr
    g = y - 0.344136 * cb - 0.714136 * cr
    b = y + 1.772 * cb
    return np.clip(np.stack([r, g, b], axis=-1) / 255.0, 0, 1)


def deviation_bound(k: float = K) -> float:
    """Largest |Y_e - Ybar_e| for which the fusion provably keeps Y in [0, 255].

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    return 255.0 if k * np.pi / 2 <= 1 else 255.0 / (k * np.pi / 2)


def fuse_ycbcr(painted, photo_mean, painted_mean, k: float = K, chroma: float = CHROMA, spread=None):
    """The fused Y'CbCr (..., 3) of painting values ``painted`` (Y'CbCr) given the cluster means.

    Parameters
    ----------
    painted : (..., 3) Y_e, Cb_e, Cr_e
    photo_mean : (..., 3) Ybar_p, Cbbar_p, Crbar_p of each pixel's cluster
    painted_mean : (...,) Ybar_e of each pixel's cluster
    spread : (...,) or None
        The brushes' deviations |Y_e - Ybar_e| each cluster is fused for (:func:`cluster_spread`); None: the
        paper's, :func:`deviation_bound`.  The gain is m_e = k sin(pi/2 min(1/2, u / (k pi/2 spread))) with
        u = min(Ybar_p, 255 - Ybar_p), the deviation clipped to the spread: the paper's m_e exactly when the
        spread is the bound, and the same guarantee (Y in [Ybar_p - u, Ybar_p + u], since sin x <= x) for a
        cluster whose brushes deviate less, which then shows them as strongly as its light allows (a dark
        sky's brushwork instead of a twelfth of it), up to the paper's own gain at mid-grey, k sin(pi/4).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    yp = photo_mean[..., 0]
    headroom = np.minimum(yp, 255 - yp)
    if spread is None:
        spread = deviation_bound(k)
    spread = np.maximum(spread, 1e-6)
    # never above the paper's gain at mid-grey, its largest: a light or mid-toned photo fuses as the paper's
    m_e = k * np.sin(np.pi / 2 * np.minimum(0.5, headroom / (k * np.pi / 2 * spread)))
    deviation = np.clip(painted[..., 0] - painted_mean, -spread, spread)
    y = m_e * deviation + yp
    cb = chroma * painted[..., 1] + (1 - chroma) * photo_mean[..., 1]
    cr = chroma * painted[..., 2] + (1 - chroma) * photo_mean[..., 2]
    return np.stack([y, cb, cr], axis=-1)


def cluster_spread(painted_y, labels, painted_mean):
    """How far the brushes' luminance strays in each cluster: SPREAD times the RMS of Y_e - Ybar_e over it (the
    marks beyond it are held at it), at most the paper's bound; (n,).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    squares = (painted_y - painted_mean) ** 2
    rms = np.sqrt(cluster_means(squares[..., None], labels)[:, 0])
    return np.clip(SPREAD * rms, 1.0, deviation_bound())


def cluster_means(values, labels):
    """Mean of ``values`` (h, w, c) over each label: (n, c).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    n = int(labels.max()) + 1
    flat = labels.ravel()
    counts = np.maximum(np.bincount(flat, minlength=n), 1)
    return np.stack([np.bincount(flat, values[..., c].ravel(), n) / counts for c in range(values.shape[-1])], 1)


def fuse(painted_rgb, photo_rgb, labels, k: float = K, chroma: float = CHROMA):
    """The painting (h, w, 3 sRGB in [0, 1]) fused with the photo (same size) over clusters ``labels``.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    pe = rgb_to_ycbcr(np.asarray(painted_rgb, np.float64))
    pp = rgb_to_ycbcr(np.asarray(photo_rgb, np.float64))
    photo_mean = cluster_means(pp, labels)[labels]
    painted_mean = cluster_means(pe[..., :1], labels)[labels][..., 0]
    return ycbcr_to_rgb(fuse_ycbcr(pe, photo_mean, painted_mean, k, chroma))


def melted(means: np.ndarray, along_photo) -> np.ndarray:
    """The cluster means laid out as an image (h, w, c), smoothed along the photo's luminance by
    ``along_photo`` (a strokefmt.imaging.guided.GuidedFilter of it): a boundary between clusters that cuts a
    smooth gradient of the photo (a sky) melts away, an edge of the photo stays sharp, and a small bright spot
    casts no ring on what surrounds it (a Gaussian blur of the means did: bull's-eye halos).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image"; He, Sun and Tang, "Guided Image Filtering", ECCV 2010.
    """
    return np.clip(along_photo(means), 0, 255)


def outliers(photo_y: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """What of the photo's luminance its cluster's mean cannot stand for: each pixel's difference from its
    cluster's mean, kept where it lies beyond OUTLIER_FROM times the cluster's RMS difference (in full beyond
    twice that), else 0.  A star the mean shift merged into the night sky's cluster, a glint on a cup, stays in
    the fused painting; the cluster's ordinary texture gives way to the brushes', as the paper's fusion does.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """
    mean = cluster_means(photo_y[..., None], labels)[:, 0]
    residual = photo_y - mean[labels]
    rms = np.sqrt(cluster_means((residual ** 2)[..., None], labels)[:, 0])[labels]
    lo = np.maximum(OUTLIER_FROM * rms, 1.0)
    weight = np.clip((np.abs(residual) - lo) / lo, 0.0, 1.0)
    return weight * weight * (3 - 2 * weight) * residual


class Fusion:
    """Fusion of rendered rows of any size with a photo, cluster by cluster.

    Parameters
    ----------
    photo : (ph, pw, 3) sRGB in [0, 1]
    labels : (ph, pw) the photo's mean-shift clusters C_j
    painted_small : (ph, pw, 3) sRGB, the painting rendered at the photo's size (for Ybar_e)

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Fusion with
    image" (the YCbCr equations).
    """

    def __init__(self, photo, labels, painted_small, k: float = K, chroma: float = CHROMA,
                 soften: float | None = None):

        self.labels = labels
        self.k, self.chroma = k, chroma
        photo_ycc = rgb_to_ycbcr(np.asarray(photo, np.float64))
        photo_y = photo_ycc[..., 0]
        photo_mean = cluster_means(photo_ycc, labels)[labels]
        painted_y = rgb_to_ycbcr(np.asarray(painted_small, np.float64))[..., 0]
        painted_mean = cluster_means(painted_y[..., None], labels)[labels]
        spread = cluster_spread(painted_y, labels, painted_mean[..., 0])[labels][..., None]
        sigma = SOFTEN * float(np.hypot(*labels.shape)) if soften is None else soften
        if sigma > 0:
            from strokefmt.imaging.guided import GuidedFilter
            along_photo = GuidedFilter(photo_y, max(1, int(round(sigma))), EDGE ** 2)
            photo_mean = melted(photo_mean, along_photo)
            painted_mean = melted(painted_mean, along_photo)
            spread = np.maximum(melted(spread, along_photo), 1.0)
        self.photo_mean, self.painted_mean, self.spread = photo_mean, painted_mean[..., 0], spread[..., 0]
        from scipy import ndimage
        self.lightest = ndimage.maximum_filter(photo_y, 2 * SNOW_RADIUS + 1, mode="nearest") + SNOW_MARGIN
        self.outliers = outliers(photo_y, labels)

    def apply(self, rgb, y0: int, x0: int, width: int, height: int):
        """Fuse rows ``rgb`` (rows, cols, 3 sRGB) that start at (x0, y0) of a width x height image."""
        ph, pw = self.labels.shape
        rows, cols = rgb.shape[:2]
        py = np.minimum(((np.arange(y0, y0 + rows) + 0.5) * ph / height).astype(np.int64), ph - 1)
        px = np.minimum(((np.arange(x0, x0 + cols) + 0.5) * pw / width).astype(np.int64), pw - 1)
        at = (py[:, None], px[None, :])
        fused = fuse_ycbcr(rgb_to_ycbcr(np.asarray(rgb, np.float64)), self.photo_mean[at], self.painted_mean[at],
                           self.k, self.chroma, self.spread[at])
        fused[..., 0] = np.clip(np.minimum(fused[..., 0] + self.outliers[at], self.lightest[at]), 0, 255)
        return ycbcr_to_rgb(fused)


def fused_writer(photo_path: str, labels_path: str | None = None, k: float = 0.7, chroma: float = 0.2,
                 soften: float | None = None):
    """A render job's ``rows_filter`` (strokefmt.render.job) that fuses each band with the photo.

    The painting is first rendered at the photo's size to measure the
    brushes' luminance per cluster of the photo (mean shift, or the label
    image ``labels_path``); each band of the real render is then fused by
    :class:`Fusion` before it is written.

    References
    ----------
    Guo et al., "Example based painting generation", 2006, section 5 (fusion in YCbCr).
    """
    def wrap(write_rows, painting, options, full_w, full_h, window):
        from strokefmt.format.colorspace import srgb_to_linear
        from strokefmt.imaging.imageio import encode_pixels, load_image, load_labels
        from strokefmt.render import render

        photo = load_image(photo_path, MAX_PHOTO_PIXELS)[..., :3]
        ph, pw = photo.shape[:2]
        if labels_path is not None:
            labels = load_labels(labels_path, MAX_PHOTO_PIXELS, (ph, pw))
        else:
            from strokefmt.methods.guo.segment import mean_shift_clusters
            labels, _ = mean_shift_clusters(photo)
        blend = options.blend
        at_photo_size = render(painting, pw, ph, options)
        fusion = Fusion(photo, labels, encode_pixels(at_photo_size, blend, "uint8")[..., :3], k, chroma, soften)
        x0, y0 = window[0], window[1]

        def write(y, rows):
            straight = encode_pixels(rows, blend, "uint8")
            alpha = straight[..., 3:4]
            fused = fusion.apply(straight[..., :3], y0 + y, x0, full_w, full_h).astype(np.float32)
            if blend == "linear":
                fused = srgb_to_linear(fused)
            write_rows(y, np.concatenate([fused * alpha, alpha], axis=-1).astype(np.float32))
        if (pw, ph) == (full_w, full_h) and tuple(window) == (0, 0, full_w, full_h):
            write.rendered = at_photo_size  # the whole render, made already (strokefmt.render.job uses it)
        return write
    return wrap
