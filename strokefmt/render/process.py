"""A painting laid down stroke by stroke: the frames of a process video (``strokes-render --laid-down``).

The strokes go down in the painter's order the still render uses (layer by layer; in a layer its partition, then
its stamps in file order), each frame adding its strokes to the canvas of the frame before, so a video costs about
one still render and its encoding; the last frame is the still render's pixels.  A layer's partition (the cone,
legacy and curved brushes give every pixel to the nearest of its strokes) depends on all its strokes at once:
it is drawn whole when it begins, and each frame shows the cells of its strokes that are down, as a mosaic is
laid tile by tile.  A medium's paint is lit afresh for every frame, where it changed: the frame is kept as tiles of
TILE pixels, and only those the frame's strokes reach (and their neighbours' edge pixels, whose slopes they change)
are lit and encoded again.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.render.options import EASES, LAY_BY

#: Easing of the laying down over time (options.EASES names them): progress p in 0..1 to the share of the work
#: done.  The strokes share the time (options.LAY_BY) in proportion to the canvas each reaches (a painter's brush
#: lays paint at an even rate), as the same count a frame, or as the same time for each layer.
EASE_CURVES = {
    "linear": lambda p: p,
    "in": lambda p: p * p,
    "out": lambda p: 1 - (1 - p) ** 2,
    "in-out": lambda p: p * p * (3 - 2 * p),
}


class _PartitionReveal:
    """A partition going down: drawn whole once over a copy of the canvas, then shown cell by cell, a stroke's
    cell (the pixels it owns) once the stroke is down, over the canvas as it was before the partition."""

    def __init__(self, canvas: np.ndarray, ps):
        from strokefmt.render.partition import draw_partition

        self.finished = canvas.copy()
        owner = draw_partition(self.finished, ps).ravel()
        self.pixels = np.argsort(owner, kind="stable")  # the pixels, cell by cell
        self.starts = np.searchsorted(owner[self.pixels], np.arange(len(ps) + 1))

    def reveal(self, canvas: np.ndarray, first: int, end: int) -> np.ndarray:
        """Show the cells of the partition's strokes ``first`` to ``end`` (exclusive); returns the pixels changed
        (flat indices)."""
        pixels = self.pixels[self.starts[first]:self.starts[end]]
        canvas.reshape(-1, 4)[pixels] = self.finished.reshape(-1, 4)[pixels]
        return pixels


class LaidDown:
    """One whole frame of ``painting`` at ``width`` x ``height``, painted up to a count of strokes at a time.

    ``advance(count)`` draws the strokes of the painter's order up to ``count`` (never fewer than are down);
    ``frame()`` is the canvas as it is, premultiplied RGBA in the blending space (with a medium: a lit copy; without:
    the canvas itself, valid until the next ``advance``).
    """

    def __init__(self, painting, width: int, height: int, options):
        from strokefmt.render.compose import layer_runs, paint_layer, prepare_scene, washed_canvas

        self.scene = scene = prepare_scene(painting, width, height, options)
        self.canvas = washed_canvas(scene.header, width, height, options, scene.ground)
        self.paint = paint_layer(options.medium, scene.header, height, width, (0, 0), width, options.blend)
        self.runs = []  # (first place in the order, indices, a partition or not)
        self.layer_of = []  # each run's layer, counted from 0
        place = 0
        for number, (partition, stamps) in enumerate(layer_runs(scene.ps, scene.strokes, height, width)):
            for indices, is_partition in ((partition, True), (stamps, False)):
                if len(indices):
                    self.runs.append((place, indices, is_partition))
                    self.layer_of.append(number)
                    place += len(indices)
        self.total = place
        self.drawn = 0
        self.dirty = np.ones((-(-height // TILE), -(-width // TILE)), np.bool_)  # tiles changed since the last rgb8
        self.rgb = None
        self.revealing = None  # the partition that is going down

    def weights(self, lay_by: str) -> np.ndarray:
        """Each stroke's share of the time, in the order they go down (:data:`LAY_BY`)."""
        if lay_by == "strokes":
            return np.ones(self.total)
        if lay_by == "layers":
            out = np.empty(self.total)
            layers = np.repeat(self.layer_of, [len(i) for _, i, _ in self.runs])
            counts = np.bincount(layers)
            out[:] = 1.0 / counts[layers]
            return out
        if lay_by != "area":
            raise StrokeError("usage", f"lay down by {lay_by!r}: use one of {', '.join(LAY_BY)}")
        from strokefmt.render.geometry import pixel_boxes
        h, w = self.canvas.shape[:2]
        x0, x1, y0, y1 = pixel_boxes(self.scene.ps, h, w)
        area = ((x1 - x0) * (y1 - y0)).astype(np.float64)
        out = []
        for _, indices, is_partition in self.runs:  # a partition's cells share the canvas between them
            out.append(np.full(len(indices), h * w / len(indices)) if is_partition else area[indices])
        weights = np.concatenate(out) if out else np.zeros(0)
        return np.maximum(weights, 1.0)

    def advance(self, count: int) -> None:
        """Draw the strokes of the order up to ``count``."""
        from strokefmt.render.compose import draw_run

        count = min(count, self.total)
        scene, empty = self.scene, np.zeros(0, np.int64)
        for place, indices, is_partition in self.runs:
            end = place + len(indices)
            if end <= self.drawn or place >= count:
                continue
            if not is_partition:
                new = indices[max(self.drawn - place, 0):count - place]
                self._touch(new)
                draw_run(self.canvas, scene.ps, empty, new, scene.backend, scene.textures, self.paint)
                continue
            if self.drawn <= place and count >= end:
                self.dirty[:] = True
                draw_run(self.canvas, scene.ps, indices, empty, scene.backend, scene.textures)
                continue
            if self.drawn <= place:
                self.revealing = _PartitionReveal(self.canvas, scene.ps.select(indices))
            pixels = self.revealing.reveal(self.canvas, max(self.drawn - place, 0), min(count, end) - place)
            self._touch_pixels(pixels)
            if count >= end:
                self.revealing = None
        self.drawn = max(self.drawn, count)

    def _touch(self, strokes: np.ndarray) -> None:
        """Mark the tiles the stamps ``strokes`` can reach (their extent bounds every medium's mark too, as the
        band renders rely on), and with a medium the pixels beside them, whose slopes they change."""
        from strokefmt.render.geometry import extent
        ps = self.scene.ps
        reach = extent(ps.select(strokes)) + (1 if self.paint is not None else 0)
        rows, cols = self.dirty.shape
        top = np.clip(np.floor(ps.cy[strokes] - reach) // TILE, 0, rows).astype(np.int64)
        bottom = np.clip(-(-np.ceil(ps.cy[strokes] + reach) // TILE), 0, rows).astype(np.int64)
        left = np.clip(np.floor(ps.cx[strokes] - reach) // TILE, 0, cols).astype(np.int64)
        right = np.clip(-(-np.ceil(ps.cx[strokes] + reach) // TILE), 0, cols).astype(np.int64)
        change = np.zeros((rows + 1, cols + 1), np.int64)  # each box's corners, summed over both axes below
        np.add.at(change, (top, left), 1)
        np.add.at(change, (top, right), -1)
        np.add.at(change, (bottom, left), -1)
        np.add.at(change, (bottom, right), 1)
        self.dirty |= np.cumsum(np.cumsum(change, axis=0), axis=1)[:rows, :cols] > 0

    def _touch_pixels(self, pixels: np.ndarray) -> None:
        """Mark the tiles of the flat ``pixels`` indices, and with a medium those of the pixels beside them."""
        w = self.canvas.shape[1]
        y, x = pixels // w, pixels % w
        tiles = np.zeros(self.dirty.shape, np.bool_)
        tiles[y // TILE, x // TILE] = True
        if self.paint is not None:  # a changed pixel on a tile's edge changes the slope of the next tile's
            tiles = _with_neighbours(tiles)
        self.dirty |= tiles

    def rgb8(self, blend: str) -> np.ndarray:
        """The painting as it stands as a video frame (strokefmt.render.video.frame_rgb8 of :meth:`frame`): only
        the tiles changed since the last call are lit and encoded again.  The array is kept and updated."""
        from strokefmt.render.video import frame_rgb8

        if self.rgb is None:
            self.rgb = np.empty(self.canvas.shape[:2] + (3,), np.uint8)
        h, w = self.canvas.shape[:2]
        for band, row in enumerate(self.dirty):
            y0, y1 = band * TILE, min(h, band * TILE + TILE)
            for first, end in _runs(np.flatnonzero(row), gap=LIGHT_GAP):
                x0, x1 = first * TILE, min(w, end * TILE)
                pixels = self.canvas[y0:y1, x0:x1] if self.paint is None else self._lit(y0, y1, x0, x1)
                self.rgb[y0:y1, x0:x1] = frame_rgb8(pixels, blend)
        self.dirty[:] = False
        return self.rgb

    def _lit(self, first: int, end: int, col0: int = 0, col1: int | None = None) -> np.ndarray:
        """The rows [first, end) and columns [col0, col1) of the canvas lit, with a pixel of the height field
        beyond each side: the slopes there are the whole frame's."""
        from strokefmt.render.impasto import finish
        h, w = self.canvas.shape[:2]
        col1 = w if col1 is None else col1
        lo, hi, left, right = max(first - 1, 0), min(end + 1, h), max(col0 - 1, 0), min(col1 + 1, w)
        lit = self.canvas[lo:hi, left:right].copy()
        finish(lit, self.paint.rows(lo, hi, left, right))
        return lit[first - lo:end - lo, col0 - left:col1 - left]

    def frame(self) -> np.ndarray:
        """The painting as it stands (see the class)."""
        return self.canvas if self.paint is None else self._lit(0, len(self.canvas))

    def frames(self, counts, blend: str, rgb8: bool):
        """The frame after each count of strokes in ``counts`` is down: 8-bit video frames (:meth:`rgb8`, each its
        own array) or premultiplied ones (:meth:`frame`)."""
        for count in counts:
            self.advance(int(count))
            yield self.rgb8(blend).copy() if rgb8 else self.frame()


#: The side (pixels) of the tiles a process video's frame is kept as, and the tiles between two runs of changed
#: ones in a row of tiles that are lit and encoded again with them rather than apart (a call costs more than a
#: tile of it).
TILE, LIGHT_GAP = 32, 2


def _with_neighbours(tiles: np.ndarray) -> np.ndarray:
    """``tiles`` (bool) and their eight neighbours."""
    from scipy import ndimage
    return ndimage.binary_dilation(tiles, np.ones((3, 3), bool))


def _runs(rows: np.ndarray, gap: int = 0):
    """The runs of the sorted ``rows`` (values at most ``gap`` apart joined), as (first, end) pairs."""
    if not len(rows):
        return []
    breaks = np.flatnonzero(np.diff(rows) > gap + 1)
    firsts = np.r_[rows[0], rows[breaks + 1]]
    ends = np.r_[rows[breaks] + 1, rows[-1] + 1]
    return list(zip(firsts.tolist(), ends.tolist()))


def stroke_counts(weights: np.ndarray, frames: int, ease: str = "linear") -> np.ndarray:
    """How many strokes each of ``frames`` frames shows, laying down strokes of these ``weights`` (their shares of
    the time) as ``ease`` says: a stroke is down once the time has reached its middle; the last frame shows all.

    Returns
    -------
    numpy.ndarray
        ``frames`` counts, never falling, the last ``len(weights)``.
    """
    if ease not in EASES:
        raise StrokeError("usage", f"ease {ease!r}: use one of {', '.join(EASES)}")
    if frames < 1:
        raise StrokeError("usage", "a process video needs one frame at least")
    done = np.cumsum(weights, dtype=np.float64)
    total = done[-1] if len(done) else 0.0
    middles = done - 0.5 * np.asarray(weights, np.float64)
    progress = np.array([EASE_CURVES[ease](float(i + 1) / frames) for i in range(frames)])
    counts = np.searchsorted(middles, progress * total, side="right")
    counts[-1] = len(weights)
    return np.maximum.accumulate(counts)


def laid_down_chunk(data, width: int, height: int, options, counts, blend: str, rgb8: bool) -> list:
    """A farm task: the frames of one stretch of a process video, the painting as stroke-file bytes; the
    strokes before the stretch go down at once.  ``rgb8``: frames as a video takes them, else premultiplied."""
    from strokefmt.format.painting import Painting
    from strokefmt.format.stream import decode

    painter = LaidDown(Painting(*decode(data)), width, height, options)
    return [frame if rgb8 else frame.copy() for frame in painter.frames(counts, blend, rgb8)]
