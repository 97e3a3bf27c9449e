"""The size of a render: pixels from a canvas, a paper size, a resolution; and the limit on them."""

from __future__ import annotations

from strokefmt.format.errors import StrokeError

#: Paper sizes in millimetres (ISO 216 and US), portrait.
PAPER = {"A0": (841, 1189), "A1": (594, 841), "A2": (420, 594), "A3": (297, 420), "A4": (210, 297),
         "A5": (148, 210), "letter": (215.9, 279.4), "legal": (215.9, 355.6), "tabloid": (279.4, 431.8)}


def paper_box(name: str, dpi: float):
    """The pixel box of a paper size at ``dpi`` (portrait)."""
    key = {k.lower(): k for k in PAPER}.get(name.lower())
    if key is None:
        raise StrokeError("usage", f"paper {name!r}: use one of {', '.join(PAPER)}")
    w_mm, h_mm = PAPER[key]
    return int(round(w_mm / 25.4 * dpi)), int(round(h_mm / 25.4 * dpi))


#: Canvas units per inch, for the physical units.
UNITS_PER_INCH = {"mm": 25.4, "cm": 2.54, "in": 1.0, "pt": 72.0}


def print_resolution(header, pixel_width: int, dpi: float, *, dpi_asked: bool) -> float | None:
    """Dots per inch to record in a render of ``pixel_width`` pixels, or None when nothing says.

    A physical canvas (mm, cm, in, pt) prints at its own size, so its
    resolution is the pixels over its width in inches, whatever size was
    asked for; otherwise the ``dpi`` the user gave (--dpi, --paper).
    """
    per_inch = UNITS_PER_INCH.get(header.units)
    if per_inch is not None:
        return pixel_width / (header.width / per_inch)
    return dpi if dpi_asked else None


def output_size(header, *, width=None, height=None, scale=None, dpi: float = 150.0, fit=None):
    """Pixel size of a render: the canvas's aspect at the requested size.

    With none of ``width``, ``height``, ``scale``, ``fit``: one pixel per
    canvas unit for ``px`` canvases, ``dpi`` for physical units, 1000 pixels
    on the long side for unitless ones.  ``fit`` = (w, h): as large as fits
    in that box turned to the canvas's orientation (a sheet of paper).
    """
    given = [v is not None for v in (width, height, scale, fit)]
    if sum(given) > 1:
        raise StrokeError("usage", "give at most one of a width, a height, a scale, a box to fit or a paper size")
    per_unit = {"px": 1.0, "mm": dpi / 25.4, "cm": dpi / 2.54, "in": dpi, "pt": dpi / 72.0}
    base = per_unit.get(header.units, 1000.0 / max(header.width, header.height))
    if fit is not None:
        bw, bh = fit
        if (header.width >= header.height) != (bw >= bh):
            bw, bh = bh, bw
        factor = min(bw / header.width, bh / header.height)
    elif width is not None:
        factor = width / header.width
    elif height is not None:
        factor = height / header.height
    else:
        factor = base * (scale if scale is not None else 1.0)
    w = max(1, int(round(header.width * factor)))
    h = max(1, int(round(header.height * factor)))
    return w, h


def check_pixels(w: int, h: int, limit: int) -> None:
    """Refuse a render of more than ``limit`` pixels (the tool's hint names its option)."""
    if w * h > limit:
        raise StrokeError("usage", f"{w} x {h} is {w * h} pixels, more than the limit of {limit}",
                          option="max-pixels")
