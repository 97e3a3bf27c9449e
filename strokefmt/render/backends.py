"""The rasterizers of the stamp brushes, by name: one registry the renderer and strokes-render read.

A backend is what draws the runs of plain stamps (circle, ellipse, rect, line, points, polygon, curve); path
strokes, textures and shading go to the compiled kernels when the backend is ``compiled`` and to numpy
otherwise.  Adding a backend is one :class:`Backend` in :data:`REGISTRY`.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Callable

from strokefmt.format.errors import StrokeError


@dataclass(frozen=True)
class Backend:
    """A rasterizer of plain stamps.

    Parameters
    ----------
    name : str
        What ``--backend`` calls it.
    module : str
        The module holding ``draw(canvas, ps)``; importing it fails where the backend is missing.
    compiled : bool
        Whether the compiled kernels also draw textures and path strokes under it.
    margin : int
        Rows and columns drawn beyond a band's or tile's edge so a stamp crossing it is drawn as in one pass
        (skia's anti-aliasing depends on where a shape is clipped; the others give each pixel from its own
        distances and need none).
    medium : bool
        Whether it draws a paint medium (strokefmt/render/medium.py).
    function : str or None
        The module's ``function(canvas, ps)`` drawing a run of plain stamps; None: numpy draws them stamp by
        stamp (strokefmt/render/stamp_numpy.py).
    missing : str
        The error when it cannot be imported.
    """

    name: str
    module: str
    compiled: bool = False
    margin: int = 0
    medium: bool = False
    function: str | None = "draw"
    missing: str = ""

    def available(self) -> bool:
        try:
            importlib.import_module(self.module)
            return True
        except ImportError:
            return False

    def draw(self) -> Callable | None:
        """``draw(canvas, ps)`` compositing plain stamps in order; None: numpy draws them stamp by stamp."""
        module = importlib.import_module(self.module)
        return None if self.function is None else getattr(module, self.function)


REGISTRY = {b.name: b for b in (
    Backend("compiled", "strokefmt.render.stamp_compiled", compiled=True, medium=True,
            missing="the compiled backend was not built with this installation (strokefmt.kernels): reinstall "
                    "with a C compiler"),
    Backend("skia", "strokefmt.render.stamp_skia", margin=256,
            missing="the skia backend needs skia-python, which cannot be imported"),
    Backend("numpy", "strokefmt.render.stamp_numpy", medium=True, function=None),
)}
#: What 'auto' tries, in order.
AUTO_ORDER = ("compiled", "skia", "numpy")
#: What --backend accepts.
NAMES = ("auto", *REGISTRY)


def resolve(name: str, *, medium: bool = False) -> Backend:
    """The backend that draws for ``name`` ('auto': the first of AUTO_ORDER that imports, among those that draw
    a medium when ``medium``).

    Raises
    ------
    StrokeError
        'usage' for an unknown name, a backend that is not installed, or one that draws no medium.
    """
    if name == "auto":
        for candidate in AUTO_ORDER:
            backend = REGISTRY[candidate]
            if (backend.medium or not medium) and backend.available():
                return backend
        return REGISTRY["numpy"]
    backend = REGISTRY.get(name)
    if backend is None:
        raise StrokeError("usage", f"backend {name!r}: use one of {', '.join(NAMES)}")
    if not backend.available():
        raise StrokeError("usage", backend.missing or f"the {name} backend cannot be imported")
    if medium and not backend.medium:
        drawers = ", ".join(b.name for b in REGISTRY.values() if b.medium)
        raise StrokeError("usage", f"the {name} backend draws no paint medium: use {drawers}, or --medium none")
    return backend
