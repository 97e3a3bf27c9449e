"""Brush libraries: brush images grouped by class, extracted from an example painting,
built in (procedural bristle brushes), or imported from GIMP brushes.

A library is a folder: ``index.json``, one PNG per brush (RGBA, straight
alpha, the stroke's length along x) and, when extracted from a painting,
``classes.png`` (grey: each pixel's class id of the example, at the working
size)::

    {"format": "strokefmt-brushes 1",
     "classes": [{"id": 0, "name": "class-0", "lab": [L, a, b], "y": 0.2, "count": 24}, ...],
     "brushes": [{"file": "c0-000.png", "class": 0, "aspect": 3.1, "lab": [...]}, ...]}

A stroke file refers to a brush as ``texture:NAME`` with the path of its
PNG; strokes-render finds it beside the stroke file or in a --brushes folder.

Extraction (our method; the paper picks brushes by hand with snakes): the
example is cut into regions of coherent colour (Felzenszwalb and
Huttenlocher's graph segmentation at the scale of a brush mark); a region is a
brush mark when it is elongated (sqrt(lambda1 / lambda2) >= 2.2 from the
second moments of its pixels), fills the ellipse of those moments (a compact
mark, not a ragged patch), has a near-uniform colour, and the painting's
texture inside it runs along its long axis (the structure tensor's orientation
within 25 degrees of the region's axis).  Each mark is cut out with a soft
alpha (the region's mask blurred by one pixel), turned so its long axis is
horizontal, and grouped by the class of the example's region it lies in
(mean-shift regions of the example, strokefmt.methods.guo.segment).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from strokefmt.format.errors import StrokeError

FORMAT = "strokefmt-brushes 1"


@dataclass
class Brush:
    """One brush of a library: its image along x, its class, mean L*a*b* and name.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library construction".
    """
    image: np.ndarray  # (h, w, 4) straight RGBA, or (h, w) alpha
    klass: int = 0
    lab: tuple = (50.0, 0.0, 0.0)
    name: str = ""

    @property
    def aspect(self) -> float:
        alpha = self.image[..., 3] if self.image.ndim == 3 else self.image
        ys, xs = np.nonzero(alpha > 0.25)
        if not len(xs):
            return 1.0
        return float((np.ptp(xs) + 1) / (np.ptp(ys) + 1))


@dataclass
class Library:
    """A brush library: brushes grouped in classes (the example's regions), and where it lives.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library construction".
    """
    brushes: list
    classes: list = field(default_factory=list)  # dicts: id, name, lab, y, count
    folder: str | None = None
    class_map: np.ndarray | None = None  # the example's pixels' class ids (classes.png), if extracted
    path_prefix: str = ""  # what brush-table paths start with: a cached library's KEY/ (library_cache)

    def of_class(self, klass: int) -> list:
        return [i for i, b in enumerate(self.brushes) if b.klass == klass]


# -- extraction -------------------------------------------------------------------------------

def mark_candidates(img, *, scale: float = 30.0, min_pixels: int = 60, max_pixels: int = 4000,
                    min_elongation: float = 2.2, min_fill: float = 0.7, max_colour_std: float = 14.0,
                    max_angle: float = 25.0):
    """Segments of ``img`` (h, w, 3 sRGB) that look like brush marks.

    Returns
    -------
    seg : (h, w) segment labels
    marks : dict of arrays over the chosen segments: id, x, y, angle (degrees, as displayed),
        elongation, score

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from strokefmt.imaging.directions import structure_tensor
    from strokefmt.imaging.graph_segments import felzenszwalb
    from strokefmt.imaging.lab import image_lab

    seg = felzenszwalb(img, scale=scale, sigma=0.8, min_size=min(min_pixels, 40))  # (labels 0 .. n-1)
    n = int(seg.max()) + 1
    f = seg.ravel()
    counts = np.bincount(f, minlength=n).astype(np.float64)
    safe = np.maximum(counts, 1)

    def mean(values):
        return np.bincount(f, np.asarray(values, np.float64).ravel(), n) / safe

    # the segments' shapes as the Algorithmic Painter's Table 1 has them (PCA of their pixels)
    from strokefmt.imaging.moments import vectorize
    lab = image_lab(img)
    _, shape = vectorize(seg, lab)
    mx, my = shape["x"].astype(np.float64), shape["y"].astype(np.float64)
    l1, l2 = shape["lambda1"].astype(np.float64), np.maximum(shape["lambda2"].astype(np.float64), 1e-6)
    elongation = np.sqrt(l1 / l2)
    fill = counts / (4 * np.pi * np.sqrt(l1 * l2))
    axis = shape["direction"].astype(np.float64)  # the primary axis as displayed (y up), degrees
    std = np.sqrt(sum(np.maximum(mean(lab[..., c] ** 2) - mean(lab[..., c]) ** 2, 0) for c in range(3)))
    # texture orientation: the structure tensor's direction of least change, averaged as doubled angles
    grey = lab[..., 0]
    arr, arc, acc = structure_tensor(grey, 1.5)
    texture = 0.5 * np.arctan2(2 * arc, acc - arr)  # gradient direction (rows down, cols right)
    along = texture + np.pi / 2
    vx, vy = np.cos(2 * along), np.sin(2 * along)
    tx, ty = mean(vx), mean(vy)
    coherence = np.hypot(tx, ty)
    # as displayed, y up: flip the sign of the angle measured with rows down
    tangle = -np.degrees(0.5 * np.arctan2(ty, tx))
    off = np.abs((tangle - axis + 90) % 180 - 90)
    good = ((counts >= min_pixels) & (counts <= max_pixels) & (elongation >= min_elongation) & (fill >= min_fill)
            & (std <= max_colour_std) & (off <= max_angle))
    ids = np.flatnonzero(good)
    score = (elongation * fill * (0.5 + coherence))[ids]
    return seg, {"id": ids, "x": mx[ids], "y": my[ids], "angle": axis[ids], "elongation": elongation[ids],
                 "score": score, "lab": np.stack([shape[c][ids] for c in "rgb"], axis=1).astype(np.float64)}


def cut_out(img, seg, label: int, angle: float, length: int = 64, box=None) -> np.ndarray:
    """The mark ``label`` as straight RGBA, its long axis horizontal, ``length`` pixels long; ``box`` the
    mark's bounding slices in ``seg`` when known (scipy.ndimage.find_objects), which spares a search of it.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from scipy import ndimage
    from skimage import transform

    if box is None:
        ys, xs = np.nonzero(seg == label)
    else:
        ys, xs = np.nonzero(seg[box] == label)
        ys, xs = ys + box[0].start, xs + box[1].start
    pad = 4
    y0, y1 = max(ys.min() - pad, 0), min(ys.max() + pad + 1, seg.shape[0])
    x0, x1 = max(xs.min() - pad, 0), min(xs.max() + pad + 1, seg.shape[1])
    mask = (seg[y0:y1, x0:x1] == label).astype(np.float64)
    alpha = np.clip(ndimage.gaussian_filter(mask, 1.0) * 1.6 - 0.2, 0, 1) * (ndimage.binary_dilation(mask, iterations=2))
    rgb = img[y0:y1, x0:x1, :3]
    premult = np.dstack([rgb * alpha[..., None], alpha])
    turned = transform.rotate(premult, -angle, resize=True, order=1, mode="constant", cval=0)
    a = turned[..., 3]
    rows, cols = np.nonzero(a > 0.02)
    turned = turned[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    h, w = turned.shape[:2]
    scale = length / max(w, 1)
    turned = transform.resize(turned, (max(2, round(h * scale)), length), order=1, anti_aliasing=scale < 1)
    a = np.clip(turned[..., 3], 0, 1)
    straight = np.where(a[..., None] > 1e-6, turned[..., :3] / np.maximum(a[..., None], 1e-6), 0)
    return np.dstack([np.clip(straight, 0, 1), a]).astype(np.float32)


def _cut_outs(img, seg, marks, which):
    """The marks ``which`` (indices into ``marks``) cut out, in order, side by side on every core."""
    from concurrent.futures import ThreadPoolExecutor

    from scipy import ndimage

    from strokefmt.kernels import threads
    boxes = ndimage.find_objects(seg + 1)  # (labels from 0; find_objects counts from 1)

    def cut(m):
        label = int(marks["id"][m])
        return cut_out(img, seg, label, float(marks["angle"][m]), box=boxes[label])
    with ThreadPoolExecutor(threads(), thread_name_prefix="cut-out") as pool:
        return iter(list(pool.map(cut, which)))


def _classes_and_marks(img, classes, shape, factor):
    """The example's classes (its segmentation's regions, or the classes given, resized to ``img``) and its
    candidate marks: the segmentation on a thread of its own while the marks are found."""
    from concurrent.futures import ThreadPoolExecutor

    from skimage import transform
    if classes is not None:
        classes = np.asarray(classes)
        if classes.shape[:2] != tuple(shape):
            raise StrokeError("usage", "the class image and the example differ in size")
        if factor < 1:
            classes = transform.resize(classes, img.shape[:2], order=0, preserve_range=True,
                                       anti_aliasing=False).astype(np.int64)
        return (classes, *mark_candidates(img))
    from strokefmt.methods.guo.segment import SegmentOptions, segment
    with ThreadPoolExecutor(1, thread_name_prefix="classes") as pool:
        regions = pool.submit(lambda: segment(img, SegmentOptions(merge=20.0, min_share=0.03))[0])
        seg, marks = mark_candidates(img)
        return regions.result(), seg, marks


def extract(img, *, per_class: int = 24, max_classes: int = 5, work_size: int = 1024, classes=None) -> Library:
    """A brush library from an example painting ``img`` (h, w, 3 sRGB in [0, 1]).

    Parameters
    ----------
    classes : (h, w) int labels, optional
        The example's regions; default: its mean-shift regions, the largest
        ``max_classes`` kept (marks elsewhere join the nearest in colour).

    Raises
    ------
    StrokeError
        'value' when the painting holds no usable brush mark.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from skimage import transform

    img = np.asarray(img, np.float32)[..., :3]
    h, w = img.shape[:2]
    if min(h, w) < 16:
        raise StrokeError("value", f"the example is {w} x {h} pixels: too small to find brush marks in")
    factor = min(1.0, work_size / max(h, w))
    if factor < 1:
        img = transform.resize(img, (round(h * factor), round(w * factor)), anti_aliasing=True).astype(np.float32)
    classes, seg, marks = _classes_and_marks(img, classes, (h, w), factor)
    if not len(marks["id"]):
        raise StrokeError("value", "the example holds no usable brush mark (no elongated strokes of one colour)")
    counts = np.bincount(classes.ravel())
    keep = np.argsort(-counts, kind="stable")[:max_classes]
    keep = keep[counts[keep] > 0]
    from strokefmt.imaging.lab import image_lab
    lab = image_lab(img)
    class_lab = np.array([lab[classes == k].mean(axis=0) for k in keep])
    mark_class = classes[np.clip(marks["y"].round().astype(int), 0, img.shape[0] - 1),
                         np.clip(marks["x"].round().astype(int), 0, img.shape[1] - 1)]
    index = {int(k): i for i, k in enumerate(keep)}
    mapped = np.array([index.get(int(c), -1) for c in mark_class])
    stray = mapped < 0
    if stray.any():
        d = np.linalg.norm(marks["lab"][stray, None, :] - class_lab[None], axis=2)
        mapped[stray] = d.argmin(axis=1)
    brushes, info = [], []
    chosen = [mine[np.argsort(-marks["score"][mine], kind="stable")][:per_class]
              for mine in (np.flatnonzero(mapped == ci) for ci in range(len(keep)))]
    images = _cut_outs(img, seg, marks, [m for mine in chosen for m in mine])
    for ci, mine in enumerate(chosen):
        for j, m in enumerate(mine):
            brushes.append(Brush(next(images), ci, tuple(float(v) for v in marks["lab"][m]), f"c{ci}-{j:03d}"))
        if len(mine):
            ys = np.nonzero(classes == keep[ci])[0]
            info.append({"id": ci, "name": f"class-{ci}", "lab": [round(float(v), 2) for v in class_lab[ci]],
                         "y": round(float(ys.mean() / img.shape[0]), 4), "count": int(len(mine))})
    if not brushes:
        raise StrokeError("value", "the example holds no usable brush mark")
    # the example's class of every pixel: its region's class, or the class nearest in colour
    n = int(classes.max()) + 1
    flat = classes.ravel()
    counts_all = np.maximum(np.bincount(flat, minlength=n), 1)
    region_lab = np.stack([np.bincount(flat, lab[..., c].ravel(), n) / counts_all for c in range(3)], axis=1)
    region_class = np.linalg.norm(region_lab[:, None] - class_lab[None], axis=2).argmin(axis=1)
    for k, i in index.items():
        region_class[k] = i
    return Library(brushes, info, class_map=region_class[classes].astype(np.int32))


