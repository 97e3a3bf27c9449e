"""The paint of a window as it is lit: the height field the medium laid down, the canvas weave under it, and
one light (strokefmt/render/medium.py tells the model).

The light is Lambert's to first order in the slope, over its value on flat paint: flat paint keeps its colour
exactly, the slopes (stroke edges, beads, bristle grooves, the weave) turn lighter or darker, and since the term
is linear in the height, opposite slopes cancel, so a print averaged down keeps the flat render's colours (the
full Lambert term darkens every slope, a groove as much as a ridge).  The gloss is a Blinn-Phong highlight less
its value on flat paint, so it too lives on slopes only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from strokefmt.render.media import OIL
from strokefmt.render.medium import WEAVE_PERIOD, Medium, _step

#: Light's elevation above the canvas (degrees) and the gloss's Blinn-Phong exponent.
ELEVATION = 40.0
SHININESS = 40.0


@dataclass
class PaintLayer:
    """The medium's state over a window of the render: ``height`` (h, w) float32 in pixels, drawn on by the
    kernels; ``origin`` the window's first column and row in the whole image; ``scale`` pixels per canvas unit;
    ``canvas_side`` the canvas's longer side in canvas units (the weave's period follows it)."""

    medium: Medium
    height: np.ndarray
    origin: tuple
    scale: float
    canvas_side: float
    woven: np.ndarray | None = field(default=None, repr=False)  # the weave's height, once made
    blend: str = "linear"  # the blending space the window's colours are in

    @classmethod
    def over(cls, medium: Medium, rows: int, cols: int, origin, scale: float, canvas_side: float,
             blend: str = "linear") -> "PaintLayer":
        """The layer of a window before the first stroke: bare canvas for oil, the paper's grain for the other
        media (render/paper.py), which they read."""
        if medium.kind == OIL:
            return cls(medium, np.zeros((rows, cols), np.float32), origin, scale, canvas_side, blend=blend)
        from strokefmt.render.paper import grain
        return cls(medium, grain(rows, cols, origin, canvas_side * scale), origin, scale, canvas_side, blend=blend)

    def paint(self, mark, u, v, inside, rgb, alpha, window: tuple):
        """A stroke's colours and alpha in the medium over its pixels ``alpha > 0``, the numpy twin of the kernels'
        medium_row: ``mark`` its (seed, length, width) in pixels, u and v its coordinates, ``inside`` the distance
        inside its outline in pixels (None: not known), ``window`` (y0, y1, x0, x1) of the layer it covers."""
        y0, y1, x0, x1 = window
        if self.medium.kind == OIL:
            from strokefmt.render.bristles import paint_window
            return paint_window(self.params, mark, u, v, rgb, alpha, self.height[y0:y1, x0:x1])
        from strokefmt.render.media import paint_window
        return paint_window(self.medium, self.params, mark, u, v, inside, rgb, alpha, self.height[y0:y1, x0:x1])

    def lay(self, region: np.ndarray, rgb, alpha) -> None:
        """Lay the stroke's pigment on ``region`` in place (render/media.py, lay)."""
        from strokefmt.render.media import lay
        lay(region, rgb, alpha, self.medium.space, float(self.params[13]), float(self.params[14]))

    @property
    def params(self) -> np.ndarray:
        return self.medium.kernel_params(self.canvas_side * self.scale)

    def threads(self) -> np.ndarray:
        """The canvas weave's height over the window (:func:`weave`), made once: a process video lights the same
        window every frame."""
        if self.woven is None:
            self.woven = weave(self)
        return self.woven

    def rows(self, first: int, end: int, col0: int = 0, col1: int | None = None) -> "PaintLayer":
        """The layer of this window's rows [first, end) (and columns [col0, col1)), its weave shared."""
        cols = slice(col0, col1)
        return PaintLayer(self.medium, self.height[first:end, cols], (self.origin[0] + col0, self.origin[1] + first),
                          self.scale, self.canvas_side, woven=self.threads()[first:end, cols], blend=self.blend)


def weave(layer: PaintLayer) -> np.ndarray:
    """The canvas weave's height (pixels) over the window: two sets of threads crossing over and under,
    faded out when its period falls under four pixels (it would only alias)."""
    rows, cols = layer.height.shape
    period = WEAVE_PERIOD * layer.canvas_side * layer.scale
    woven = layer.medium.weave if layer.medium.kind == OIL else 0.0  # (the other media lie on paper)
    amplitude = woven * period * 0.25 * float(_step(2.0, 4.0, period))
    if amplitude <= 0:
        return np.zeros((rows, cols), np.float32)
    x = (np.arange(cols) + layer.origin[0] + 0.5) * (2 * np.pi / period)
    y = (np.arange(rows) + layer.origin[1] + 0.5) * (2 * np.pi / period)
    warp, weft = np.sin(x)[None, :], np.sin(y)[:, None]
    # a thread rises where it passes over the other: the sign of the product alternates the crossings
    over_under = np.cos(x / 2)[None, :] * np.cos(y / 2)[:, None]
    return (amplitude * (np.abs(warp) * (over_under > 0) + np.abs(weft) * (over_under <= 0))).astype(np.float32)


