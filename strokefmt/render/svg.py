"""SVG output: stamp brushes as vector shapes, for Inkscape and print shops.

The viewBox is the canvas, in canvas units, so the file scales without loss;
``width`` and ``height`` give the pixel size asked for.  Stamps become
``circle``, ``ellipse``, ``rect``, ``polygon`` and ``path`` elements in
painter's order; a texture brush is embedded once as a PNG mask and each of
its strokes is a rectangle of the stroke's colour seen through it; the
partition brushes (cone, legacy, curved), which are not shapes, are
rasterized and embedded as an image.  SVG blends sRGB-encoded values, so
the file matches ``strokes-render --blend srgb``.
"""

from __future__ import annotations

import base64
import io
import re
from xml.sax.saxutils import escape

import numpy as np

from strokefmt.render.colour import stroke_colours
from strokefmt.render.compose import distinct
from strokefmt.render.geometry import (
    CIRCLE,
    CURVE,
    ELLIPSE,
    FILL,
    LINE,
    PARTITION_KINDS,
    PATH,
    POINTS,
    POLYGON,
    RECT,
    TEXTURE,
    brush_kinds,
    points_offsets,
    to_pixels,
)
from strokefmt.render.path_strokes import path_strokes

#: Characters XML 1.0 does not allow anywhere (section 2.2), which a history line may hold.
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _num(v: float) -> str:
    return f"{v:.6g}"


def _colour(c) -> str:
    r, g, b = (int(round(float(np.clip(v, 0, 1)) * 255)) for v in c[:3])
    return f"#{r:02x}{g:02x}{b:02x}"


def png_data_uri(rgba: np.ndarray) -> str:
    """A data: URI of an 8-bit PNG of ``rgba`` (straight alpha, h x w x 4 in [0, 1])."""
    import os
    import tempfile

    from strokefmt.imaging.imageio import write_image
    fd, tmp = tempfile.mkstemp(suffix=".png")
    os.close(fd)
    try:
        premult = rgba.copy()
        premult[..., :3] *= premult[..., 3:4]
        write_image(tmp, premult.astype(np.float32), blend="srgb")
        with open(tmp, "rb") as f:
            data = f.read()
    finally:
        os.unlink(tmp)
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def painting_to_svg(painting, width: int, height: int, *, brush=None, background=None,
                    brush_folders=()) -> bytes:
    """The SVG document of ``painting`` at ``width`` x ``height`` pixels."""
    header, strokes = painting.header, painting.strokes
    kinds = brush_kinds(header, brush)
    colours = stroke_colours(header, strokes, blend="srgb")
    # geometry in canvas units: one "pixel" per unit, the viewBox scales it
    ps = to_pixels(strokes, 1.0, 1.0, colours, kinds)
    ps, strokes, _ = path_strokes(ps, strokes)
    out = io.StringIO()
    W, H = header.width, header.height
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    out.write(f'<svg xmlns="http://www.w3.org/2000/svg" '
              f'width="{width}" height="{height}" viewBox="0 0 {_num(W)} {_num(H)}">\n')
    if header.history:
        out.write(f"<!-- {xml_comment(header.history[-1])} -->\n")
    bg = np.array(background if background is not None else header.background, np.float64)
    if header.colorspace == "lab" and background is None:
        from strokefmt.render.colour import lab_to_srgb
        bg[:3] = lab_to_srgb(bg[None, :3])[0]
    out.write(f'<rect width="{_num(W)}" height="{_num(H)}" fill="{_colour(bg)}" fill-opacity="{_num(bg[3])}"/>\n')
    textures = None
    if any(k[0] == TEXTURE for k in kinds):
        from strokefmt.render.textures import Textures
        textures = Textures(kinds, folders=brush_folders, blend="srgb")
        out.write("<defs>\n")
        for index, (kind, name, *_) in enumerate(kinds):
            if kind == TEXTURE:
                img = textures.images[name]
                alpha = img if img.ndim == 2 else img[..., 3]
                th, tw = alpha.shape
                rgba = np.dstack([np.repeat(alpha[..., None], 3, axis=2), np.ones_like(alpha)])
                out.write(f'<mask id="brush{index}" maskContentUnits="objectBoundingBox">'
                          f'<image width="1" height="1" preserveAspectRatio="none" '
                          f'href="{png_data_uri(rgba)}"/></mask>\n')
        out.write("</defs>\n")
    layers = strokes["layer"] if "layer" in strokes.dtype.names else np.zeros(len(strokes), np.int64)
    is_partition = np.isin(ps.kind, PARTITION_KINDS)
    for layer in distinct(layers):
        in_layer = layers == layer
        if (in_layer & is_partition).any():
            out.write(_partition_image(header, painting, in_layer & is_partition, width, height, brush))
        for i in np.flatnonzero(in_layer & ~is_partition):
            out.write(_element(ps, int(i)))
    out.write("</svg>\n")
    return out.getvalue().encode("utf-8")


