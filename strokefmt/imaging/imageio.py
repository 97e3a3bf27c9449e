"""Image files through OpenImageIO: reading brushes and photos, writing renders.

Writes go to a temporary file in the target's folder and are renamed when
complete.  The output format follows the file extension.
"""

from __future__ import annotations

import os
import sys

import numpy as np

from strokefmt.format.atomic import CommitOnSuccess, publish, resolve_target, room_to_write, temporary_beside
from strokefmt.format.errors import StrokeError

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
#: Deflate level of PNG and TIFF files (zlib's): on a 4000 px render's rows level 3 was both the fastest of 1-3
#: (191 MB/s a core, against 143 and 174) and the smallest (11.6 % of the pixels' bytes, against 12.6 and
#: 12.2); 9 is 0.4 % smaller than 6 in twice its time (bench/compress.py).
PNG_LEVEL = 3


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


def read_image(path: str, *, unassociated: bool = False) -> np.ndarray:
    """(h, w, channels) float32 in [0, 1] for integer files, as stored for float files; the colour of a file with
    alpha premultiplied by it (OpenImageIO's way), or with ``unassociated`` as the file holds it."""
    import OpenImageIO as oiio

    if not os.path.exists(path):
        raise StrokeError("io", "no such file", path)
    config = oiio.ImageSpec()
    if unassociated:
        config.attribute("oiio:UnassociatedAlpha", 1)
    inp = oiio.ImageInput.open(path, config)
    if inp is None:
        raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
    try:
        spec = inp.spec()
        data = np.empty((spec.height, spec.width, spec.nchannels), np.float32)
        # in bands, so memory holds the image once, not also a decoder's copy of it
        for y0 in range(0, spec.height, 256):
            y1 = min(spec.height, y0 + 256)
            rows = inp.read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, spec.nchannels, "float")
            if rows is None:
                raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
            data[y0:y1] = np.asarray(rows, np.float32).reshape(y1 - y0, spec.width, spec.nchannels)
    finally:
        inp.close()
    return data


def load_labels(path: str, max_pixels: int, shape=None) -> np.ndarray:
    """A label image as int labels 0..n-1 (h, w): each distinct colour (or grey level) one label.

    ``shape`` (h, w), if given, is the size the labels must have (a 'usage' error names both).
    """
    coded = load_image(path, max_pixels)[..., :3]
    if shape is not None and coded.shape[:2] != tuple(shape):
        raise StrokeError("usage", f"the label image is {coded.shape[1]} x {coded.shape[0]}, the image it labels "
                                   f"{shape[1]} x {shape[0]}: they must match", path)
    return np.unique(coded.reshape(-1, 3), axis=0, return_inverse=True)[1].reshape(coded.shape[:2])


def load_image(path: str, max_pixels: int) -> np.ndarray:
    """An image file as float RGB or RGBA in [0, 1] (grey made RGB), checked.

    Raises
    ------
    StrokeError
        'usage' above ``max_pixels`` (before reading the pixels), 'value'
        for NaN or infinite samples, 'io' for a file that cannot be read.
    """
    w, h = image_size(path)
    if w * h > max_pixels:
        raise StrokeError("usage", f"image is {w} x {h} = {w * h} pixels, more than the limit of {max_pixels}",
                          path, option="max-pixels")
    img = read_image(path)
    if img.shape[2] == 1:
        img = np.repeat(img, 3, axis=2)
    elif img.shape[2] == 2:
        img = np.dstack([np.repeat(img[..., :1], 3, axis=2), img[..., 1:]])
    img = img[..., :4]
    if not np.isfinite(img).all():
        raise StrokeError("value", "image holds NaN or infinite values", path)
    return np.clip(img, 0, 1, out=img)