def surface(layer: PaintLayer) -> np.ndarray:
    """The height that is lit: the paint, and the weave where the paint is thin (gone under a tenth of a
    stroke-width's thickness)."""
    thread = layer.threads()
    if not thread.any():
        return layer.height
    period = WEAVE_PERIOD * layer.canvas_side * layer.scale
    showing = np.clip(1.0 - layer.height / max(0.5 * period, 1e-6), 0.0, 1.0)
    return layer.height + thread * showing


def light_params(medium: Medium) -> np.ndarray:
    """The L_* row of csrc/kernels.h: the slope gain, the light's direction, the half vector, the gloss (made
    once for each: a process video lights its changed tiles one by one)."""
    return _light_row(float(medium.relief), float(medium.light), float(medium.gloss))


@lru_cache(maxsize=16)
def _light_row(relief: float, light: float, gloss: float) -> np.ndarray:
    az, el = np.radians(light), np.radians(ELEVATION)
    lx, ly, lz = np.cos(el) * np.cos(az), -np.cos(el) * np.sin(az), np.sin(el)
    half = np.array([lx, ly, lz + 1.0])
    hx, hy, hz = half / np.linalg.norm(half)
    row = np.array([relief, lx, ly, lz, hx, hy, hz, SHININESS, hz ** SHININESS, gloss], np.float64)
    row.flags.writeable = False
    return row


def finish(canvas: np.ndarray, layer: PaintLayer, *, compiled: bool = True) -> None:
    """Light the paint of ``canvas`` (h, w, 4 premultiplied, in place) by its height field.

    The slopes are central differences, one-sided at the window's edges (which a band places one row inside
    the image, or on the image's own edge), so bands give the pixels of a single pass.  ``compiled``: by the
    kernel (csrc/light.c) when it is built, else by :func:`light_numpy`, its twin.
    """
    m = layer.medium
    if m.space != "rgb":  # paint in pigment's values: back to colour (render/pigment.py), then lit
        from strokefmt.render.pigment import finish as in_colour
        in_colour(canvas, m.space, layer.blend)
    if m.kind != OIL or (m.relief <= 0 and not m.weave):
        return
    height = np.ascontiguousarray(surface(layer), np.float32)
    params = light_params(m)
    if compiled:
        try:
            from strokefmt.kernels import _native, canvas_buffer, threads_for
        except ImportError:
            compiled = False
    if compiled:
        h, w = canvas.shape[:2]
        _native.light(canvas_buffer(canvas), height, h, w, params, threads_for(h * w))
        return
    for row0 in range(0, canvas.shape[0], LIGHT_ROWS):  # a block of rows at a time: memory bounded by it
        light_numpy(canvas, height, params, row0, min(row0 + LIGHT_ROWS, canvas.shape[0]))


#: Rows the numpy light works on at once.
LIGHT_ROWS = 256


def light_numpy(canvas: np.ndarray, height: np.ndarray, q: np.ndarray, row0: int, row1: int) -> None:
    """csrc/light.c for the rows [row0, row1) of ``canvas``, in place."""
    relief, lx, ly, lz, hx, hy, hz, shininess, flat_shine, gloss_k = (float(v) for v in q)
    h = height.shape[0]
    rows = np.arange(row0, row1)
    hr = height[rows].astype(np.float64)
    hu = height[np.maximum(rows - 1, 0)].astype(np.float64)
    hd = height[np.minimum(rows + 1, h - 1)].astype(np.float64)
    padded = np.pad(hr, ((0, 0), (1, 1)), mode="edge")
    gx = (padded[:, 2:] - padded[:, :-2]) * 0.5 * relief
    gy = (hd - hu) * 0.5 * relief
    light = np.clip(1.0 + (-gx * lx - gy * ly) / lz, 0.0, 2.0)
    norm = np.sqrt(gx * gx + gy * gy + 1.0)
    facing = np.clip((-gx * hx - gy * hy + hz) / norm, 0.0, 1.0)
    shine = np.maximum(facing ** shininess - flat_shine, 0.0)
    block = canvas[row0:row1]
    gloss = gloss_k * shine * block[..., 3]
    block[..., :3] = (block[..., :3] * light[..., None] + gloss[..., None]).astype(np.float32)
