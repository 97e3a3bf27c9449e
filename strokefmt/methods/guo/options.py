"""The example-based painter's options (img2strokes --method guo), apart from its numpy work so that a tool can
build them without loading it."""

from __future__ import annotations

from dataclasses import dataclass

from strokefmt.format.errors import StrokeError


@dataclass
class Layer:
    """One layer's own settings; None takes the painting's (ExampleOptions).

    ``field``: 'auto' (key curves if given, else the example's synthesized
    field if given, else the photo's edges), 'curves', 'example' or 'edges'.
    ``brushes``: a glob on brush names ('c4-*', '*-v1') choosing the layer's
    brushes among the library's.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush painting".
    """

    spacing: float | None = None
    size: float | None = None
    jitter: float | None = None
    colour_noise: float | None = None
    angle_noise: float | None = None
    field: str = "auto"
    brushes: str = "*"

    KEYS = {"spacing": float, "size": float, "jitter": float, "colour": float, "angle": float, "field": str,
            "brushes": str}

    @classmethod
    def parse(cls, text: str) -> "Layer":
        """A layer from ``key=value,key=value`` (keys: spacing size jitter colour angle field brushes)."""
        layer = cls()
        for item in filter(None, (t.strip() for t in text.split(","))):
            key, _, value = item.partition("=")
            if key not in cls.KEYS or not value:
                raise StrokeError("usage", f"layer {text!r}: {item!r} is not KEY=VALUE with KEY one of "
                                           f"{', '.join(cls.KEYS)}")
            try:
                v = cls.KEYS[key](value)
            except ValueError:
                raise StrokeError("usage", f"layer {text!r}: {key} must be a number, not {value!r}") from None
            if key == "field" and v not in ("auto", "curves", "example", "edges"):
                raise StrokeError("usage", f"layer {text!r}: field is auto, curves, example or edges")
            name = {"colour": "colour_noise", "angle": "angle_noise"}.get(key, key)
            setattr(layer, name, v)
        return layer


@dataclass
class ExampleOptions:
    """Options of the example-based painter: layers, their seeds, brushes, noise and the ground.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush painting".
    """
    layers: int = 3
    layer_settings: tuple = ()  # Layer settings, one a layer; when given they decide the number of layers
    spacing: float | None = None  # the first layer's seed spacing, photo pixels [default: diagonal / 70]
    size: float = 3.0  # brush length as a multiple of the spacing
    jitter: float = 0.8
    colour_noise: float = 0.05
    size_noise: float = 0.2
    angle_noise: float = 6.0
    cell: int = 16
    sample_cells: int = 10
    seed: int = 0
