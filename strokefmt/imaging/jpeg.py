"""JPEG files through Pillow, with the interface of an OpenImageIO ImageOutput that ImageWriter uses.

OpenImageIO's JPEG writer is libjpeg with its default error handler, which
ends the process (``exit``) when a write fails, on a full disk or past
``ulimit -f``: no error reaches Python, and the temporary file stays behind.
Pillow raises an OSError instead, which the atomic writer turns into an
error message and a removed temporary file.  JPEG is written whole (its
largest size, 65535 pixels a side, fits in memory as bands do not need to).
"""

from __future__ import annotations

import numpy as np

#: The quality every JPEG is written with (OpenImageIO's was set to the same).
QUALITY = 92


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
