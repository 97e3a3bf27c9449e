"""GIMP brushes (.gbr) and image hoses (.gih) as a brush library (strokes-brushes --gimp).

A .gbr file is a header (big-endian u32 header size, version, width, height,
bytes per pixel, magic ``GIMP``, spacing) and a name, then the pixels; a .gih
is a text header followed by several .gbr brushes.
"""

from __future__ import annotations

import os
import struct

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.methods.guo.brushes import Brush, Library


def read_gbr(data: bytes, source: str = "<gbr>", offset: int = 0):
    """One GIMP brush (.gbr, version 1 or 2) at ``offset``: (image, name, end offset).

    The image is (h, w) alpha for grey brushes (GIMP stores ink as 255; it
    becomes alpha) or (h, w, 4) straight RGBA for colour brushes.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction" (here from GIMP brushes instead of an example).
    """
    if len(data) - offset < 20:
        raise StrokeError("value", "truncated GIMP brush header", source)
    header_size, version, width, height, depth = struct.unpack(">5I", data[offset:offset + 20])
    if version == 2:
        if data[offset + 20:offset + 24] != b"GIMP":
            raise StrokeError("value", "not a GIMP brush (no GIMP magic)", source)
    elif version != 1:
        raise StrokeError("value", f"GIMP brush version {version} is not 1 or 2", source)
    if depth not in (1, 4) or not (0 < width <= 10000 and 0 < height <= 10000) or header_size < 20:
        raise StrokeError("value", f"GIMP brush of {width} x {height} x {depth} cannot be read", source)
    name_start = offset + (28 if version == 2 else 20)
    name = data[name_start:offset + header_size].rstrip(b"\0").decode("utf-8", "replace")
    start = offset + header_size
    end = start + width * height * depth
    if end > len(data):
        raise StrokeError("value", "truncated GIMP brush pixels", source)
    pixels = np.frombuffer(data[start:end], np.uint8).reshape(height, width, depth).astype(np.float32) / 255
    image = pixels[..., 0] if depth == 1 else pixels
    return image, name, end


def import_gimp(path: str) -> Library:
    """The brushes of a GIMP .gbr or .gih (image hose) file as a one-class library.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction" (here from GIMP brushes instead of an example).
    """
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise StrokeError("io", "no such file", path) from None
    brushes = []
    base = os.path.splitext(os.path.basename(path))[0]
    if path.lower().endswith(".gih"):
        first = data.find(b"\n")
        second = data.find(b"\n", first + 1)
        if first < 0 or second < 0:
            raise StrokeError("value", "not a GIMP image hose (no header lines)", path)
        try:
            cells = int(data[first + 1:second].split()[0])
        except (ValueError, IndexError):
            raise StrokeError("value", "not a GIMP image hose (no cell count)", path) from None
        offset = second + 1
        for i in range(cells):
            image, _, offset = read_gbr(data, path, offset)
            brushes.append(Brush(image, 0, (50.0, 0.0, 0.0), f"{base}-{i:03d}"))
    else:
        image, name, _ = read_gbr(data, path)
        brushes.append(Brush(image, 0, (50.0, 0.0, 0.0), base))
    return Library(brushes, [{"id": 0, "name": base, "lab": [50.0, 0.0, 0.0], "y": 0.5, "count": len(brushes)}])