def load_photo(path: str | None, max_pixels: int, colour: bool = True) -> np.ndarray:
    """:func:`load_image` of ``path``, or scikit-image's astronaut (the suite's sample photo) for None.

    ``colour``: the image is a photo, sRGB values in 0..1 as the painters take them; a float file (EXR, a float
    TIFF) holds premultiplied linear light by its convention (the renderer's own EXR does), so its colours are
    un-premultiplied and sRGB-encoded.  Not for data read as an image (a depth, focus or direction map).
    """
    if path is None:
        from skimage import data
        return data.astronaut().astype(np.float32) / 255.0
    img = load_image(path, max_pixels)
    if colour and stored_as_float(path):
        from strokefmt.format.colorspace import linear_to_srgb
        rgb = img[..., :3]
        if img.shape[2] == 4:
            alpha = img[..., 3:]
            rgb = np.where(alpha > 0, rgb / np.maximum(alpha, 1e-12), 0)
        img[..., :3] = linear_to_srgb(rgb)
    return img


def stored_as_float(path: str) -> bool:
    """Whether an image file's samples are floating point (half, float, double)."""
    import OpenImageIO as oiio

    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise StrokeError("io", f"cannot read image: {_oiio_error(oiio)}", path)
    basetype = inp.spec().format.basetype
    inp.close()
    return basetype in (oiio.HALF, oiio.FLOAT, oiio.DOUBLE)


def write_opaque(path: str, rgb: np.ndarray) -> None:
    """Write an sRGB image (h, w, 3 in [0, 1]) with no alpha channel's transparency, atomically."""
    write_image(path, np.dstack([rgb, np.ones(rgb.shape[:2])]).astype(np.float32), blend="srgb")


def encode_pixels(premultiplied: np.ndarray, blend: str, sample: str) -> np.ndarray:
    """Pixels as written: straight alpha and sRGB-encoded for integer files;
    premultiplied linear light for float files (the EXR convention)."""
    from strokefmt.format.colorspace import linear_to_srgb

    rgb, alpha = premultiplied[..., :3], premultiplied[..., 3:4]
    if sample in ("half", "float"):
        if blend == "srgb":
            # values were blended as sRGB: decode them for a linear float file
            from strokefmt.format.colorspace import srgb_to_linear
            straight = np.where(alpha > 0, rgb / np.maximum(alpha, 1e-12), 0)
            return np.concatenate([srgb_to_linear(straight) * alpha, alpha], axis=-1)
        return premultiplied
    straight = np.where(alpha > 0, rgb / np.maximum(alpha, 1e-12), 0)
    if blend == "linear":
        straight = linear_to_srgb(straight)
    return np.concatenate([np.clip(straight, 0, 1), np.clip(alpha, 0, 1)], axis=-1)


def _quantize(pixels: np.ndarray, sample: str) -> np.ndarray:
    if sample == "uint8":
        return np.round(pixels * 255).astype(np.uint8)
    if sample == "uint16":
        return np.round(pixels * 65535).astype(np.uint16)
    return pixels.astype(np.float32)


