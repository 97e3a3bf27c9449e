"""Deflate on every core, in order: pigz's method for one zlib stream.

A stream is cut into pieces of about a megabyte; each piece is compressed
on its own thread (zlib lets go of the GIL while it works) as raw deflate
primed with the 32 KiB before it, and ended by a sync flush (the last by a
final block), so the pieces laid end to end are one deflate stream and
compress almost as well as one pass.  Results come back in order; a bounded
number of pieces are in flight, so memory stays bounded whatever the image.

Every level is zlib's.  Intel's ISA-L (3.5-4.5 times zlib's speed at levels 1-3, files no larger; still
measured by bench/compress.py when installed) compressed levels 1-3 until it was found to be not
reproducible: now and then the same bytes came out as a different, equally valid stream (a PNG of 50 stamps
differed in 6 of its 20 kB twice in 600 renders beside other work; the same buffer compressed 300 times in
one process, once), which broke the promise of the same file for the same painting.  zlib's output is a
function of its input and level alone.
"""

from __future__ import annotations

import zlib
from collections import deque
from concurrent.futures import ThreadPoolExecutor

PIECE = 1 << 20
WINDOW = 1 << 15


def _deflate(data, zdict, level: int, final: bool, wrapped: bool) -> bytes:
    if wrapped:  # a whole zlib stream (a TIFF strip): header, deflate, Adler-32
        return zlib.compress(data, level)
    c = zlib.compressobj(level, zlib.DEFLATED, -15, 9, zlib.Z_DEFAULT_STRATEGY, *([zdict] if zdict else []))
    return c.compress(data) + c.flush(zlib.Z_FINISH if final else zlib.Z_SYNC_FLUSH)


class OrderedDeflate:
    """Compress buffers on ``threads`` threads; :meth:`take` gives the results in the order submitted."""

    def __init__(self, level: int, threads: int, *, in_flight: int | None = None):
        self.level = level
        self.pool = ThreadPoolExecutor(max(1, threads), thread_name_prefix="deflate")
        self.pending = deque()
        self.in_flight = in_flight or 4 * max(1, threads)

    def submit(self, data, *, zdict=b"", final: bool = False, wrapped: bool = False, tag=None) -> None:
        """Queue ``data`` (a bytes-like object that must not change until its result is taken)."""
        self.pending.append((tag, self.pool.submit(_deflate, data, zdict, self.level, final, wrapped)))

    def stream(self, data, *, history=b"", final: bool) -> None:
        """Queue ``data`` as the next pieces of one raw deflate stream, ``history`` the bytes before it."""
        view = memoryview(data).cast("B")
        for start in range(0, len(view), PIECE):
            piece = view[start:start + PIECE]
            before = bytes(view[max(0, start - WINDOW):start]) if start else bytes(history[-WINDOW:])
            self.submit(piece, zdict=before, final=final and start + PIECE >= len(view))
        if final and not len(view):
            self.submit(b"", final=True)

    def take(self, *, wait: bool = False):
        """The finished results, oldest first, as (tag, bytes): those done, and with ``wait`` all of them
        (also the oldest whenever more than ``in_flight`` are queued)."""
        while self.pending and (wait or self.pending[0][1].done() or len(self.pending) > self.in_flight):
            tag, future = self.pending.popleft()
            yield tag, future.result()

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)