# -- shape variation ----------------------------------------------------------------------------

#: A variant's free-form deformation: control points moved by up to this share of the brush's size, on this mesh.
DEFORM_AMOUNT, DEFORM_MESH = 0.08, (3, 5)


def deform(image, rng, *, amount: float = DEFORM_AMOUNT, mesh=DEFORM_MESH) -> np.ndarray:
    """The brush image warped by a free-form deformation (Sederberg and Parry): a ``mesh`` of control
    points around the brush, each moved at random by up to ``amount`` of the brush's size, the
    displacement interpolated smoothly (cubic spline) over the image.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    return _deformed(image, rng.uniform(-1, 1, (2,) + tuple(mesh)), amount)


def _deformed(image, unit_moves, amount: float) -> np.ndarray:
    """:func:`deform` by the control points' moves drawn already (2 x mesh, in -1 .. 1)."""
    from scipy import ndimage
    from skimage.transform import warp

    h, w = image.shape[:2]
    mesh = unit_moves.shape[1:]
    pad = max(2, int(round(amount * max(h, w))))
    padded = np.pad(image, ((pad, pad), (pad, pad)) + ((0, 0),) * (image.ndim - 2))
    ph, pw = padded.shape[:2]
    moves = unit_moves * amount * np.array([h, w])[:, None, None]
    dy = ndimage.zoom(moves[0], (ph / mesh[0], pw / mesh[1]), order=3, mode="nearest")[:ph, :pw]
    dx = ndimage.zoom(moves[1], (ph / mesh[0], pw / mesh[1]), order=3, mode="nearest")[:ph, :pw]
    rows, cols = np.mgrid[0:ph, 0:pw].astype(np.float64)
    coords = np.array([rows + dy, cols + dx])
    if image.ndim == 2:
        return np.clip(warp(padded, coords, order=1, mode="constant"), 0, 1).astype(np.float32)
    premult = np.dstack([padded[..., :3] * padded[..., 3:4], padded[..., 3:4]])
    out = np.stack([warp(premult[..., c], coords, order=1, mode="constant") for c in range(4)], axis=-1)
    a = np.clip(out[..., 3:4], 0, 1)
    rgb = np.where(a > 1e-6, out[..., :3] / np.maximum(a, 1e-6), 0)
    return np.dstack([np.clip(rgb, 0, 1), a]).astype(np.float32)


