"""Path strokes in pixels (spec 1.7): each run of records becomes one stroke along a smooth curve.

The curve is the uniform Catmull-Rom spline through the control points (the
end points doubled): it passes through every point of the file, so what a
painter traced, Hertzmann's control points and a Bezier's ends stay on the
stroke, and each span depends on four points only.  Width, colour and alpha
are interpolated along it with the same basis.  The spline is sampled into
a polyline about every two pixels, which the compiled kernel
(strokefmt/kernels/csrc/paths.c) or numpy draws as round-capped segments of
varying radius.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.paths import VERTEX, runs

#: Polyline samples: one about every SAMPLE_PIXELS along a span, at most MAX_SAMPLES a span.
SAMPLE_PIXELS = 2.0
MAX_SAMPLES = 64
#: Columns of a polyline point (csrc/kernels.h, V_*).
X, Y, RADIUS, RED, GREEN, BLUE, ALPHA, U, COLUMNS = range(9)


@dataclass
class PathGeometry:
    """The polylines of a painting's path strokes: ``points`` (m, COLUMNS), path i in
    ``points[starts[i]:starts[i + 1]]``; ``shift`` is subtracted from x and y (a band's or tile's origin)."""

    points: np.ndarray
    starts: np.ndarray
    shift: tuple = (0.0, 0.0)

    def shifted(self, dx: float, dy: float) -> "PathGeometry":
        return PathGeometry(self.points, self.starts, (self.shift[0] + dx, self.shift[1] + dy))

    def local_points(self) -> np.ndarray:
        if self.shift == (0.0, 0.0):
            return self.points
        out = self.points.copy()
        out[:, X] -= self.shift[0]
        out[:, Y] -= self.shift[1]
        return out


def catmull_rom(control: np.ndarray) -> np.ndarray:
    """Sample the Catmull-Rom spline through ``control`` (k, c) points (k >= 2): rows of c values, the first
    and last control points included, about every SAMPLE_PIXELS along each span.  Columns 0-2 (x, y, radius)
    follow the spline; the others (colour, alpha) are interpolated linearly from point to point."""
    padded = np.concatenate([control[:1], control, control[-1:]])
    p0, p1, p2, p3 = padded[:-3], padded[1:-2], padded[2:-1], padded[3:]
    chord = np.hypot(*(p2[:, :2] - p1[:, :2]).T)
    count = np.clip(np.ceil(chord / SAMPLE_PIXELS), 1, MAX_SAMPLES).astype(np.int64)
    span = np.repeat(np.arange(len(p1)), count)
    t = (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)) / np.repeat(count, count)
    t = t[:, None]
    a, b, c, d = p0[span], p1[span], p2[span], p3[span]
    out = 0.5 * (2 * b + (c - a) * t + (2 * a - 5 * b + 4 * c - d) * t ** 2 + (3 * b - a - 3 * c + d) * t ** 3)
    # colour and alpha (the columns after x, y and the radius) go straight from point to point: no overshoot
    out[:, 3:] = b[:, 3:] + (c[:, 3:] - b[:, 3:]) * t
    return np.concatenate([out, control[-1:]])


def path_strokes(ps, strokes):
    """Gather path strokes: the pixel strokes and records of the strokes (a path counts once, at its first
    record), with each path's polyline; ``(ps, strokes, None)`` when there are none."""
    from strokefmt.render.geometry import PATH

    if VERTEX not in strokes.dtype.names or not (strokes[VERTEX] > 0).any():
        return ps, strokes, None
    starts, lengths = runs(strokes)
    values = np.column_stack([ps.cx, ps.cy, ps.length / 2, ps.colour[:, 0], ps.colour[:, 1], ps.colour[:, 2],
                              ps.colour[:, 3]])
    multi = lengths > 1
    lines, reach = [], np.zeros(len(starts))
    for k in np.flatnonzero(multi):
        line = catmull_rom(values[starts[k]:starts[k] + lengths[k]])
        line[:, RADIUS] = np.maximum(line[:, RADIUS], 0)
        arc = np.concatenate([[0], np.cumsum(np.hypot(*np.diff(line[:, :2], axis=0).T))])
        lines.append(np.column_stack([line, arc / max(arc[-1], 1e-9)]))
        reach[k] = np.max(np.hypot(line[:, X] - ps.cx[starts[k]], line[:, Y] - ps.cy[starts[k]]) + line[:, RADIUS])
    heads = ps.select(starts)
    heads.kind = np.where(multi, PATH, heads.kind)
    heads.param = np.where(multi, np.cumsum(multi) - 1, heads.param)
    heads.reach = np.where(multi, reach, 0.0)
    offsets = np.concatenate([[0], np.cumsum([len(line) for line in lines])]).astype(np.int64)
    heads.paths = PathGeometry(np.concatenate(lines) if lines else np.zeros((0, COLUMNS)), offsets)
    return heads, strokes[starts], heads.paths


