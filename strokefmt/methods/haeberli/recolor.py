"""Setting stroke attributes from an image under them (strokes-recolor).

Haeberli: "Another tool lets us use an RGB image to modify the color, size,
or direction of brush strokes in a stored painting."  The image is
stretched over the canvas; each stroke takes the values at its centre.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.errors import StrokeError
from strokefmt.imaging import spice
from strokefmt.imaging.directions import directions_at

CHANNELS = ("r", "g", "b", "a", "luminance")


class Recolorer:
    """Apply an image to strokes chunk by chunk.

    Parameters
    ----------
    header : Header
        Header of the strokes (canvas, colour space).
    image : (h, w, 3 or 4) float array in [0, 1], sRGB
    colour : bool
        Set r, g, b from the image (converted to the header's colour space).
    size_channel : str, optional
        Set size from this channel: ``size = lo + v (hi - lo)``.
    size_range : (lo, hi)
        Canvas units.
    direction : str, optional
        'gradient', 'hue' or 'normal' (the image as a normal map).
    alpha : bool
        Set a from the image's alpha channel.
    blur : float
        Blur (image pixels) before the gradient.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings"
    (modifying a stored painting from an image).
    """

    def __init__(self, header, image, *, colour=True, size_channel=None, size_range=(2.0, 8.0),
                 direction=None, alpha=False, blur=2.0):
        img = np.asarray(image, np.float32)
        if img.ndim != 3 or img.shape[2] not in (3, 4) or min(img.shape[:2]) < 1:
            raise StrokeError("usage", f"image of shape {img.shape} cannot recolour strokes")
        if size_channel is not None and size_channel not in CHANNELS:
            raise StrokeError("usage", f"size channel {size_channel!r}: use one of {', '.join(CHANNELS)}")
        if direction not in (None, "gradient", "hue", "normal"):
            raise StrokeError("usage", f"direction mode {direction!r}: use gradient, hue or normal")
        lo, hi = size_range
        if not (0 <= lo <= hi):
            raise StrokeError("usage", f"the size range must be 0 <= MIN <= MAX, not {lo},{hi}")
        self.header = header
        self.rgb = img[..., :3]
        self.alpha_channel = img[..., 3] if img.shape[2] == 4 else np.ones(img.shape[:2], np.float32)
        self.colour, self.size_channel, self.size_range = colour, size_channel, size_range
        self.direction, self.alpha, self.blur = direction, alpha, blur
        self.lum = spice.luminance(self.rgb)
        self.sx = img.shape[1] / header.width
        self.sy = img.shape[0] / header.height

    def _sample(self, channel, xs, ys):
        return ndimage.map_coordinates(channel, [ys - 0.5, xs - 0.5], order=1, mode="nearest")

    def __call__(self, records: np.ndarray) -> np.ndarray:
        out = records.copy()
        xs = records["x"].astype(np.float64) * self.sx
        ys = records["y"].astype(np.float64) * self.sy
        if self.colour:
            rgb = np.stack([self._sample(self.rgb[..., c], xs, ys) for c in range(3)], axis=1).clip(0, 1)
            rgb = _to_colourspace(rgb, self.header.colorspace)
            out["r"], out["g"], out["b"] = rgb.T
        if self.alpha:
            out["a"] = self._sample(self.alpha_channel, xs, ys).clip(0, 1)
        if self.size_channel is not None:
            channel = {"r": self.rgb[..., 0], "g": self.rgb[..., 1], "b": self.rgb[..., 2],
                       "a": self.alpha_channel, "luminance": self.lum}[self.size_channel]
            v = self._sample(channel, xs, ys).clip(0, 1)
            lo, hi = self.size_range
            out["size"] = lo + v * (hi - lo)
        if self.direction is not None:
            out["direction"] = directions_at(self.lum, xs, ys, self.direction, blur=self.blur,
                                             direction_image=self.rgb)
        return out


def _to_colourspace(rgb, colorspace):
    if colorspace == "linear-srgb":
        from strokefmt.format.colorspace import srgb_to_linear
        return srgb_to_linear(rgb)
    if colorspace == "lab":
        from strokefmt.imaging.lab import image_lab
        return image_lab(rgb[None])[0]
    return rgb


def background_from(header, image: np.ndarray, choice) -> tuple:
    """The background wash for ``header``: the mean colour of ``image`` (``choice == 'image'``) or the sRGB
    colour ``choice`` (r, g, b, a), in the header's colour space.

    Rotoscoping recolours a grid of thin strokes by every frame; with the
    frame's own mean under them, the gaps between strokes do not flash the
    wash's white.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings"
    (modifying a stored painting from an image).
    """
    from strokefmt.format.colorspace import convert_colours

    if choice == "image":
        rgb, a = image[..., :3].reshape(-1, 3).astype(np.float64).mean(axis=0), 1.0
    else:
        rgb, a = np.array(choice[:3], np.float64), float(choice[3])
    converted = convert_colours(rgb, "srgb", header.colorspace)[0]
    return tuple(float(v) for v in np.round(converted, 6)) + (a,)