def with_variants(library: Library, variants: int, seed: int = 0) -> Library:
    """The library with ``variants`` deformed copies of every brush (named NAME-v1, NAME-v2...).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from concurrent.futures import ThreadPoolExecutor

    from strokefmt.kernels import threads
    rng = np.random.default_rng(seed)
    # the moves drawn in order (as deform() would draw them), the warps made side by side
    jobs = [(b.image, rng.uniform(-1, 1, (2,) + DEFORM_MESH)) for b in library.brushes for _ in range(variants)]
    with ThreadPoolExecutor(threads(), thread_name_prefix="variants") as pool:
        warped = iter(pool.map(lambda job: _deformed(job[0], job[1], DEFORM_AMOUNT), jobs))
    out = []
    for b in library.brushes:
        out.append(b)
        out.extend(Brush(next(warped), b.klass, b.lab, f"{b.name}-v{k}") for k in range(1, variants + 1))
    return Library(out, library.classes, library.folder, library.class_map)


# -- the built-in library ---------------------------------------------------------------------

def builtin_library() -> Library:
    """Procedural bristle brushes (grey: the stroke's colour tints them), one class.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from strokefmt.render.textures import BUILTIN, builtin_brush
    brushes = [Brush(builtin_brush(name), 0, (50.0, 0.0, 0.0), name) for name in BUILTIN]
    return Library(brushes, [{"id": 0, "name": "bristle", "lab": [50.0, 0.0, 0.0], "y": 0.5,
                              "count": len(brushes)}], folder=None)
