"""The marks strokes-relax --brush paints with: a brush-table entry and its image, and shapes as marks of it.

A flat shape (a rect or an ellipse of strokes-relax) becomes a stamp of the
brush image over a box of the same centre, direction and aspect, grown so the
brush's mean coverage covers what the shape covered; the marks, relaxed
(strokefmt.methods.haeberli.relax_textured), become a painting again, every
stroke a stamp of the brush (format 1.0, with thinness).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from strokefmt.render.textures import bilinear_planes, brush_uv, pad_planes, unpremultiply


@dataclass
class Marks:
    """Textured strokes in working pixels: centres, length, width (<= length), direction (radians,
    counter-clockwise as displayed), alpha and sRGB colour; the brush's alpha image and tint, premultiplied by
    that alpha as strokefmt.render.textures.read_brush gives it (None: the stroke's colour alone).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 8 (a stroke laid with a scanned brush image).
    """

    cx: np.ndarray
    cy: np.ndarray
    length: np.ndarray
    width: np.ndarray
    theta: np.ndarray
    alpha: np.ndarray
    colour: np.ndarray
    brush: np.ndarray
    tint: np.ndarray | None

    def box(self, i: int, h: int, w: int):
        """Stroke ``i``'s pixel box (x0, y0, x1, y1), clipped to the canvas (empty, and on its edge, when off it)."""
        r = 0.5 * np.hypot(self.length[i], self.width[i]) + 1.0
        x0, y0 = min(max(int(np.floor(self.cx[i] - r)), 0), w), min(max(int(np.floor(self.cy[i] - r)), 0), h)
        x1, y1 = max(min(int(np.ceil(self.cx[i] + r)), w), x0), max(min(int(np.ceil(self.cy[i] + r)), h), y0)
        return x0, y0, x1, y1

    def coverage(self, i: int, box):
        """(coverage (rows, cols), tint (rows, cols, 3) or None) of stroke ``i`` over ``box``, sampled as
        strokefmt.render.textures.Textures.coverage samples a brush image."""
        from strokefmt.kernels import _native

        x0, y0, x1, y1 = box
        planes = self.planes
        sampled = np.empty((y1 - y0, x1 - x0, planes.shape[2]))
        _native.texture_coverage(planes, *planes.shape, float(self.cx[i]), float(self.cy[i]), np.cos(self.theta[i]),
                                 -np.sin(self.theta[i]), float(self.length[i]), float(self.width[i]), *box, sampled)
        return self._split(sampled)

    def coverage_numpy(self, i: int, box):
        """:meth:`coverage` in numpy (strokefmt.render.textures.bilinear_planes), the reference of the compiled one."""
        u, v = brush_uv(box, self.cx[i], self.cy[i], np.cos(self.theta[i]), -np.sin(self.theta[i]), self.length[i],
                        self.width[i], self.brush.shape)
        return self._split(bilinear_planes(self.planes, u, v))

    def _split(self, sampled):
        """(coverage, tint or None) of the planes sampled: the tint unpremultiplied, as the renderer's."""
        cov = sampled[..., 0].astype(np.float32).astype(np.float64)
        if self.tint is None:
            return cov, None
        return cov, np.ascontiguousarray(unpremultiply(sampled[..., self.tint_planes], sampled[..., 0]))

    @cached_property
    def planes(self) -> np.ndarray:
        """The brush's alpha and its distinct (premultiplied) tint planes in float32 (the renderer's samples), padded
        for strokefmt.render.textures.bilinear_planes; :attr:`tint_planes` tells which plane each channel is."""
        planes = [self.brush] + [self.tint[..., c] for c in self._distinct_tints()[0]]
        return np.ascontiguousarray(pad_planes(np.dstack(planes)), np.float32)

    @cached_property
    def tint_planes(self) -> list:
        """The plane of :attr:`planes` each tint channel is (a grey tint is one plane for the three)."""
        return self._distinct_tints()[1]

    def _distinct_tints(self):
        """(the tint channels unlike any before them, the plane of each channel)."""
        if self.tint is None:
            return [], []
        firsts = [next(k for k in range(c + 1) if np.array_equal(self.tint[..., k], self.tint[..., c])) for c in range(3)]
        distinct = sorted(set(firsts))
        return distinct, [1 + distinct.index(k) for k in firsts]


def brush_image(entry, folders=()):
    """(alpha, tint or None) of the brush-table ``entry`` (a ``texture:NAME`` Brush), read as strokes-render reads
    it for a painting blended on sRGB values (strokefmt.render.textures).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 8 (a scanned brush stroke).
    """
    from strokefmt.format.schema import Header, default_columns
    from strokefmt.render.geometry import brush_kinds
    from strokefmt.render.textures import Textures

    kinds = brush_kinds(Header(columns=default_columns([]), brushes=[entry]))
    image = Textures(kinds, folders=folders, blend="srgb").images[entry.name[len("texture:"):]]
    if image.ndim == 2:
        return image.astype(np.float64), None
    return image[..., 3].astype(np.float64), image[..., :3].astype(np.float64)


def marks_of(painting, work_w: int, work_h: int, brush, tint, fill: float = 1.0) -> Marks:
    """The stamps of ``painting`` (rect or ellipse boxes) as marks of the brush image over boxes of the same
    shape and centre, grown so the brush's mean coverage covers what the shape covered (``fill``: the shape's
    share of its box; 1 for a rectangle).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 8 (the stroke's shape given by its brush image).
    """
    from strokefmt.render.geometry import brush_kinds, to_pixels

    h, s = painting.header, painting.strokes
    colour = np.column_stack([s["r"], s["g"], s["b"], s["a"]]).astype(np.float64)
    ps = to_pixels(s, work_w / h.width, work_h / h.height, colour, brush_kinds(h))
    grow = np.sqrt(fill / max(float(brush.mean()), 1e-3))
    return Marks(cx=ps.cx.copy(), cy=ps.cy.copy(), length=ps.length * grow, width=np.minimum(ps.width, ps.length) * grow,
                 theta=np.arctan2(-ps.uy, ps.ux), alpha=colour[:, 3].copy(), colour=colour[:, :3].copy(), brush=brush,
                 tint=tint)


def painting_of_marks(like, marks: Marks, entry, work_w: int, work_h: int):
    """The painting of ``marks`` (working pixels) on ``like``'s canvas, background and meta, every stroke a stamp
    of the brush ``entry``.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    "The Painting" (a painting is an ordered list of strokes).
    """
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Header, default_columns
    from strokefmt.format.values import thinness_for

    sx, sy = work_w / like.header.width, work_h / like.header.height
    header = Header(columns=default_columns(["thinness"]), width=like.header.width, height=like.header.height,
                    brushes=[entry])
    header.background = like.header.background
    header.meta = dict(like.header.meta)
    s = np.zeros(len(marks.cx), header.dtype)
    s["x"], s["y"] = marks.cx / sx, marks.cy / sy
    s["size"] = marks.length / np.sqrt(sx * sy)
    s["thinness"] = thinness_for(marks.width / np.maximum(marks.length, 1e-9))
    s["direction"] = np.degrees(marks.theta) % 360.0
    s["a"] = marks.alpha
    s["r"], s["g"], s["b"] = marks.colour.T
    return Painting(header, s)


#: The shapes whose boxes a brush image can be laid over, and the share of its box each covers.
BOX_FILL = {"rect": 1.0, "ellipse": np.pi / 4, "circle": np.pi / 4}
#: strokes-relax's shapes drawn as one of those boxes (strokefmt.methods.haeberli.relax_shapes.SHAPES).
BOXED_SHAPES = ("rectangle", "rotated-rectangle", "ellipse", "rotated-ellipse", "circle")


def refuse_unboxed(names) -> None:
    """Refuse shapes (or brushes) ``names`` a brush image cannot be laid over: any but :data:`BOXED_SHAPES`.

    Raises
    ------
    StrokeError
        'usage', naming the option --brush and the shapes.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 8 (a brush image is laid over a stroke's box).
    """
    from strokefmt.format.errors import StrokeError

    unboxed = sorted(set(names) - set(BOXED_SHAPES) - set(BOX_FILL))
    if unboxed:
        raise StrokeError("usage", f"a brush image is laid over a box: {', '.join(unboxed)} has none (use "
                                   f"{', '.join(BOXED_SHAPES)})", option="brush")


def brush_entry(name: str | None, ink: str | None, given: set, relaxing_a_painting: bool):
    """The brush-table entry strokes-relax --brush NAME --ink HOW paints with, checked (None without NAME;
    ``given``: the other options of the brush set on the command line).

    Raises
    ------
    StrokeError
        'usage', naming the option: --brushes or --ink without --brush, --brush with a painting to relax, an
        ink not in strokefmt.render.textures.INKS, a name that is not a file name.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 8 (a brush's image).
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.schema import Brush
    from strokefmt.render.textures import INKS

    if name is None:
        for option in sorted(given):
            flag = "brushes" if option == "brush_folders" else option
            raise StrokeError("usage", f"--{flag} reads the image of --brush: give --brush NAME too", option=flag)
        return None
    if relaxing_a_painting:
        raise StrokeError("usage", "relaxes the grown shapes with a brush image, not an IN painting (its strokes "
                                   "keep their brushes)", option="brush")
    if ink is not None and ink not in INKS:
        raise StrokeError("usage", f"{ink!r} is not one of {', '.join(INKS)}", option="ink")
    name = name[len("texture:"):] if name.startswith("texture:") else name
    if not name or "/" in name or "\\" in name or name in (".", ".."):
        raise StrokeError("usage", f"{name!r} is not a brush name (NAME.png in a --brushes folder)", option="brush")
    return Brush(f"texture:{name}", {"path": f"{name}.png", **({} if ink is None else {"ink": ink})})
