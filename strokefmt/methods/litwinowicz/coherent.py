"""Painted video with coherent strokes (after Litwinowicz 1997).

The first frame is painted by a painter the caller gives (video2strokes gives
Haeberli's sampler, strokefmt.methods.haeberli.sample, with the stroke geometry
it chose), and every stroke gets an ``id``.  For each later frame the optical flow from
the previous frame is measured (scikit-image's iterative Lucas-Kanade, or
TV-L1, on a copy scaled to ``flow_width``), and every stroke moves with the
flow at its centre; strokes that leave the frame are dropped.  The strokes
are then recoloured and turned from the new frame.  Where they have thinned
out (a grid cell of the spacing with no stroke: an uncovered area, or one
the flow pulled apart) new strokes are added, with new ids, shuffled into
the painting order so that they do not all lie on top; where they crowd
(a cell holding more than ``crowd`` strokes) the newest are removed.  A
stroke keeps its id, size and place in the order for as long as it lives,
so the painting does not flicker.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Iterator

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.prefetch import prefetched
from strokefmt.imaging import spice
from strokefmt.imaging.directions import directions_at, field_directions, gradient_field
from strokefmt.imaging.sampling import sample_bilinear, sample_rgb


@dataclass
class CoherentOptions:
    """Options of the painted video (video2strokes).

    Attributes
    ----------
    jitter, shape, direction, angle, saturation, seed
        How new strokes are placed, drawn, turned and coloured (as the first frame's painter does).
    flow : {'ilk', 'tvl1'}
    flow_width : int
        Width of the copy the optical flow is measured on.
    crowd : int
        Most strokes a grid cell keeps.

    References
    ----------
    Litwinowicz, "Processing Images and Video for an Impressionist Effect", SIGGRAPH 1997, sections 3-4.
    """

    jitter: float = 1.0
    shape: str = "rect"
    direction: str = "gradient"
    angle: float = 45.0
    saturation: float = 1.0
    seed: int = 0
    flow: str = "ilk"
    flow_width: int = 400
    crowd: int = 6


@dataclass
class Frame:
    """A video frame as the painter reads it.

    Attributes
    ----------
    img : (h, w, 3) float32 array in [0, 1]
    lum : (h, w) float32 array
        Its luminance.
    small : array
        The luminance at the flow's scale.
    spiced : array or None
        The colours strokes take (``img`` saturated); None for the first frame, which its own painter colours.
    field : tuple or None
        The direction field (strokefmt.imaging.directions.gradient_field) where strokes follow the edges.
    flow : (u, v) or None
        Where each pixel of the frame before went in this one, at the flow's scale.

    References
    ----------
    Litwinowicz, "Processing Images and Video for an Impressionist Effect", SIGGRAPH 1997, sections 3-4 (what
    each frame gives the strokes: colour, direction, and the flow that moves them).
    """

    img: np.ndarray
    lum: np.ndarray
    small: np.ndarray
    spiced: np.ndarray | None = None
    field: tuple | None = None
    flow: tuple | None = None


class CoherentPainter:
    """Paints frame after frame, carrying the strokes along the optical flow.

    Parameters
    ----------
    first_frame : callable
        ``first_frame(img)`` paints the first frame, (h, w, 3) floats in [0, 1].
    geometry : callable
        ``geometry(w, h)`` gives ``(spacing, size, blur)`` in pixels: the grid cells new strokes fill,
        their size, and the blur of the direction field.
    options : CoherentOptions

    References
    ----------
    Litwinowicz, "Processing Images and Video for an Impressionist Effect", SIGGRAPH 1997, sections 3-4.
    """

    def __init__(self, first_frame: Callable, geometry: Callable, options: CoherentOptions | None = None):
        options = CoherentOptions() if options is None else options
        if options.flow not in ("ilk", "tvl1"):
            raise StrokeError("usage", f"flow {options.flow!r}: use ilk or tvl1")
        self.o = options
        self.first_frame, self.geometry = first_frame, geometry
        self.rng = np.random.default_rng(options.seed)
        self.painting = None
        self.previous = None  # the previous frame's luminance at flow scale
        self.next_id = 0

    def paint(self, rgb: np.ndarray) -> Painting:
        """The painting of the next frame, (h, w, 3) floats in [0, 1]."""
        frame = self.analysed(np.asarray(rgb, np.float32)[..., :3], first=self.painting is None)
        if self.painting is not None:
            self._check_size(frame)
            frame.flow = _flow(self.previous, frame.small, self.o.flow)
        return self.paint_frame(frame)

    def paint_video(self, frames: Iterable[np.ndarray]) -> Iterator[Painting]:
        """The paintings of ``frames``, (h, w, 3) uint8 sRGB, in order: the same as :meth:`paint` of each
        frame in floats, with each frame's analysis and its flow from the frame before measured ahead, on
        threads of their own, while the strokes of the frames before it are moved and written."""
        def analysed():
            for index, rgb in enumerate(frames):
                yield self.analysed(rgb.astype(np.float32)[..., :3] / 255, first=index == 0)

        def with_flow(analysed_frames):
            before = None
            for frame in analysed_frames:
                if before is not None:
                    self._check_size(frame, before)
                    frame.flow = _flow(before.small, frame.small, self.o.flow)
                before = frame
                yield frame

        for frame in prefetched(with_flow(prefetched(analysed()))):
            yield self.paint_frame(frame)

    def analysed(self, img: np.ndarray, first: bool = False) -> Frame:
        """What painting a frame reads of it (all but the flow): a frame's analysis depends on it alone."""
        lum = spice.luminance(img)
        frame = Frame(img, lum, _scaled(lum, self.o.flow_width))
        if not first:
            frame.spiced = spice.saturate(img, self.o.saturation)
            if self.o.direction == "gradient":
                frame.field = gradient_field(lum, self.geometry(img.shape[1], img.shape[0])[2])
        return frame

    def paint_frame(self, frame: Frame) -> Painting:
        """The painting of the next frame, its flow from the frame before measured (but for the first)."""
        if self.painting is None:
            self.painting = self._first(frame.img)
        else:
            self._advance(frame)
        self.previous = frame.small
        return Painting(self.painting.header.copy(), self.painting.strokes.copy())

    def _check_size(self, frame: Frame, before: Frame | None = None) -> None:
        h, w = frame.lum.shape
        width, height = ((self.painting.header.width, self.painting.header.height) if before is None
                         else before.lum.shape[::-1])
        if (w, h) != (width, height):
            raise StrokeError("io", f"frame size changed from {width} x {height} to {w} x {h}")

    # -- the first frame

    def _first(self, img):
        p = self.first_frame(img)
        p = p.with_column("id", np.arange(len(p.strokes)))
        self.next_id = len(p.strokes)
        self.spacing, self.size, self.blur = self.geometry(img.shape[1], img.shape[0])
        return p

    # -- later frames

    def _advance(self, frame: Frame):
        s = self.painting.strokes
        header = self.painting.header
        h, w = frame.lum.shape
        u, v = frame.flow
        scale = w / frame.small.shape[1]
        fx, fy = s["x"] / scale, s["y"] / scale
        s["x"] = s["x"] + sample_bilinear(u, fx, fy) * scale
        s["y"] = s["y"] + sample_bilinear(v, fx, fy) * scale
        inside = (s["x"] >= 0) & (s["x"] < w) & (s["y"] >= 0) & (s["y"] < h)
        s = s[inside]
        # crowding: the newest strokes of an over-full cell go
        cells = _cells(s["x"], s["y"], self.spacing, w)
        order = np.lexsort([-s["id"].astype(np.int64), cells])  # by cell, oldest first
        rank = np.empty(len(s), np.int64)
        starts = np.r_[0, np.flatnonzero(np.diff(cells[order])) + 1]
        counts = np.diff(np.r_[starts, len(order)])
        rank[order] = np.arange(len(order)) - np.repeat(starts, counts)
        s = s[rank < self.o.crowd]
        # thinning: a stroke for every empty cell, at a jittered point in it
        occupied = np.zeros(_cell_count(w, h, self.spacing), bool)
        occupied[_cells(s["x"], s["y"], self.spacing, w)] = True
        empty = np.flatnonzero(~occupied)
        new = np.zeros(len(empty), s.dtype)
        if len(empty):
            columns = int(np.ceil(w / self.spacing))
            cx, cy = empty % columns, empty // columns
            jitter = self.o.jitter
            nx = (cx + 0.5 + jitter * (self.rng.random(len(empty)) - 0.5)) * self.spacing
            ny = (cy + 0.5 + jitter * (self.rng.random(len(empty)) - 0.5)) * self.spacing
            new["x"], new["y"] = np.minimum(nx, w - 1e-3), np.minimum(ny, h - 1e-3)
            new["a"] = 1.0
            new["size"] = self.size
            new["shape"] = header.brush_index(self.o.shape)
            new["id"] = self.next_id + np.arange(len(empty))
            self.next_id += len(empty)
        # new strokes go at random places in the order
        merged = np.concatenate([s, new])
        keys = np.concatenate([np.arange(len(s), dtype=np.float64), self.rng.random(len(new)) * max(len(s), 1)])
        merged = merged[np.argsort(keys, kind="stable")]
        # colour and direction from this frame
        colour = sample_rgb(frame.spiced, merged["x"], merged["y"])
        merged["r"], merged["g"], merged["b"] = colour.T
        if frame.field is not None:
            merged["direction"] = field_directions(frame.field, merged["x"], merged["y"], self.o.angle)
        else:
            merged["direction"] = directions_at(frame.lum, merged["x"], merged["y"], self.o.direction,
                                               angle=self.o.angle, blur=self.blur)
        self.painting = Painting(header, merged)


def _cells(x, y, spacing, w):
    # in float64: a float32 quotient rounds 82.999995 up to 83.0, which put a stroke in the cell below its own
    # and left its own cell empty, unfilled
    columns = int(np.ceil(w / spacing))
    rows_of, columns_of = (np.floor(np.asarray(v, np.float64) / spacing).astype(np.int64) for v in (y, x))
    return rows_of * columns + columns_of


def _cell_count(w, h, spacing):
    return int(np.ceil(w / spacing)) * int(np.ceil(h / spacing))


def _scaled(lum, width):
    h, w = lum.shape
    if w <= width:
        return lum.astype(np.float32)
    from strokefmt.imaging.gaussian import resize_down
    return resize_down(lum, (max(2, round(h * width / w)), width))


def _flow(before, after, method):
    """(u, v): where each pixel of ``before`` went in ``after``, in pixels of the flow scale."""
    if method == "ilk":
        from strokefmt.imaging.flow import optical_flow_ilk
        v, u = optical_flow_ilk(before, after, radius=7, warps=3)
    else:
        from skimage.registration import optical_flow_tvl1
        v, u = optical_flow_tvl1(before, after)
    return u.astype(np.float32), v.astype(np.float32)
