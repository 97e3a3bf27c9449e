"""JPEG files through Pillow, with the interface of an OpenImageIO ImageOutput that ImageWriter uses.

OpenImageIO's JPEG writer is libjpeg with its default error handler, which
ends the process (``exit``) when a write fails, on a full disk or past
``ulimit -f``: no error reaches Python, and the temporary file stays behind.
Pillow raises an OSError instead, which the atomic writer turns into an
error message and a removed temporary file.  JPEG is written whole (its
largest sizes are streamed instead, see WHOLE_PIXELS).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.atomic import room_to_write
from strokefmt.format.errors import StrokeError

#: The quality every JPEG is written with (OpenImageIO's was set to the same).
QUALITY = 92
#: JPEGs up to this many pixels are written whole through Pillow (192 MB of rows); larger ones are streamed by
#: OpenImageIO in bands, after check_room, since a print of a gigapixel must not be held in memory.
WHOLE_PIXELS = 64_000_000


def check_room(tmp: str, width: int, height: int, name: str) -> None:
    """Refuse to stream a JPEG that might not fit: the disk's free space and the file size limit must hold
    3 bytes a pixel (more than baseline JPEG at quality 92 takes), because libjpeg ends the process on a
    failed write instead of reporting it."""
    need = 3 * width * height
    free, limit = room_to_write(tmp)
    room = free if limit is None else min(free, limit)
    if room < need:
        raise StrokeError("io", f"not enough room for a {width} x {height} JPEG: up to {need} bytes, "
                                f"{room} available (disk space or ulimit -f)", name)


class JpegOutput:
    """Collects rows, then writes them as one JPEG file on :meth:`close`."""

    def __init__(self, path: str, width: int, height: int, channels: int, dpi: float | None = None):
        self.path, self.dpi = path, dpi
        self.pixels = np.zeros((height, width, channels), np.uint8)
        self.closed = False

    def write_scanlines(self, y0: int, y1: int, z: int, pixels: np.ndarray) -> bool:
        self.pixels[y0:y1] = pixels.reshape(y1 - y0, self.pixels.shape[1], -1)
        return True

    def close(self) -> bool:
        """Write the file; True on success (an OSError propagates, as a full disk should)."""
        if self.closed:
            return True
        from PIL import Image

        self.closed = True
        image = Image.fromarray(self.pixels[..., :3] if self.pixels.shape[2] >= 3 else self.pixels[..., 0])
        extra = {} if self.dpi is None else {"dpi": (self.dpi, self.dpi)}
        with open(self.path, "wb") as f:
            image.save(f, "JPEG", quality=QUALITY, **extra)
            f.flush()
        return True
