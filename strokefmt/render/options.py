"""What a render is asked for, as one typed value every renderer call takes."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from strokefmt.format.errors import StrokeError
from strokefmt.render.backends import NAMES as BACKEND_NAMES

BLENDS = ("linear", "srgb")
#: How a process video (strokes-render --laid-down) shares its time between the strokes, and how it eases
#: (strokefmt.render.process).
LAY_BY = ("area", "strokes", "layers")
EASES = ("linear", "in", "out", "in-out")


@dataclass(frozen=True)
class RenderOptions:
    """How strokes become pixels (``strokes-render --help`` tells each).

    Parameters
    ----------
    backend : str
        A name of strokefmt.render.backends (or 'auto').
    brush : str, optional
        Draw every stroke with this brush, whatever the file says.
    background : 4 floats, optional
        Replaces the header's background wash (r, g, b, a in sRGB).
    blend : {'linear', 'srgb'}
        Blend in linear light, or on sRGB-encoded values like paint programs.
    brush_folders : tuple of str
        Where texture brushes are looked for.
    ground : (h, w, 3 or 4) array, optional
        An image under the strokes, stretched over the canvas.
    medium : strokefmt.render.medium.Medium, optional
        The paint the strokes are made of (None: flat colour).
    """

    backend: str = "auto"
    brush: str | None = None
    background: tuple | None = None
    blend: str = "linear"
    brush_folders: tuple = ()
    ground: object = field(default=None, compare=False)
    medium: object = None

    def __post_init__(self):
        if self.backend not in BACKEND_NAMES:
            raise StrokeError("usage", f"backend {self.backend!r}: use one of {', '.join(BACKEND_NAMES)}")
        if self.blend not in BLENDS:
            raise StrokeError("usage", f"blend {self.blend!r}: use linear or srgb")
        object.__setattr__(self, "brush_folders", tuple(self.brush_folders))

    def with_(self, **changes) -> "RenderOptions":
        """A copy with ``changes``."""
        return replace(self, **changes)

    def same_as(self, other: "RenderOptions") -> bool:
        """Whether two frames render alike: equal fields and the very same ground image."""
        return self == other and self.ground is other.ground
