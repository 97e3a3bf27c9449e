"""The pure-numpy stamp rasterizer: coverage from signed distances.

Each stamp's coverage of a pixel is ``clip(0.5 - d, 0, 1)`` with ``d`` the
signed distance (pixels) from the pixel centre to the brush outline: a box
filter one pixel wide, which is what analytic anti-aliasing approximates.
Strokes are composited one after another (a Python loop over strokes, each
vectorized over its bounding box): the fallback when skia is missing.
"""

from __future__ import annotations

import numpy as np

from strokefmt.render.geometry import (
    CIRCLE,
    CURVE,
    ELLIPSE,
    LINE,
    POINTS,
    POLYGON,
    RECT,
    TEXTURE,
    extent,
    points_offsets,
)


def signed_distance(kind, along, across, length, width, sides=6, bend=1.0):
    """Signed distance (pixels) from local coordinates to a brush's outline."""
    a, b = length / 2.0, width / 2.0
    if kind == CIRCLE:
        return np.hypot(along, across) - a
    if kind == ELLIPSE:
        a, b = max(a, 1e-6), max(b, 1e-6)
        k = np.sqrt((along / a) ** 2 + (across / b) ** 2)
        grad = np.sqrt((along / (a * a)) ** 2 + (across / (b * b)) ** 2)
        return np.where(k > 0, (k - 1) * k / np.maximum(grad, 1e-12), -min(a, b))
    if kind in (RECT, LINE):
        dx, dy = np.abs(along) - a, np.abs(across) - b
        return np.hypot(np.maximum(dx, 0), np.maximum(dy, 0)) + np.minimum(np.maximum(dx, dy), 0)
    if kind == POLYGON:
        n = max(3, int(sides))
        ang = np.arctan2(across, along)
        sector = 2 * np.pi / n
        local = (ang + np.pi / n) % sector - np.pi / n
        r = np.hypot(along, across)
        apothem = a * np.cos(np.pi / n)
        return r * np.cos(local) - apothem
    if kind == CURVE:
        return curve_distance(along, across, length, width, bend)
    raise ValueError(kind)


def curve_control(length, bend):
    """The quadratic Bezier of the ``curve`` brush in local coordinates: ends at
    -+length/2 on the axis, control point bend * length / 2 across it (so the
    apex lies bend * length / 4 from the axis, as the ``curved`` brush's)."""
    return (-length / 2, 0.0), (0.0, bend * length / 2), (length / 2, 0.0)


def curve_distance(along, across, length, width, bend, segments=16):
    p0, p1, p2 = curve_control(length, bend)
    t = np.linspace(0, 1, segments + 1)
    px = (1 - t) ** 2 * p0[0] + 2 * (1 - t) * t * p1[0] + t ** 2 * p2[0]
    py = (1 - t) ** 2 * p0[1] + 2 * (1 - t) * t * p1[1] + t ** 2 * p2[1]
    best = np.full(np.shape(along), np.inf)
    for i in range(segments):
        ax, ay, bx, by = px[i], py[i], px[i + 1], py[i + 1]
        vx, vy = bx - ax, by - ay
        h = np.clip(((along - ax) * vx + (across - ay) * vy) / max(vx * vx + vy * vy, 1e-12), 0, 1)
        best = np.minimum(best, np.hypot(along - ax - h * vx, across - ay - h * vy))
    return best - width / 2


def local_coordinates(dx, dy, ux, uy):
    """Pixel offsets from a stroke's centre in its frame: along its direction
    u = (ux, uy), and across it, towards its left as displayed (u turned a
    quarter counter-clockwise on screen is (uy, -ux), since y points down)."""
    return dx * ux + dy * uy, dx * uy - dy * ux


