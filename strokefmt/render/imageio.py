"""Image files through OpenImageIO: reading brushes and photos, writing renders.

Writes go to a temporary file in the target's folder and are renamed when
complete.  The output format follows the file extension.
"""

from __future__ import annotations

import os
import sys
import tempfile

import numpy as np

from ..errors import StrokeError

#: Default sample type per extension, and the ones allowed.
FORMATS = {
    ".png": ("uint8", ("uint8", "uint16")),
    ".tif": ("uint8", ("uint8", "uint16", "float")),
    ".tiff": ("uint8", ("uint8", "uint16", "float")),
    ".exr": ("half", ("half", "float")),
    ".jpg": ("uint8", ("uint8",)),
    ".jpeg": ("uint8", ("uint8",)),
}
DEPTHS = {"8": "uint8", "16": "uint16", "half": "half", "float": "float"}


def image_size(path: str):
    """(width, height) of an image file, without reading its pixels."""
    import OpenImageIO as oiio

    if not os.path.exists(path):
        raise StrokeError("io", "no such file", path)
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
    spec = inp.spec()
    inp.close()
    if spec.width < 1 or spec.height < 1:
        raise StrokeError("io", "image is empty", path)
    return spec.width, spec.height


def _oiio_error(oiio) -> str:
    message = (oiio.geterror() or "unknown or damaged format").strip().splitlines()
    return message[0] if message else "unknown or damaged format"


def read_image(path: str) -> np.ndarray:
    """(h, w, channels) float32 in [0, 1] for integer files, as stored for float files."""
    import OpenImageIO as oiio

    if not os.path.exists(path):
        raise StrokeError("io", "no such file", path)
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
    try:
        spec = inp.spec()
        data = inp.read_image(0, 0, 0, spec.nchannels, "float")
    finally:
        inp.close()
    if data is None:
        raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
    data = np.asarray(data, np.float32)
    if data.ndim == 2:
        data = data[..., None]
    return data


def encode_pixels(premultiplied: np.ndarray, blend: str, sample: str) -> np.ndarray:
    """Pixels as written: straight alpha and sRGB-encoded for integer files;
    premultiplied linear light for float files (the EXR convention)."""
    from .colour import linear_to_srgb

    rgb, alpha = premultiplied[..., :3], premultiplied[..., 3:4]
    if sample in ("half", "float"):
        if blend == "srgb":
            # values were blended as sRGB: decode them for a linear float file
            from .colour import srgb_to_linear
            straight = np.where(alpha > 0, rgb / np.maximum(alpha, 1e-12), 0)
            return np.concatenate([srgb_to_linear(straight) * alpha, alpha], axis=-1)
        return premultiplied
    straight = np.where(alpha > 0, rgb / np.maximum(alpha, 1e-12), 0)
    if blend == "linear":
        straight = linear_to_srgb(straight)
    return np.concatenate([np.clip(straight, 0, 1), np.clip(alpha, 0, 1)], axis=-1)


def write_image(path: str, premultiplied: np.ndarray, *, blend: str = "linear", depth: str | None = None,
                alpha: bool = True) -> None:
    """Write a render to ``path`` (``'-'``: PNG on stdout), atomically."""
    import OpenImageIO as oiio

    ext = ".png" if path == "-" else os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise StrokeError("usage", f"cannot tell the image format from {path!r}: use one of "
                                   f"{', '.join(sorted(FORMATS))}")
    default, allowed = FORMATS[ext]
    sample = DEPTHS.get(depth, default) if depth else default
    if sample not in allowed:
        raise StrokeError("usage", f"{ext} files cannot hold {depth}-bit samples (use {', '.join(allowed)})")
    pixels = encode_pixels(premultiplied, blend, sample)
    if not alpha or ext in (".jpg", ".jpeg"):
        pixels = pixels[..., :3]
    if sample == "uint8":
        pixels = np.round(pixels * 255).astype(np.uint8)
    elif sample == "uint16":
        pixels = np.round(pixels * 65535).astype(np.uint16)
    else:
        pixels = pixels.astype(np.float32)
    h, w, c = pixels.shape
    folder = os.path.dirname(os.path.abspath(path)) if path != "-" else None
    fd, tmp = tempfile.mkstemp(suffix=ext, prefix=".strokes-render.", dir=folder)
    os.close(fd)
    try:
        spec = oiio.ImageSpec(w, h, c, sample)
        if sample in ("half", "float") and c == 4:
            spec.attribute("oiio:UnassociatedAlpha", 0)
        if ext in (".jpg", ".jpeg"):
            spec.attribute("Compression", "jpeg:92")
        out = oiio.ImageOutput.create(tmp)
        if out is None or not out.open(tmp, spec):
            raise StrokeError("io", f"cannot write image: {oiio.geterror()}", path)
        ok = out.write_image(pixels)
        out.close()
        if not ok:
            raise StrokeError("io", f"cannot write image: {oiio.geterror()}", path)
        if path == "-":
            with open(tmp, "rb") as f:
                data = f.read()
            sys.stdout.buffer.write(data)
            sys.stdout.buffer.flush()
        else:
            os.chmod(tmp, 0o644)
            os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
