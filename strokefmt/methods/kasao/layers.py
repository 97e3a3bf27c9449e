"""Paintings of several layers of the Algorithmic Painter's strokes (the Renoir and Dufy styles): one header
with the painter's columns, ``layer`` and ``vertex``, the strokes of each layer in order, and colours in
L*a*b* as the painter keeps them."""

from __future__ import annotations

import numpy as np

from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.methods.kasao.painter import EXTRA


def layered_header(analysis: Painting, brushes=("legacy", "ellipse", "circle")) -> Header:
    """A header like ``analysis``'s (canvas, L*a*b*, background) with its columns, ``layer`` and ``vertex``.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.
    """
    src = analysis.header
    header = Header(columns=default_columns((*EXTRA, "layer", "vertex")), width=src.width, height=src.height,
                    colorspace=src.colorspace, background=src.background)
    for name in brushes:
        header.brush_index(name, add=True)
    header.validate()
    return header


def as_layer(header: Header, strokes: np.ndarray, layer: int, brush: str | None = None) -> np.ndarray:
    """``strokes`` (any of the painter's columns) in ``header``'s record type, in ``layer``, drawn with
    ``brush`` (None: as they are, by name).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.
    """
    out = np.zeros(len(strokes), header.dtype)
    for name in strokes.dtype.names:
        if name in header.names and name != "shape":
            out[name] = strokes[name]
    out["shape"] = header.brush_index(brush) if brush else strokes["shape"]
    out["layer"] = layer
    return out


def lighter(strokes: np.ndarray, amount) -> np.ndarray:
    """The strokes with L* raised by ``amount`` (one, or one a stroke) of the way to white, times L* / 100:
    light colours stay
    light, mid-tones lighten most, and dark ones barely move (dark stays dark).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 4.4.2 ("a color is
    faded into white") and 4.4.3 ("painted with light colors").
    """
    out = strokes.copy()
    L = out["r"].astype(np.float64)
    out["r"] = L + amount * (100.0 - L) * (L / 100.0)
    return out


def deeper(colour_lab: np.ndarray, amount: float = 0.55) -> np.ndarray:
    """Deep versions of L*a*b* colours (n, 3): L* lowered by ``amount`` of itself, the chroma kept.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("the center lines
    of segments are drawn with deep colors").
    """
    out = np.array(colour_lab, np.float64, copy=True)
    out[:, 0] *= 1.0 - amount
    return out


def painting(header: Header, layers: list) -> Painting:
    """The painting of ``layers`` (record arrays of ``header``), painted in their order.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.
    """
    return Painting(header, np.concatenate(layers) if layers else np.zeros(0, header.dtype))
