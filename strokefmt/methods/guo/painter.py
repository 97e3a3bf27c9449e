"""Example-based painting end to end (Guo et al., sections "Brush painting" and the overview).

photo -> mean-shift regions -> each region's brush class -> grounding layer ->
direction field per region (key curves by RBF, or synthesized from the
example's compass field, or the photo's own edges) -> per layer, seeds on a
jittered grid, a brush of the region's class on each, turned to the field,
scaled, its shape (a deformed variant, when the library has them) and colour
perturbed -> strokes in layers, coarse first.  The renderer then draws them
over the ground (strokes-render --ground) and fuses them with the photo
(--fuse).

Readings.  A region's class is the library class nearest in mean colour
(CIE76 Delta E / 25) and height in the picture (twice the difference of the
mean heights as fractions of the picture), as sky lies above land.  The
example's rectangle R_e for a class is a square of ``sample_cells`` cells
around the middle of that class's largest area in the example.  Layers halve
neither spacing nor size exactly: each is 1.6 times finer than the last.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Brush as TableBrush
from strokefmt.format.schema import Header, default_columns
from strokefmt.format.values import thinness_for
from strokefmt.imaging.sampling import jittered_grid
from strokefmt.methods.guo import direction as fields
from strokefmt.methods.guo.brushes import Library
from strokefmt.methods.guo.options import ExampleOptions, Layer
from strokefmt.methods.guo.segment import SegmentOptions, segment


def region_classes(lab, regions, library: Library) -> np.ndarray:
    """The library class of each region (see the module's readings).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush painting".
    """
    n = int(regions.max()) + 1
    classes = library.classes or [{"id": 0, "lab": [50, 0, 0], "y": 0.5}]
    ids = np.array([c["id"] for c in classes])
    clab = np.array([c.get("lab", [50, 0, 0]) for c in classes], np.float64)
    cy = np.array([c.get("y", 0.5) for c in classes], np.float64)
    flat = regions.ravel()
    counts = np.maximum(np.bincount(flat, minlength=n), 1)
    rlab = np.stack([np.bincount(flat, lab[..., k].ravel(), n) / counts for k in range(3)], axis=1)
    rows = np.repeat(np.arange(regions.shape[0]), regions.shape[1]) / max(regions.shape[0] - 1, 1)
    ry = np.bincount(flat, rows, n) / counts
    d = np.linalg.norm(rlab[:, None] - clab[None], axis=2) / 25 + 2 * np.abs(ry[:, None] - cy[None])
    return ids[d.argmin(axis=1)]


def paint(photo, library: Library, *, example=None, curves=None, labels=None,
          options: ExampleOptions | None = None):
    """Paint ``photo`` (h, w, 3 sRGB in [0, 1]) with ``library``.

    Parameters
    ----------
    example : (eh, ew, 3) sRGB, optional
        The example painting: its compass field is synthesized over the
        regions, and its flattest patches make the grounding layer.
    curves : list of (k, 2) arrays, optional
        Key curves: their tangents, interpolated by RBF, orient every brush.
    labels : (h, w) ints, optional
        The user's regions (replaces the automatic merging).

    Returns
    -------
    painting : Painting
    ground : (h, w, 3) sRGB, the grounding layer
    regions : (h, w) the regions painted

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush painting".
    """
    options = ExampleOptions() if options is None else options
    o = options
    photo = np.asarray(photo, np.float32)[..., :3]
    h, w = photo.shape[:2]
    if min(h, w) < 4:
        raise StrokeError("usage", f"the photo is {w} x {h} pixels: too small to paint")
    if not library.brushes:
        raise StrokeError("value", "the brush library is empty")
    rng = np.random.default_rng(o.seed)
    regions, clusters, lab = segment(photo, SegmentOptions(), user_labels=labels)
    klass = region_classes(lab, regions, library)
    if curves:
        from strokefmt.methods.guo.curves import check_inside
        check_inside(curves, w, h, slack=1.0, what="photo")
    ex_classes = _example_classes(example, library) if example is not None else None
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(1, thread_name_prefix="ground") as pool:
        # the ground (its own seeded draws) is quilted on a thread of its own while the strokes are laid
        grounding = pool.submit(_ground, photo, regions, klass, example, ex_classes, o)
        painting = _strokes(photo, lab, regions, klass, library, example, ex_classes, curves, rng, o)
        ground = grounding.result()
    painting.header.background = tuple(float(v) for v in np.round(ground.reshape(-1, 3).mean(axis=0), 4)) + (1.0,)
    return painting, ground, regions


def _strokes(photo, lab, regions, klass, library, example, ex_classes, curves, rng, o) -> Painting:
    """The layers of strokes (Guo et al., "Brush painting"), each oriented by its direction field."""
    h, w = photo.shape[:2]
    spacing0 = o.spacing or max(np.hypot(w, h) / 70, 2.0)

    header, names = _header(library, w, h)
    scene = _Scene(photo, regions, klass, header, names, library, rng, o, spacing0)
    settings = list(o.layer_settings) or [Layer() for _ in range(o.layers)]
    fields = {}
    parts = []
    for layer, spec in enumerate(settings):
        kind = _field_kind(layer, spec, curves, example)
        if kind not in fields:
            fields[kind] = _direction_field(photo, lab, regions, klass, example if kind == "example" else None,
                                            ex_classes, curves if kind == "curves" else None, o)
        parts.append(_layer_strokes(scene, layer, spec, fields[kind]))
    strokes = np.concatenate(parts)
    header.meta["method"] = "example (Guo et al. 2006)"
    return Painting(header, strokes)


class _Scene:
    """What every layer of a painting draws from: the photo, its regions and their library classes, the brush
    table, the random generator and the options."""

    def __init__(self, photo, regions, klass, header, names, library, rng, options, spacing0):
        self.photo, self.regions, self.klass = photo, regions, klass
        self.header, self.names, self.library, self.rng, self.o = header, names, library, rng, options
        self.spacing0 = spacing0
        self.by_class = {}
        for i, b in enumerate(library.brushes):
            self.by_class.setdefault(b.klass, []).append(i)
        self.aspects = np.array([max(b.aspect, 1.0) for b in library.brushes])
        self.tinted = np.array([b.image.ndim == 2 for b in library.brushes])  # grey brushes take the photo's colour


def _header(library, w, h):
    """The painting's header, one texture brush per library brush, and those brushes' table indices."""
    header = Header(columns=default_columns(("thinness", "layer")), width=w, height=h)
    names = []
    for b in library.brushes:
        header.brushes.append(TableBrush(f"texture:{b.name}", {"path": f"{library.path_prefix}{b.name}.png"}))
        names.append(len(header.brushes) - 1)
    header.validate()
    return header, names


def _field_kind(layer: int, spec, curves, example) -> str:
    """Which direction field a layer follows: its own choice, or the best there is (curves, example, edges)."""
    kind = spec.field
    if kind == "auto":
        kind = "curves" if curves else ("example" if example is not None else "edges")
    if kind == "curves" and not curves:
        raise StrokeError("usage", f"layer {layer} asks for the key curves' field: give key curves", option="curves")
    if kind == "example" and example is None:
        raise StrokeError("usage", f"layer {layer} asks for the example's field: give an example painting",
                          option="example")
    return kind


def _layer_strokes(scene: _Scene, layer: int, spec, field) -> np.ndarray:
    """The strokes of one layer: seeds on a jittered grid, a brush of the region's class on each, turned by the
    field, scaled and tinted with the layer's noise (Guo et al., section 5)."""
    import fnmatch

    o, rng, photo = scene.o, scene.rng, scene.photo
    h, w = photo.shape[:2]
    allowed = {i for i, b in enumerate(scene.library.brushes) if fnmatch.fnmatchcase(b.name, spec.brushes)}
    if not allowed:
        raise StrokeError("usage", f"layer {layer}: no brush of the library matches {spec.brushes!r}")
    spacing = spec.spacing or scene.spacing0 / 1.6 ** layer
    jitter = o.jitter if spec.jitter is None else spec.jitter
    colour_noise = o.colour_noise if spec.colour_noise is None else spec.colour_noise
    angle_noise = o.angle_noise if spec.angle_noise is None else spec.angle_noise
    size = o.size if spec.size is None else spec.size
    xs, ys = jittered_grid(w, h, spacing, jitter, rng)
    r = scene.regions[np.minimum(ys.astype(int), h - 1), np.minimum(xs.astype(int), w - 1)]
    choice = _brush_choice(scene, scene.klass[r], allowed)
    s = np.zeros(len(xs), scene.header.dtype)
    s["x"], s["y"] = xs, ys
    colour = photo[np.minimum(ys.astype(int), h - 1), np.minimum(xs.astype(int), w - 1)]
    noise = rng.normal(0, colour_noise, (len(xs), 3))
    own = np.clip(1 - np.abs(noise), 0, 1)  # an own-colour brush is tinted a little darker or shifted
    mixed = np.where(scene.tinted[choice][:, None], np.clip(colour + noise, 0, 1), own)
    s["r"], s["g"], s["b"] = mixed.T
    s["a"] = 1.0
    s["size"] = size * spacing * np.clip(1 + o.size_noise * rng.standard_normal(len(xs)), 0.3, 2.0)
    s["direction"] = field(xs, ys, r) + rng.normal(0, angle_noise, len(xs))
    s["thinness"] = thinness_for(1.0 / scene.aspects[choice])
    s["shape"] = np.asarray(scene.names)[choice]
    s["layer"] = layer
    return s


def _brush_choice(scene: _Scene, cls: np.ndarray, allowed) -> np.ndarray:
    """A random allowed brush of each seed's class (any allowed brush where the class has none)."""
    choice = np.empty(len(cls), np.int64)
    layer_every = sorted(allowed)
    for c in np.unique(cls):
        pool = [i for i in scene.by_class.get(int(c), []) if i in allowed] or layer_every
        m = cls == c
        choice[m] = np.asarray(pool)[scene.rng.integers(0, len(pool), m.sum())]
    return choice


def _example_classes(example, library):
    """The example's class map in the library's class ids: the library's own (classes.png, made with it from
    this painting, when its shape fits), else the example's regions, each to the nearest class."""
    cm = library.class_map
    h, w = example.shape[:2]
    if cm is not None and abs(cm.shape[1] / cm.shape[0] - w / h) < 0.01:
        rows = np.minimum((np.arange(h) * cm.shape[0] / h).astype(int), cm.shape[0] - 1)
        cols = np.minimum((np.arange(w) * cm.shape[1] / w).astype(int), cm.shape[1] - 1)
        known = {c["id"] for c in library.classes}
        mapped = cm[rows[:, None], cols[None, :]]
        if np.isin(mapped, list(known)).all():
            return mapped
    regions, _, lab = segment(example, SegmentOptions(merge=20.0, min_share=0.03))
    return region_classes(lab, regions, library)[regions]


def _ground(photo, regions, klass, example, ex_classes, o):
    from scipy import ndimage

    if example is None:
        # a priming of each region's mean colour, softened
        n = int(regions.max()) + 1
        flat = regions.ravel()
        counts = np.maximum(np.bincount(flat, minlength=n), 1)
        means = np.stack([np.bincount(flat, photo[..., c].ravel(), n) / counts for c in range(3)], 1)
        return np.clip(ndimage.gaussian_filter(means[regions], (3, 3, 0)), 0, 1)
    from strokefmt.methods.guo.ground import grounding
    scale = max(photo.shape[:2]) / max(example.shape[:2])
    return grounding(photo.shape[:2], regions, klass, example, ex_classes,
                     patch=int(48), block=max(8, int(24 * max(scale, 0.5))), seed=o.seed)


def _direction_field(photo, lab, regions, klass, example, ex_classes, curves, o):
    """A function (xs, ys, region) -> degrees."""
    if curves:
        from strokefmt.methods.guo.curves import sample_curves
        points, angles = sample_curves(curves, max(2.0, np.hypot(*photo.shape[:2]) / 200))
        return lambda xs, ys, r: fields.rbf_field(points, angles, np.column_stack([xs, ys]))
    if example is not None:
        grids = {}
        example_lab = None
        for reg in range(int(regions.max()) + 1):
            ys, xs = np.nonzero(regions == reg)
            if not len(ys):
                continue
            c = int(klass[reg])
            if c not in grids:
                if example_lab is None:  # once, for every class
                    from strokefmt.imaging.lab import image_lab
                    example_lab = image_lab(np.asarray(example, np.float32)[..., :3])
                grids[c] = _class_sample(example_lab, ex_classes == c, o)
            y0, x0 = ys.min(), xs.min()
            rows = max(1, -(-(ys.max() + 1 - y0) // o.cell))
            cols = max(1, -(-(xs.max() + 1 - x0) // o.cell))
            grids[("region", reg)] = ((x0, y0), fields.synthesize(grids[c], rows, cols, seed=o.seed + reg))

        def from_example(xs, ys, r):
            out = np.zeros(len(xs))
            for reg in np.unique(r):
                m = r == reg
                origin, grid = grids[("region", int(reg))]
                out[m] = fields.idw(grid, origin, o.cell, np.column_stack([xs[m], ys[m]]))
            return out
        return from_example
    from strokefmt.imaging.directions import directions_at
    lum = photo @ np.array([0.299, 0.587, 0.114], np.float32)
    blur = max(1.0, np.hypot(*photo.shape[:2]) / 150)
    return lambda xs, ys, r: directions_at(lum, xs, ys, "gradient", blur=blur)


def _class_sample(lab, mask, o):
    """The compass field on the class's rectangle R_e of the example."""
    from scipy import ndimage

    h, w = mask.shape
    size = min(o.sample_cells * o.cell, h, w)
    size -= size % o.cell
    if not mask.any():
        mask = np.ones_like(mask)
    # the middle of the largest area: the point deepest inside it
    depth = ndimage.distance_transform_edt(mask)
    cy, cx = np.unravel_index(np.argmax(depth), depth.shape)
    y0 = int(np.clip(cy - size // 2, 0, h - size))
    x0 = int(np.clip(cx - size // 2, 0, w - size))
    angles, _ = fields.compass(lab, (x0, y0, size, size), o.cell)
    return angles