def draw_paths(canvas: np.ndarray, ps, compiled: bool) -> None:
    """Composite the path strokes of ``ps`` (all of kind PATH) over ``canvas``, in order."""
    geometry = ps.paths
    points = geometry.local_points()
    index = ps.param.astype(np.int64)
    first, last = geometry.starts[index], geometry.starts[index + 1]
    h, w = canvas.shape[:2]
    heads = np.zeros((len(ps), 6))
    if len(points):
        r = np.maximum.reduceat(points[:, RADIUS], first) + 1
        heads[:, 0] = np.floor(np.minimum.reduceat(points[:, X], first) - r)
        heads[:, 1] = np.ceil(np.maximum.reduceat(points[:, X], first) + r)
        heads[:, 2] = np.floor(np.minimum.reduceat(points[:, Y], first) - r)
        heads[:, 3] = np.ceil(np.maximum.reduceat(points[:, Y], first) + r)
    heads[:, 0:2] = np.clip(heads[:, 0:2], 0, w)
    heads[:, 2:4] = np.clip(heads[:, 2:4], 0, h)
    heads[:, 4], heads[:, 5] = first, last
    if compiled:
        from strokefmt.kernels import _native, threads
        _native.paths(canvas, h, w, heads, len(heads), np.ascontiguousarray(points), len(points), threads())
        return
    for head in heads:
        _draw_path_numpy(canvas, points[int(head[4]):int(head[5])], head[:4].astype(np.int64))


def _draw_path_numpy(canvas: np.ndarray, points: np.ndarray, box) -> None:
    """The compiled kernel's path in numpy: segment by segment over its box, the largest coverage kept."""
    x0, x1, y0, y1 = (int(v) for v in box)
    if x1 <= x0 or y1 <= y0:
        return
    cov = np.zeros((y1 - y0, x1 - x0), np.float32)  # as the compiled kernel keeps it
    rgba = np.zeros((y1 - y0, x1 - x0, 4))
    for p, q in zip(points[:-1], points[1:]):
        r = max(p[RADIUS], q[RADIUS]) + 1
        sx0, sx1 = max(x0, int(np.floor(min(p[X], q[X]) - r))), min(x1, int(np.ceil(max(p[X], q[X]) + r)))
        sy0, sy1 = max(y0, int(np.floor(min(p[Y], q[Y]) - r))), min(y1, int(np.ceil(max(p[Y], q[Y]) + r)))
        if sx1 <= sx0 or sy1 <= sy0:
            continue
        yy, xx = np.mgrid[sy0:sy1, sx0:sx1]
        dx, dy = xx + 0.5 - p[X], yy + 0.5 - p[Y]
        vx, vy = q[X] - p[X], q[Y] - p[Y]
        length2 = vx * vx + vy * vy
        t = np.clip((dx * vx + dy * vy) / length2, 0, 1) if length2 > 1e-12 else np.zeros(dx.shape)
        radius = p[RADIUS] + t * (q[RADIUS] - p[RADIUS])
        c = np.minimum(0.5 - (np.hypot(dx - t * vx, dy - t * vy) - radius), 1)
        window = (slice(sy0 - y0, sy1 - y0), slice(sx0 - x0, sx1 - x0))
        better = c > cov[window]
        cov[window] = np.where(better, c, cov[window]).astype(np.float32)
        colour = p[RED:ALPHA + 1] + t[..., None] * (q[RED:ALPHA + 1] - p[RED:ALPHA + 1])
        rgba[window] = np.where(better[..., None], colour, rgba[window])
    alpha = (cov * rgba[..., 3])[..., None]
    target = canvas[y0:y1, x0:x1]
    target[..., :3] = rgba[..., :3] * alpha + target[..., :3] * (1 - alpha)
    target[..., 3:] = alpha + target[..., 3:] * (1 - alpha)
