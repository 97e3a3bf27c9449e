"""The skia stamp rasterizer: each stroke drawn as an anti-aliased shape.

Stamps are drawn on a transparent premultiplied float surface and the
layer composited over the canvas; "over" is associative, so this equals
painting them on the canvas one by one.  Colours are given to skia as the
numbers to blend (linear light or sRGB), on a surface with no colour space,
so skia does not convert them.
"""

from __future__ import annotations

import math

import numpy as np
import skia

from strokefmt.render.geometry import CIRCLE, CURVE, ELLIPSE, LINE, POINTS, POLYGON, RECT, extent, points_offsets


def draw_layer(ps, h: int, w: int) -> np.ndarray:
    """Premultiplied RGBA (h, w, 4) of the stamps of ``ps`` over transparency."""
    info = skia.ImageInfo.Make(w, h, skia.kRGBA_F32_ColorType, skia.kPremul_AlphaType)
    surface = skia.Surface.MakeRaster(info)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    fill = skia.Paint(AntiAlias=True, Style=skia.Paint.kFill_Style)
    line = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style, StrokeCap=skia.Paint.kRound_Cap)
    r = extent(ps)
    visible = ((ps.cx + r > 0) & (ps.cx - r < w) & (ps.cy + r > 0) & (ps.cy - r < h) & (ps.colour[:, 3] > 0))
    cx, cy, length, width = ps.cx, ps.cy, ps.length, ps.width
    ux, uy, kind, colour = ps.ux, ps.uy, ps.kind, ps.colour
    degrees = -np.degrees(np.arctan2(-uy, ux))  # skia turns clockwise on screen
    for i in np.flatnonzero(visible).tolist():
        c = colour[i]
        k = kind[i]
        paint = line if k == CURVE else fill
        paint.setColor4f(skia.Color4f(float(c[0]), float(c[1]), float(c[2]), float(c[3])))
        x, y, a, b = float(cx[i]), float(cy[i]), float(length[i]) / 2, float(width[i]) / 2
        if k == CIRCLE:
            canvas.drawCircle(x, y, a, paint)
        elif k in (ELLIPSE, RECT, LINE):
            canvas.save()
            canvas.translate(x, y)
            canvas.rotate(float(degrees[i]))
            rect = skia.Rect.MakeLTRB(-a, -b, a, b)
            if k == ELLIPSE:
                canvas.drawOval(rect, paint)
            else:
                canvas.drawRect(rect, paint)
            canvas.restore()
        elif k == POLYGON:
            n = max(3, int(ps.param[i]))
            ang = (2 * np.arange(n) + 1) * math.pi / n  # the numpy rasterizer's vertices
            along, across = a * np.cos(ang), a * np.sin(ang)
            px = x + along * ux[i] + across * uy[i]
            py = y + along * uy[i] - across * ux[i]
            path = skia.Path()
            path.moveTo(float(px[0]), float(py[0]))
            for vx, vy in zip(px[1:].tolist(), py[1:].tolist()):
                path.lineTo(vx, vy)
            path.close()
            canvas.drawPath(path, paint)
        elif k == POINTS:
            dot = max(a / 5, 0.6)
            for ox, oy in points_offsets(ps.index[i:i + 1], np.array([a]))[0].tolist():
                canvas.drawCircle(x + ox, y + oy, dot, paint)
        elif k == CURVE:
            bend = float(ps.bend[i])
            paint.setStrokeWidth(2 * b)
            path = skia.Path()
            path.moveTo(x - a * ux[i], y - a * uy[i])
            ctrl = bend * a  # across offset of the control point: bend * length / 2
            path.quadTo(x + ctrl * uy[i], y - ctrl * ux[i], x + a * ux[i], y + a * uy[i])
            canvas.drawPath(path, paint)
    return surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_F32_ColorType, alphaType=skia.kPremul_AlphaType)


def draw(canvas: np.ndarray, ps) -> None:
    """Composite the stamps of ``ps`` over ``canvas`` (premultiplied), drawn on a layer of their own by skia."""
    layer = draw_layer(ps, canvas.shape[0], canvas.shape[1])
    canvas *= 1 - layer[..., 3:4]
    canvas += layer