class ImageWriter(CommitOnSuccess):
    """Write an image row band by row band through OpenImageIO, atomically.

    Parameters
    ----------
    path : str
        Target (``'-'``: PNG on stdout); the format follows the extension.
    width, height : int
    blend : str
        How the pixels were blended (decides their encoding, see encode_pixels).
    depth : str, optional
        '8', '16', 'half' or 'float'; default per format.
    png_level : int
        zlib compression level of a PNG, 0 (none) to 9 (smallest, slowest).
    dpi : float, optional
        Resolution recorded in the file (TIFF, PNG pHYs, JPEG JFIF density), so a print
        shop prints it at its size; none is recorded when not given.
    """

    def __init__(self, path: str, width: int, height: int, *, blend: str = "linear", depth: str | None = None,
                 alpha: bool = True, dpi: float | None = None, png_level: int = PNG_LEVEL):
        self.path = path
        ext = ".png" if path == "-" else os.path.splitext(path)[1].lower()
        if ext not in FORMATS:
            raise StrokeError("usage", f"cannot tell the image format from {path!r}: use one of "
                                       f"{', '.join(sorted(FORMATS))}")
        default, allowed = FORMATS[ext]
        self.sample = DEPTHS.get(depth, default) if depth else default
        if self.sample not in allowed:
            raise StrokeError("usage", f"{ext} files cannot hold {depth}-bit samples (use {', '.join(allowed)})")
        self.blend = blend
        self.channels = 3 if (not alpha or ext in (".jpg", ".jpeg")) else 4
        if path == "-":
            self.real, self.special = None, True
            import tempfile

            fd, self.tmp = tempfile.mkstemp(suffix=ext, prefix=".strokes-render.")
            os.close(fd)
        else:
            self.real, self.special = resolve_target(path)
            self.tmp = temporary_beside(self.real, ext, self.special)
        self.ext = ext
        self.own = None
        from strokefmt.imaging.tiff8 import MAX_BYTES
        large = width * height * self.channels > MAX_BYTES
        if self.sample == "uint8" and (ext == ".png" or (ext in (".tif", ".tiff") and not large)):
            self._open_own(width, height, png_level, dpi)
            return
        import OpenImageIO as oiio

        spec = oiio.ImageSpec(width, height, self.channels, self.sample)
        if self.sample in ("half", "float") and self.channels == 4:
            spec.attribute("oiio:UnassociatedAlpha", 0)
        if ext == ".png":
            spec.attribute("png:compressionLevel", int(png_level))
        if ext in (".exr", ".tif", ".tiff"):
            spec.attribute("Compression", "zip")  # lossless: what compositors and print workflows read
        if ext in (".tif", ".tiff") and large:
            spec.attribute("tiff:bigtiff", 1)
        if dpi is not None:
            spec.attribute("XResolution", float(dpi))
            spec.attribute("YResolution", float(dpi))
            spec.attribute("ResolutionUnit", "in")
        self.oiio = oiio
        if ext in (".jpg", ".jpeg"):
            from strokefmt.imaging.jpeg import WHOLE_PIXELS, JpegOutput, check_room
            if width * height <= WHOLE_PIXELS:
                self.out = JpegOutput(self.tmp, width, height, self.channels, dpi)
                return
            check_room(self.tmp, width, height, path)  # streamed by libjpeg, which cannot report a short write
            spec.attribute("Compression", "jpeg:92")
        self.out = oiio.ImageOutput.create(self.tmp)
        if self.out is None or not self.out.open(self.tmp, spec):
            self.discard()
            raise StrokeError("io", f"cannot write image: {_oiio_error(oiio)}", path)

    def _open_own(self, width: int, height: int, level: int, dpi) -> None:
        """8-bit PNG and TIFF: written here, compressed on every core (strokefmt.imaging.png8, tiff8)."""
        from strokefmt.imaging.png8 import PngWriter
        from strokefmt.imaging.tiff8 import TiffWriter
        from strokefmt.kernels import threads

        kind = PngWriter if self.ext == ".png" else TiffWriter
        self.own = open(self.tmp, "wb")
        self.out = kind(self.own, width, height, self.channels, level=int(level), threads=threads(), dpi=dpi)

    def write_rows(self, y0: int, premultiplied: np.ndarray) -> None:
        if self.sample == "uint8" and self.blend == "linear":
            from strokefmt.imaging.srgb8 import encode_srgb8
            pixels = encode_srgb8(premultiplied, self.channels)  # the same bytes, a table lookup a sample
        else:
            pixels = _quantize(encode_pixels(premultiplied, self.blend, self.sample)[..., :self.channels],
                               self.sample)
        if self.own is not None:
            try:
                self.out.write_rows(pixels)
            except OSError as exc:
                raise StrokeError("io", f"cannot write image: {exc.strerror or exc}", self.path) from None
            return
        if not self.out.write_scanlines(y0, y0 + pixels.shape[0], 0, pixels):
            raise StrokeError("io", f"cannot write image: {_write_failure(self.oiio, self.tmp)}", self.path)

    def _close(self) -> None:
        if self.own is not None:
            self.out.close()
            self.own.close()
            return
        if not self.out.close():
            raise StrokeError("io", f"cannot write image: {_write_failure(self.oiio, self.tmp)}", self.path)

    def commit(self) -> None:
        try:
            self._close()
        except OSError as exc:
            raise StrokeError("io", f"cannot write image: {exc.strerror or exc}", self.path) from None
        verify_written(self.tmp, self.ext, self.path, size=getattr(self.out, "size", None))
        if self.path == "-":
            with open(self.tmp, "rb") as f:
                while True:
                    block = f.read(1 << 20)
                    if not block:
                        break
                    sys.stdout.buffer.write(block)
            sys.stdout.buffer.flush()
            os.unlink(self.tmp)
        else:
            publish(self.tmp, self.real, self.special)

    def discard(self) -> None:
        try:
            if self.own is not None:
                self.out.abandon()
                self.own.close()
            else:
                with _quiet_stderr():  # libpng complains on stderr about a file closed before its rows
                    self.out.close()
        except Exception:  # noqa: BLE001 - the file is being thrown away
            pass
        if os.path.exists(self.tmp):
            os.unlink(self.tmp)