def _element(ps, i: int) -> str:
    k = int(ps.kind[i])
    c = ps.colour[i]
    fill = f'fill="{_colour(c)}" fill-opacity="{_num(c[3])}"'
    x, y = float(ps.cx[i]), float(ps.cy[i])
    a, b = float(ps.length[i]) / 2, float(ps.width[i]) / 2
    theta = float(np.degrees(np.arctan2(-ps.uy[i], ps.ux[i])))
    turn = f'transform="translate({_num(x)} {_num(y)}) rotate({_num(-theta)})"'
    if k == CIRCLE:
        return f'<circle cx="{_num(x)}" cy="{_num(y)}" r="{_num(a)}" {fill}/>\n'
    if k == ELLIPSE:
        return f'<ellipse rx="{_num(a)}" ry="{_num(b)}" {turn} {fill}/>\n'
    if k in (RECT, LINE):
        return f'<rect x="{_num(-a)}" y="{_num(-b)}" width="{_num(2 * a)}" height="{_num(2 * b)}" {turn} {fill}/>\n'
    if k == POLYGON:
        n = max(3, int(ps.param[i]))
        ang = (2 * np.arange(n) + 1) * np.pi / n
        along, across = a * np.cos(ang), a * np.sin(ang)
        px = x + along * ps.ux[i] + across * ps.uy[i]
        py = y + along * ps.uy[i] - across * ps.ux[i]
        pts = " ".join(f"{_num(u)},{_num(v)}" for u, v in zip(px, py))
        return f'<polygon points="{pts}" {fill}/>\n'
    if k == POINTS:
        dot = max(a / 5, 0.6)
        dots = "".join(f'<circle cx="{_num(x + ox)}" cy="{_num(y + oy)}" r="{_num(dot)}"/>'
                       for ox, oy in points_offsets(ps.index[i:i + 1], np.array([a]))[0])
        return f'<g {fill}>{dots}</g>\n'
    if k == CURVE:
        ux, uy, bend = float(ps.ux[i]), float(ps.uy[i]), float(ps.bend[i])
        ctrl = bend * a
        d = (f"M{_num(x - a * ux)},{_num(y - a * uy)} Q{_num(x + ctrl * uy)},{_num(y - ctrl * ux)} "
             f"{_num(x + a * ux)},{_num(y + a * uy)}")
        return (f'<path d="{d}" fill="none" stroke="{_colour(c)}" stroke-opacity="{_num(c[3])}" '
                f'stroke-width="{_num(2 * b)}" stroke-linecap="round"/>\n')
    if k == PATH:
        return _path_element(ps, i, fill)
    if k == FILL:
        geometry = ps.paths
        pts = geometry.points[geometry.starts[int(ps.param[i])]:geometry.starts[int(ps.param[i]) + 1]]
        corners = " ".join(f"{_num(x)},{_num(y)}" for x, y in pts[:, :2])
        return f'<polygon points="{corners}" {fill} fill-rule="evenodd"/>\n'

    if k == TEXTURE:
        return (f'<rect x="{_num(-a)}" y="{_num(-b)}" width="{_num(2 * a)}" height="{_num(2 * b)}" {turn} '
                f'{fill} mask="url(#brush{int(ps.param[i])})"/>\n')
    raise ValueError(k)


def _path_element(ps, i: int, fill: str) -> str:
    """A path stroke (spec 1.7) as one filled <path>: its outline at the varying width, with round caps.

    SVG strokes have one width, so the outline is drawn instead: the
    polyline's points offset by the radius either side, joined by arcs at the
    ends.  The colour is the stroke's first point's (SVG paths have one fill).
    """
    from strokefmt.render.path_strokes import RADIUS, X, Y
    geometry = ps.paths
    pts = geometry.points[geometry.starts[int(ps.param[i])]:geometry.starts[int(ps.param[i]) + 1]]
    xy, r = pts[:, [X, Y]], pts[:, RADIUS]
    tangent = np.gradient(xy, axis=0)
    tangent /= np.maximum(np.hypot(tangent[:, 0], tangent[:, 1]), 1e-12)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    left, right = xy + normal * r[:, None], xy - normal * r[:, None]
    line = " L".join(f"{_num(x)},{_num(y)}" for x, y in left)
    back = " L".join(f"{_num(x)},{_num(y)}" for x, y in right[::-1])
    d = (f"M{line} A{_num(r[-1])},{_num(r[-1])} 0 0 1 {_num(right[-1, 0])},{_num(right[-1, 1])} "
         f"L{back} A{_num(r[0])},{_num(r[0])} 0 0 1 {_num(left[0, 0])},{_num(left[0, 1])} Z")
    return f'<path d="{d}" {fill} fill-rule="nonzero"/>\n'


def _partition_image(header, painting, mask, width, height, brush) -> str:
    """The partition strokes of one layer, rasterized, as an embedded image."""
    from strokefmt.format.painting import Painting
    from strokefmt.render.compose import render
    sub = Painting(header, painting.strokes[mask])
    img = render(sub, width, height, brush=brush, background=(0, 0, 0, 0), blend="srgb")
    straight = np.where(img[..., 3:4] > 0, img[..., :3] / np.maximum(img[..., 3:4], 1e-12), 0)
    rgba = np.concatenate([straight, img[..., 3:4]], axis=2)
    return (f'<image width="{_num(header.width)}" height="{_num(header.height)}" preserveAspectRatio="none" '
            f'href="{png_data_uri(rgba)}"/>\n')


def xml_comment(text: str) -> str:
    """``text`` made safe inside an XML comment: no ``--``, no trailing ``-``, only characters XML allows."""
    text = _NOT_XML.sub("\ufffd", escape(text))
    while "--" in text:
        text = text.replace("--", "- -")
    return text + " " if text.endswith("-") else text
