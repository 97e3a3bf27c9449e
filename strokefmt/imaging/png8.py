"""8-bit PNG written band by band, its deflate on every core (strokefmt.imaging.deflate).

Every row is filtered by PNG's "up" filter (the difference to the row
above): on rendered paintings it gave the smallest files of the five
filters at zlib level 3, smaller than libpng's per-row choice (3.33 MB
against 3.38 for 1500 rows of an 8000-pixel render), and it costs one
subtraction a byte.  The file carries an ``sRGB`` chunk (the samples are
sRGB) and, when a resolution is given, ``pHYs``.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

from strokefmt.imaging.deflate import PIECE, WINDOW, OrderedDeflate

SIGNATURE = b"\x89PNG\r\n\x1a\n"
UP = 2
#: The zlib header before the raw deflate pieces: deflate, 32 KiB window, no dictionary (a multiple of 31).
ZLIB_HEADER = b"\x78\x5e"


def chunk(kind: bytes, data: bytes) -> bytes:
    """One PNG chunk: length, type, data, CRC-32 of type and data."""
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(data, zlib.crc32(kind)))


class PngWriter:
    """Write a ``width`` x ``height`` 8-bit RGB (3 channels) or RGBA (4) PNG to the binary file ``f``.

    Rows come in order through :meth:`write_rows` as (rows, width, channels)
    uint8 arrays; :meth:`close` ends the stream once every row is written.
    """

    def __init__(self, f, width: int, height: int, channels: int, *, level: int, threads: int, dpi=None):
        self.f, self.width, self.height, self.channels = f, width, height, channels
        self.rows_done = 0
        self.adler = 1
        self.previous = np.zeros(width * channels, np.uint8)
        self.history = b""
        self.carry = b""
        self.deflate = OrderedDeflate(level, threads)
        colour_type = 6 if channels == 4 else 2
        head = SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
        head += chunk(b"sRGB", b"\x00")
        if dpi:
            per_metre = int(round(dpi / 0.0254))
            head += chunk(b"pHYs", struct.pack(">IIB", per_metre, per_metre, 1))
        f.write(head + chunk(b"IDAT", ZLIB_HEADER))

    def write_rows(self, pixels: np.ndarray) -> None:
        rows = pixels.reshape(pixels.shape[0], self.width * self.channels)
        filtered = np.empty((rows.shape[0], rows.shape[1] + 1), np.uint8)
        filtered[:, 0] = UP
        np.subtract(rows[0], self.previous, out=filtered[0, 1:])
        np.subtract(rows[1:], rows[:-1], out=filtered[1:, 1:])
        self.previous = rows[-1].copy()
        self.rows_done += rows.shape[0]
        self.adler = zlib.adler32(filtered, self.adler)
        # pieces start every PIECE bytes of the stream, wherever the callers' bands end: the same bytes for
        # the same image however it was cut
        data = self.carry + filtered.tobytes() if self.carry else filtered.tobytes()
        final = self.rows_done >= self.height
        whole = len(data) if final else len(data) // PIECE * PIECE
        self.deflate.stream(memoryview(data)[:whole], history=self.history, final=final)
        self.history = data[max(0, whole - WINDOW):whole] if whole else self.history
        self.carry = data[whole:]
        self._flush()

    def _flush(self, wait: bool = False) -> None:
        for _, data in self.deflate.take(wait=wait):
            if data:
                self.f.write(chunk(b"IDAT", data))

    def close(self) -> None:
        """Write what is left, the Adler-32 of the stream and the end chunk."""
        if self.rows_done != self.height:
            raise ValueError(f"{self.rows_done} of {self.height} rows written")
        self._flush(wait=True)
        self.f.write(chunk(b"IDAT", struct.pack(">I", self.adler & 0xFFFFFFFF)) + chunk(b"IEND", b""))
        self.deflate.close()

    def abandon(self) -> None:
        self.deflate.close()
