"""8-bit TIFF written band by band: strips compressed with Deflate on every core.

Baseline RGB(A) TIFF, little-endian, one strip per about a megabyte of
samples, each strip a zlib stream (compression 8, "Adobe Deflate"): the
lossless compression every print workflow and image editor reads, faster
than LZW here and smaller.  No predictor: horizontal differencing made
rendered paintings larger (3.64 MB against 3.50 for 1500 rows of an
8000-pixel render).  Alpha is unassociated (ExtraSamples 2), as the PNG's;
a resolution is written in inches when given.  The image directory goes
last, so the file is written in one pass and its header patched at the end.
"""

from __future__ import annotations

import struct

import numpy as np

from strokefmt.imaging.deflate import PIECE, OrderedDeflate

SHORT, LONG, RATIONAL = 3, 4, 5
#: Classic TIFF addresses 4 GiB; the writer refuses images whose samples could reach it.
MAX_BYTES = (1 << 32) - (1 << 26)


def rows_per_strip(width: int, channels: int) -> int:
    return max(1, PIECE // (width * channels))


class TiffWriter:
    """Write a ``width`` x ``height`` 8-bit RGB or RGBA TIFF to the seekable binary file ``f``."""

    def __init__(self, f, width: int, height: int, channels: int, *, level: int, threads: int, dpi=None):
        if width * height * channels > MAX_BYTES:
            raise ValueError("image too large for a classic TIFF")
        self.f, self.width, self.height, self.channels, self.dpi = f, width, height, channels, dpi
        self.strip_rows = rows_per_strip(width, channels)
        self.pending = np.empty((0, width, channels), np.uint8)
        self.rows_done = 0
        self.offsets, self.counts = [], []
        self.position = 8
        self.deflate = OrderedDeflate(level, threads)
        f.write(b"II*\x00" + struct.pack("<I", 0))  # the directory's offset is patched by close()

    def write_rows(self, pixels: np.ndarray) -> None:
        rows = np.concatenate([self.pending, pixels]) if len(self.pending) else pixels
        self.rows_done += pixels.shape[0]
        whole = len(rows) if self.rows_done >= self.height else len(rows) // self.strip_rows * self.strip_rows
        for start in range(0, whole, self.strip_rows):
            strip = np.ascontiguousarray(rows[start:start + self.strip_rows])
            self.deflate.submit(strip, wrapped=True)
        self.pending = rows[whole:].copy()
        self._flush()

    def _flush(self, wait: bool = False) -> None:
        for _, data in self.deflate.take(wait=wait):
            self.f.write(data)
            self.offsets.append(self.position)
            self.counts.append(len(data))
            self.position += len(data)

    def close(self) -> None:
        """Write the image file directory and point the header at it."""
        if self.rows_done != self.height:
            raise ValueError(f"{self.rows_done} of {self.height} rows written")
        self._flush(wait=True)
        self.deflate.close()
        if self.position % 2:
            self.f.write(b"\x00")
            self.position += 1
        directory, extra = self._directory(self.position)
        self.f.write(directory + extra)
        self.size = self.position + len(directory) + len(extra)
        self.f.seek(4)
        self.f.write(struct.pack("<I", self.position))

    def _directory(self, at: int):
        """The directory's bytes, and the arrays it points to (placed right after it)."""
        ch = self.channels
        entries = [(256, LONG, [self.width]), (257, LONG, [self.height]), (258, SHORT, [8] * ch),
                   (259, SHORT, [8]), (262, SHORT, [2]), (273, LONG, self.offsets), (277, SHORT, [ch]),
                   (278, LONG, [self.strip_rows]), (279, LONG, self.counts), (284, SHORT, [1])]
        if self.dpi:
            from fractions import Fraction

            r = Fraction(float(self.dpi)).limit_denominator(1 << 16)
            entries += [(282, RATIONAL, [r]), (283, RATIONAL, [r]), (296, SHORT, [2])]
        if ch == 4:
            entries.append((338, SHORT, [2]))  # unassociated alpha
        entries.sort()
        size = 2 + 12 * len(entries) + 4
        extra = b""
        body = struct.pack("<H", len(entries))
        for tag, kind, values in entries:
            data = _pack(kind, values)
            if len(data) <= 4:
                body += struct.pack("<HHI", tag, kind, len(values)) + data.ljust(4, b"\x00")
            else:
                body += struct.pack("<HHII", tag, kind, len(values), at + size + len(extra))
                extra += data + b"\x00" * (len(data) % 2)
        return body + struct.pack("<I", 0), extra

    def abandon(self) -> None:
        self.deflate.close()


def _pack(kind: int, values) -> bytes:
    if kind == SHORT:
        return struct.pack(f"<{len(values)}H", *values)
    if kind == LONG:
        return struct.pack(f"<{len(values)}I", *values)
    return b"".join(struct.pack("<II", v.numerator, v.denominator) for v in values)