def stamp_coverage(ps, i, x0, y0, x1, y1, *, clipped: bool = True):
    """Coverage (y1-y0, x1-x0) of stamp ``i`` over the pixel box [x0, x1) x [y0, y1); not ``clipped``: 0.5 less the
    signed distance to the outline, as the kernels keep it."""
    xs = np.arange(x0, x1) + 0.5 - ps.cx[i]
    ys = np.arange(y0, y1) + 0.5 - ps.cy[i]
    dx, dy = np.meshgrid(xs, ys)
    kind = int(ps.kind[i])
    if kind == POINTS:
        radius = ps.length[i] / 2
        dot = max(radius / 5, 0.6)
        offsets = points_offsets(ps.index[i:i + 1], np.array([radius]))[0]
        d = np.full(dx.shape, np.inf)
        for ox, oy in offsets:
            d = np.minimum(d, np.hypot(dx - ox, dy - oy) - dot)
    else:
        along, across = local_coordinates(dx, dy, ps.ux[i], ps.uy[i])
        d = signed_distance(kind, along, across, ps.length[i], ps.width[i], ps.param[i], ps.bend[i])
    return (np.clip(0.5 - d, 0.0, 1.0) if clipped else 0.5 - d).astype(np.float32)


def draw_stamps(canvas: np.ndarray, ps, textures=None, medium=None) -> None:
    """Composite every stroke of ``ps`` over ``canvas`` (H, W, 4 premultiplied), in order; in ``medium``'s
    paint when given (strokefmt.render.impasto.PaintLayer)."""
    h, w = canvas.shape[:2]
    r = extent(ps)
    x0s = np.maximum(np.floor(ps.cx - r), 0).astype(np.int64)
    x1s = np.minimum(np.ceil(ps.cx + r), w).astype(np.int64)
    y0s = np.maximum(np.floor(ps.cy - r), 0).astype(np.int64)
    y1s = np.minimum(np.ceil(ps.cy + r), h).astype(np.int64)
    for i in np.flatnonzero((x1s > x0s) & (y1s > y0s) & (ps.colour[:, 3] > 0)):
        x0, x1, y0, y1 = x0s[i], x1s[i], y0s[i], y1s[i]
        inside = None
        if ps.kind[i] == TEXTURE:
            cov, tint = textures.coverage(ps, i, x0, y0, x1, y1)
        else:
            raw, tint = stamp_coverage(ps, i, x0, y0, x1, y1, clipped=False), None
            cov, inside = np.clip(raw, 0.0, 1.0), raw.astype(np.float64) - 0.5
        alpha = cov * ps.colour[i, 3]
        region = canvas[y0:y1, x0:x1]
        rgb = ps.colour[i, :3] if tint is None else tint
        if ps.shade[i]:
            rgb = _shaded(ps, i, x0, y0, x1, y1, rgb)
        if medium is not None:
            rgb, alpha = _painted(ps, i, x0, y0, x1, y1, rgb, alpha, inside, medium)
            medium.lay(region, rgb, alpha)
            continue
        region[..., :3] = rgb * alpha[..., None] + region[..., :3] * (1 - alpha[..., None])
        region[..., 3] = alpha + region[..., 3] * (1 - alpha)


def _painted(ps, i, x0, y0, x1, y1, rgb, alpha, inside, medium):
    """Stamp ``i``'s colours and alpha in the medium (csrc/stamps.c, medium_pixel), its paint laid on the
    layer's height; only the pixels it covers are touched.  ``inside``: each pixel's distance inside its outline
    (None for a brush image)."""
    xs = np.arange(x0, x1) + 0.5 - ps.cx[i]
    ys = np.arange(y0, y1) + 0.5 - ps.cy[i]
    dx, dy = np.meshgrid(xs, ys)
    along, across = local_coordinates(dx, dy, ps.ux[i], ps.uy[i])
    length, width = max(ps.length[i], 1e-9), max(ps.width[i], 1e-9)
    return medium.paint((ps.seed[i], ps.length[i], ps.width[i]), along / length + 0.5, 2 * across / width, inside,
                        rgb, alpha, (y0, y1, x0, x1))


def _shaded(ps, i, x0, y0, x1, y1, rgb):
    """Per-pixel colours of stamp ``i`` under its shading mode."""
    from strokefmt.render.shading import shade
    xs = np.arange(x0, x1) + 0.5 - ps.cx[i]
    ys = np.arange(y0, y1) + 0.5 - ps.cy[i]
    dx, dy = np.meshgrid(xs, ys)
    along, across = local_coordinates(dx, dy, ps.ux[i], ps.uy[i])
    a, b = max(ps.length[i] / 2, 1e-9), max(ps.width[i] / 2, 1e-9)
    rgb = np.broadcast_to(np.asarray(rgb, np.float32), dx.shape + (3,))
    return shade(rgb, np.int64(ps.shade[i]), along / a, across / b, -dy / max(a, b))
