"""Path strokes in pixels (spec 1.7): each run of records becomes one stroke along a smooth curve.

The curve is the uniform Catmull-Rom spline through the control points (the
end points doubled): it passes through every point of the file, so what a
painter traced, Hertzmann's control points and a Bezier's ends stay on the
stroke, and each span depends on four points only.  Width, colour and alpha
are interpolated along it with the same basis.  The spline is sampled into
a polyline within half a pixel of it, which the compiled kernel
(strokefmt/kernels/csrc/paths.c) or numpy draws as round-capped segments of
varying radius.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.paths import VERTEX, runs
from strokefmt.render.textures import BRUSH_COLUMNS_REVERSED, BRUSH_GREY, BRUSH_NEAREST, BRUSH_ROWS_REVERSED, unpremultiply

MAX_SAMPLES = 64
#: Columns of a polyline point (csrc/kernels.h, V_*).
X, Y, RADIUS, RED, GREEN, BLUE, ALPHA, U, COLUMNS = range(9)


@dataclass
class PathGeometry:
    """The polylines of a painting's path strokes: ``points`` (m, COLUMNS), path i in
    ``points[starts[i]:starts[i + 1]]``, within the pixel box ``boxes[i]`` (x0, x1, y0, y1, its width
    included); ``shift`` is subtracted from x and y (a band's or tile's origin)."""

    points: np.ndarray
    starts: np.ndarray
    boxes: np.ndarray
    shift: tuple = (0.0, 0.0)

    def shifted(self, dx: float, dy: float) -> "PathGeometry":
        return PathGeometry(self.points, self.starts, self.boxes, (self.shift[0] + dx, self.shift[1] + dy))

    def local_points(self) -> np.ndarray:
        if self.shift == (0.0, 0.0):
            return self.points
        out = self.points.copy()
        out[:, X] -= self.shift[0]
        out[:, Y] -= self.shift[1]
        return out


def catmull_rom(control: np.ndarray, first: np.ndarray, count: np.ndarray):
    """Sample the Catmull-Rom splines through runs of control points: run k is ``control[first[k]:first[k] +
    count[k]]`` (count >= 2), its end points doubled.  Gives the samples (rows of ``control``'s columns, each
    run's first and last control points included) and where each run's samples start.  Columns 0-2 (x, y,
    radius) follow the spline; the others (colour, alpha) go linearly from point to point, so they never
    overshoot.  A span is cut in as many pieces as keep the polyline within TOLERANCE pixels of the curve."""
    spans = count - 1
    run = np.repeat(np.arange(len(first)), spans)
    j = np.arange(spans.sum()) - np.repeat(np.cumsum(spans) - spans, spans)
    b = first[run] + j
    c = b + 1
    a = np.maximum(b - 1, first[run])
    d = np.minimum(c + 1, first[run] + count[run] - 1)
    pieces = _pieces(control[a, :3], control[b, :3], control[c, :3], control[d, :3])
    per_run = np.bincount(run, weights=pieces, minlength=len(first)).astype(np.int64) + 1
    starts = np.concatenate([[0], np.cumsum(per_run)])
    samples = np.empty((starts[-1], control.shape[1]))
    is_last = np.zeros(starts[-1], bool)
    is_last[starts[1:] - 1] = True
    samples[is_last] = control[first + count - 1]
    inner = np.flatnonzero(~is_last)
    done = 0
    for lo in range(0, len(b), BLOCK_SPANS):  # a block of spans at a time: memory bounded by the block
        hi = min(len(b), lo + BLOCK_SPANS)
        block = _sample_spans(control, a[lo:hi], b[lo:hi], c[lo:hi], d[lo:hi], pieces[lo:hi])
        samples[inner[done:done + len(block)]] = block
        done += len(block)
    return samples, starts


#: Largest distance (pixels) between a span of the curve and its polyline (the outline strays as much at most);
#: spans are cut into at most MAX_SAMPLES.
TOLERANCE = 0.5
BLOCK_SPANS = 1 << 16


def _pieces(p0, p1, p2, p3) -> np.ndarray:
    """Pieces for each span p1 -> p2: a Hermite span strays from its chord by about a quarter of its tangents'
    difference from the chord, and n pieces divide that by n squared (x, y and the radius together)."""
    chord = p2 - p1
    stray = np.maximum(np.linalg.norm((p2 - p0) / 2 - chord, axis=1), np.linalg.norm((p3 - p1) / 2 - chord, axis=1))
    return np.clip(np.ceil(np.sqrt(stray / 4 / TOLERANCE)), 1, MAX_SAMPLES).astype(np.int64)


def _sample_spans(control, a, b, c, d, pieces) -> np.ndarray:
    span = np.repeat(np.arange(len(b)), pieces)
    t = ((np.arange(pieces.sum()) - np.repeat(np.cumsum(pieces) - pieces, pieces)) / pieces[span])[:, None]
    p1, p2 = control[b[span]], control[c[span]]
    out = p1 + (p2 - p1) * t  # colour and alpha: linear
    q0, q1, q2, q3 = control[a[span], :3], p1[:, :3], p2[:, :3], control[d[span], :3]
    out[:, :3] = 0.5 * (2 * q1 + (q2 - q0) * t + (2 * q0 - 5 * q1 + 4 * q2 - q3) * t ** 2
                        + (3 * q1 - q0 - 3 * q2 + q3) * t ** 3)
    return out


def path_strokes(ps, strokes, in_medium: bool = False):
    """Gather path strokes: the pixel strokes and records of the strokes (a path counts once, at its first
    record), with each path's polyline; ``(ps, strokes, None)`` when there are none.  A path whose first
    record has the ``fill`` brush is a filled polygon: its points are its corners, unsampled; a ``fill``
    stroke of fewer than three points draws nothing.  ``in_medium``: the polylines are spread for a paint
    medium's marks (:func:`spread`)."""
    from strokefmt.render.geometry import FILL, PATH, TEXTURE

    has_fill = (ps.kind == FILL).any()
    if not has_fill and (VERTEX not in strokes.dtype.names or not (strokes[VERTEX] > 0).any()):
        return ps, strokes, None
    starts, lengths = runs(strokes)
    control = np.column_stack([ps.cx, ps.cy, ps.length / 2, ps.colour[:, 0], ps.colour[:, 1], ps.colour[:, 2],
                               ps.colour[:, 3]])
    fill = ps.kind[starts] == FILL
    curve = (lengths > 1) & ~fill
    shown = ~fill | (lengths >= 3)
    samples, offsets = catmull_rom(control, starts[curve], lengths[curve])
    samples[:, RADIUS] = np.maximum(samples[:, RADIUS], 0)
    if in_medium:
        samples, offsets = spread(samples, offsets)
    corners = control[np.concatenate([np.arange(a, a + n) for a, n in zip(starts[fill], lengths[fill])]
                                     or [np.zeros(0, np.int64)])]
    corners[:, RADIUS] = 0
    points = np.concatenate([_with_arc(samples, offsets), np.column_stack([corners, np.zeros(len(corners))])])
    offsets = np.concatenate([offsets, offsets[-1] + np.cumsum(lengths[fill])])
    boxes = _boxes(points, offsets)
    order = np.zeros(len(starts), np.int64)  # each stroke's polyline: the curves first, then the polygons
    order[curve] = np.arange(curve.sum())
    order[fill] = curve.sum() + np.arange(fill.sum())
    heads = ps.select(starts)
    heads.texture = np.where(curve & (heads.kind == TEXTURE), heads.param, -1)  # a brush image along the path
    heads.kind = np.where(curve, PATH, heads.kind)
    heads.param = np.where(curve | fill, order, heads.param)
    heads.reach = np.zeros(len(starts))
    drawn = curve | fill
    head_x, head_y = ps.cx[starts[drawn]], ps.cy[starts[drawn]]
    box = boxes[order[drawn]]
    heads.reach[drawn] = np.hypot(np.maximum(np.abs(box[:, 0] - head_x), np.abs(box[:, 1] - head_x)),
                                  np.maximum(np.abs(box[:, 2] - head_y), np.abs(box[:, 3] - head_y)))
    heads.paths = PathGeometry(points, offsets, boxes)
    return heads.select(shown), strokes[starts[shown]], heads.paths


#: A path in a medium is laid this much wider, and on this far (in its widths) before its start and past its end,
#: so that its mark's ragged sides, blunt start and dry tail lie round the flat stroke instead of opening it to
#: what is under it: the path's bristles cover the flat footprint, as a painter lays a stroke to cover its place.
MEDIUM_SPREAD, MEDIUM_LEAD, MEDIUM_TRAIL = 1.2, 0.3, 0.8


def spread(samples: np.ndarray, offsets: np.ndarray):
    """Each path's polyline for a medium: its radius MEDIUM_SPREAD times, and a point more at each end, on
    along its end's direction by MEDIUM_LEAD (before) and MEDIUM_TRAIL (after) of its width there."""
    if not len(samples):
        return samples, offsets
    first, last = offsets[:-1], offsets[1:] - 1
    out = samples.copy()
    out[:, RADIUS] *= MEDIUM_SPREAD
    lead, trail = out[first].copy(), out[last].copy()
    for end, inner, reach, sign in ((lead, np.minimum(first + 1, last), MEDIUM_LEAD, -1.0),
                                    (trail, np.maximum(last - 1, first), MEDIUM_TRAIL, 1.0)):
        direction = end[:, :2] - out[inner, :2] if sign > 0 else out[inner, :2] - end[:, :2]
        norm = np.hypot(direction[:, 0], direction[:, 1])
        unit = np.where(norm[:, None] > 1e-9, direction / np.maximum(norm, 1e-9)[:, None], [1.0, 0.0])
        end[:, :2] += sign * unit * (2 * end[:, RADIUS] * reach)[:, None]
    pieces = np.split(out, first[1:])
    joined = np.concatenate([np.concatenate([lead[k:k + 1], piece, trail[k:k + 1]]) for k, piece in enumerate(pieces)])
    return joined, offsets + 2 * np.arange(len(offsets))


def _with_arc(samples: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """The samples with a last column: the arc length along each path, from 0 to 1."""
    if not len(samples):
        return np.zeros((0, COLUMNS))
    step = np.hypot(*np.diff(samples[:, :2], axis=0).T)
    step[offsets[1:-1] - 1] = 0  # no step from one path to the next
    arc = np.concatenate([[0], np.cumsum(step)])
    arc -= np.repeat(arc[offsets[:-1]], np.diff(offsets))
    total = np.repeat(arc[offsets[1:] - 1], np.diff(offsets))
    return np.column_stack([samples, arc / np.maximum(total, 1e-9)])


def _boxes(points: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Each path's box (x0, x1, y0, y1) in pixels, its radius and a pixel of anti-aliasing included."""
    if len(offsets) < 2:
        return np.zeros((0, 4))
    first = offsets[:-1]
    r = np.maximum.reduceat(points[:, RADIUS], first) + 1
    return np.column_stack([np.minimum.reduceat(points[:, X], first) - r, np.maximum.reduceat(points[:, X], first) + r,
                            np.minimum.reduceat(points[:, Y], first) - r, np.maximum.reduceat(points[:, Y], first) + r])


def draw_paths(canvas: np.ndarray, ps, compiled: bool, textures=None, medium=None) -> None:
    """Composite the path strokes of ``ps`` (all of kind PATH or FILL) over ``canvas``, in order; a path of a
    texture brush has the brush image laid along it (its width across, its length along the whole path).
    In ``medium``'s paint when given (strokefmt.render.impasto.PaintLayer; filled polygons stay flat)."""
    from strokefmt.render.geometry import FILL

    atlas = _atlas(textures)
    edges = np.flatnonzero(np.diff(ps.kind)) + 1
    for run in np.split(np.arange(len(ps)), edges):
        if len(run):
            _draw_run(canvas, ps.select(run), compiled, ps.kind[run[0]] == FILL, atlas, medium)


def _atlas(textures):
    """(images, sizes, index of each brush-table entry's image) of the texture brushes, or empty ones."""
    if textures is None:
        return np.zeros((0, 1, 1, 4), np.float32), np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    from strokefmt.render.stamp_texture import atlas
    if getattr(textures, "atlas", None) is None:
        textures.atlas = atlas(textures)
    return textures.atlas


def path_marks(ps, index: np.ndarray) -> np.ndarray:
    """Each path's (seed, length, width) in pixels for a medium: its polyline's arc length and twice its
    largest radius."""
    geometry = ps.paths
    out = np.zeros((len(index), 3))
    for k, i in enumerate(index):
        run = geometry.points[geometry.starts[i]:geometry.starts[i + 1]]
        out[k] = ps.seed[k], np.hypot(*np.diff(run[:, :2], axis=0).T).sum(), 2 * run[:, RADIUS].max(initial=0)
    return out


def _draw_run(canvas: np.ndarray, ps, compiled: bool, filled: bool, atlas, medium=None) -> None:
    images, sizes, lookup = atlas
    texture = ps.texture if ps.texture is not None else np.full(len(ps), -1)
    texture = np.where(texture >= 0, lookup[np.maximum(texture, 0)] if len(lookup) else -1, -1)
    geometry = ps.paths
    index = ps.param.astype(np.int64)
    h, w = canvas.shape[:2]
    box = geometry.boxes[index] - np.array([geometry.shift[0], geometry.shift[0], geometry.shift[1],
                                            geometry.shift[1]])
    shade = ps.shade if ps.shade is not None else np.zeros(len(ps))
    heads = np.column_stack([np.clip(np.floor(box[:, :2]), 0, w), np.clip(np.floor(box[:, 2:]), 0, h),
                             geometry.starts[index], geometry.starts[index + 1], texture,
                             shade]).astype(np.float64)
    heads[:, 1] = np.clip(np.ceil(box[:, 1]), 0, w)
    heads[:, 3] = np.clip(np.ceil(box[:, 3]), 0, h)
    marks = path_marks(ps, index) if medium is not None and not filled else None
    if compiled:
        from strokefmt.kernels import _native, threads
        kernel = _native.polygons if filled else _native.paths
        k, ih, iw = images.shape[:3]
        painted = () if marks is None else (medium.height, marks, medium.params)
        kernel(canvas, h, w, heads, len(heads), geometry.points, len(geometry.points), *geometry.shift, images, k,
               ih, iw, sizes, threads(), *painted)
        return
    points = geometry.local_points()
    from strokefmt.render.fill_numpy import draw_polygon_numpy
    for j, head in enumerate(heads):
        run, box = points[int(head[4]):int(head[5])], head[:4].astype(np.int64)
        if filled:
            draw_polygon_numpy(canvas, run, box)
        else:
            brush = (images[int(head[6])], sizes[int(head[6])]) if head[6] >= 0 else None
            paint = None if marks is None else (medium, marks[j])
            _draw_path_numpy(canvas, run, box, brush, int(head[7]), paint)


def _draw_path_numpy(canvas: np.ndarray, points: np.ndarray, box, brush=None, shade: int = 0, paint=None) -> None:
    """The compiled kernel's path in numpy: pass 1 fills, segment by segment, the pixels a segment covers whole
    (centre within its smaller radius less half a pixel) with its colour where none did before; pass 2 gives
    the rest the largest coverage of any segment, with that segment's colour (and, for a brush image or a
    shading mode, its place on the path)."""
    x0, x1, y0, y1 = (int(v) for v in box)
    if x1 <= x0 or y1 <= y0:
        return
    cov = np.zeros((y1 - y0, x1 - x0), np.float32)  # as the compiled kernel keeps it
    rgba = np.zeros((y1 - y0, x1 - x0, 4))
    uv = np.zeros((y1 - y0, x1 - x0, 5))
    nearest = brush is not None or paint is not None  # a brush image or a medium: the nearest segment's place
    for whole in ((False,) if nearest else (True, False)):
        for k, (p, q) in enumerate(zip(points[:-1], points[1:])):
            reach = min(p[RADIUS], q[RADIUS]) - 0.5 if whole else max(p[RADIUS], q[RADIUS]) + 1
            if reach <= 0:
                continue
            sx0, sx1 = max(x0, int(np.floor(min(p[X], q[X]) - reach))), min(x1, int(np.ceil(max(p[X], q[X]) + reach)))
            sy0, sy1 = max(y0, int(np.floor(min(p[Y], q[Y]) - reach))), min(y1, int(np.ceil(max(p[Y], q[Y]) + reach)))
            if sx1 <= sx0 or sy1 <= sy0:
                continue
            yy, xx = np.mgrid[sy0:sy1, sx0:sx1]
            dx, dy = xx + 0.5 - p[X], yy + 0.5 - p[Y]
            vx, vy = q[X] - p[X], q[Y] - p[Y]
            length2 = vx * vx + vy * vy
            raw = (dx * vx + dy * vy) / length2 if length2 > 1e-12 else np.zeros(dx.shape)
            t = np.clip(raw, 0, 1)
            on = np.where(((k == 0) & (raw < 0)) | ((k == len(points) - 2) & (raw > 1)), raw, t)  # into a cap
            distance = np.hypot(dx - t * vx, dy - t * vy)
            window = (slice(sy0 - y0, sy1 - y0), slice(sx0 - x0, sx1 - x0))
            if whole:
                c = np.ones(distance.shape)
                better = (distance <= reach) & (cov[window] < 1)
            else:
                c = 0.5 - (distance - (p[RADIUS] + t * (q[RADIUS] - p[RADIUS])))
                if not nearest:
                    c = np.minimum(c, 1)
                    better = (c > cov[window]) & (cov[window] < 1)
                else:
                    better = c > cov[window]
            cov[window] = np.where(better, c, cov[window]).astype(np.float32)
            colour = p[RED:ALPHA + 1] + t[..., None] * (q[RED:ALPHA + 1] - p[RED:ALPHA + 1])
            rgba[window] = np.where(better[..., None], colour, rgba[window])
            if brush is not None or shade or paint is not None:
                point = _brush_point(p, q, t, dx, dy, distance, t if whole else on)
                uv[window] = np.where(better[..., None], point, uv[window])
    ink = rgba[..., :3]
    if shade:
        from strokefmt.render.shading import shade as shaded
        ink = shaded(ink, np.int64(shade), 2 * uv[..., 0] - 1, uv[..., 1], uv[..., 2]).astype(np.float64)
    alpha = np.minimum(cov, 1) * rgba[..., 3]
    if brush is not None:
        sample = _bilinear(*brush, uv)
        alpha = alpha * sample[..., 3]
        ink = ink * (unpremultiply(sample[..., :3], sample[..., 3]) if not brush[1][2] & BRUSH_GREY else 1)  # premultiplied
    target = canvas[y0:y1, x0:x1]
    if paint is not None:
        ink, alpha = _painted_path(paint, points, y0, y1, x0, x1, uv, cov.astype(np.float64) - 0.5, ink, alpha)
        paint[0].lay(target, ink, alpha)
        return
    alpha = alpha[..., None]
    target[..., :3] = ink * alpha + target[..., :3] * (1 - alpha)
    target[..., 3:] = alpha + target[..., 3:] * (1 - alpha)


def _painted_path(paint, points, y0, y1, x0, x1, uv, inside, ink, alpha):
    """A path's pixels in the medium (csrc/paths.c, draw_path): u along the whole path from its start cap's back
    to its end cap's front, v across it, ``inside`` the distance inside its outline."""
    medium, (seed, arc, width) = paint
    r0, r1 = points[0, RADIUS], points[-1, RADIUS]
    whole = max(arc + r0 + r1, 1e-9)
    u = uv[..., 3] * (arc / whole) + r0 / whole
    return medium.paint((seed, whole, width), u, uv[..., 4], inside, ink, alpha, (y0, y1, x0, x1))


def _brush_point(p, q, t, dx, dy, distance, on) -> np.ndarray:
    """(u, v, h, e, f) on a brush laid along the path: arc length, signed distance across over the radius, that
    times the upward part of the across direction (the height above the centre line as displayed), the arc
    length on into the end caps (``on``: the segment's t, unclamped at the path's ends) and the distance across
    square to the path there."""
    vx, vy = q[X] - p[X], q[Y] - p[Y]
    length = np.hypot(vx, vy)
    across = (dx * vy - dy * vx) / length if length > 1e-12 else np.zeros(dx.shape)
    radius = p[RADIUS] + t * (q[RADIUS] - p[RADIUS])
    v = np.clip(np.where(radius > 1e-9, np.copysign(distance, across) / np.maximum(radius, 1e-9), 0), -1, 1)
    up = vx / length if length > 1e-12 else 0.0
    square = np.clip(np.where(radius > 1e-9, across / np.maximum(radius, 1e-9), 0), -1, 1)
    square = np.where(on == t, v, square)
    return np.stack([p[U] + t * (q[U] - p[U]), v, v * up, p[U] + on * (q[U] - p[U]), square], axis=-1)


def _bilinear(image: np.ndarray, size, uv: np.ndarray) -> np.ndarray:
    """The brush image (h, w, 4 of an atlas, ``size`` its height, width, flags) at uv, zero outside: bilinear, or
    at its nearest texel as Image Painter samples (the BRUSH_NEAREST flag, csrc/kernels.h)."""
    th, tw = int(size[0]), int(size[1])
    u = uv[..., 0] * tw - 0.5
    v = (0.5 - uv[..., 1] / 2) * th - 0.5
    flags = int(size[2])
    if flags & BRUSH_NEAREST:
        from strokefmt.render.textures import nearest_planes
        padded = np.pad(image[:th, :tw], ((1, 1), (1, 1), (0, 0)))
        return nearest_planes(padded, u, v, (bool(flags & BRUSH_COLUMNS_REVERSED), bool(flags & BRUSH_ROWS_REVERSED)))
    u0, v0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
    out = np.zeros(uv.shape[:2] + (4,))
    for du in (0, 1):
        for dv in (0, 1):
            uu, vv = u0 + du, v0 + dv
            ok = (uu >= 0) & (uu < tw) & (vv >= 0) & (vv < th)
            wgt = np.where(du, u - u0, 1 - (u - u0)) * np.where(dv, v - v0, 1 - (v - v0))
            out += np.where(ok[..., None], image[np.clip(vv, 0, th - 1), np.clip(uu, 0, tw - 1)], 0) * wgt[..., None]
    return out