#: The last bytes of a complete file: PNG's IEND chunk, JPEG's end-of-image marker.
TRAILERS = {".png": b"\x00\x00\x00\x00IEND\xaeB`\x82", ".jpg": b"\xff\xd9", ".jpeg": b"\xff\xd9"}


def verify_written(tmp: str, ext: str, name: str, size: int | None = None) -> None:
    """Check that an image file came out whole before it replaces its target.

    Some writers do not report a failed write (PNG on a full disk, or past
    ``ulimit -f``): the file then lacks its trailer.  PNG and JPEG must end
    with theirs; TIFF and EXR must open and give back their last row, or have
    the ``size`` their writer wrote when it says.

    Raises
    ------
    StrokeError
        'io' naming the target, when the file is incomplete.
    """
    expected, size = size, os.path.getsize(tmp)
    trailer = TRAILERS.get(ext)
    whole = size > 0
    if expected is not None:
        whole = size == expected
    elif whole and trailer is not None:
        with open(tmp, "rb") as f:
            f.seek(max(0, size - len(trailer)))
            whole = f.read() == trailer
    elif whole:
        import OpenImageIO as oiio
        inp = oiio.ImageInput.open(tmp)
        whole = inp is not None
        if whole:
            spec = inp.spec()
            whole = inp.read_scanline(spec.y + spec.height - 1, 0, "float") is not None
            inp.close()
    if not whole:
        raise StrokeError("io", f"cannot write image: the file came out incomplete ({size} bytes): "
                                f"{_space_hint(tmp)}", name)


class _quiet_stderr:
    """Send file descriptor 2 to /dev/null for a while: C libraries print there, not through Python."""

    def __enter__(self):
        sys.stderr.flush()
        self.saved = os.dup(2)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
        os.close(devnull)

    def __exit__(self, *exc):
        os.dup2(self.saved, 2)
        os.close(self.saved)
        return False


def _write_failure(oiio, tmp: str) -> str:
    message = (oiio.geterror() or "").strip().splitlines()
    return message[0] if message and message[0] else _space_hint(tmp)


def _space_hint(tmp: str) -> str:
    """Why a write may have failed: the disk full, or the file size limit (ulimit -f)."""
    free, limit = room_to_write(tmp)
    if free < 1 << 20:
        return "the disk is full"
    if limit is not None:
        return f"the file size limit is {limit} bytes (ulimit -f)"
    return "the write failed (is the disk full?)"


def write_image(path: str, premultiplied: np.ndarray, *, blend: str = "linear", depth: str | None = None,
                alpha: bool = True) -> None:
    """Write a whole render to ``path`` (``'-'``: PNG on stdout), atomically."""
    h, w = premultiplied.shape[:2]
    with ImageWriter(path, w, h, blend=blend, depth=depth, alpha=alpha) as writer:
        writer.write_rows(0, premultiplied)
