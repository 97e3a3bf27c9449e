"""The binary encoding (spec/FORMAT.md, "Binary encoding").

Layout of one stream::

    magic    8 bytes  89 53 54 4B 0D 0A 1A 0A   ("\\x89STK\\r\\n\\x1a\\n")
    major    u8
    minor    u8
    hlen     u32 LE   length of the header, 2 .. 16 MiB
    header   hlen bytes of canonical UTF-8 JSON
    chunks   "DATA" u32 n, then n packed little-endian records  (n >= 1)
    end      "DONE" u64 total stroke count
"""

from __future__ import annotations

import struct

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import FORMAT_MAJOR, MAX_HEADER_BYTES, Header, check_version
from strokefmt.format.values import check_values

MAGIC = b"\x89STK\r\n\x1a\n"
DATA = b"DATA"
DONE = b"DONE"
PREFIX = struct.Struct("<8sBBI")
COUNT = struct.Struct("<I")
TOTAL = struct.Struct("<Q")

#: Largest chunk payload a reader accepts (and a writer may write).
MAX_CHUNK_BYTES = 16 * 1024 * 1024
#: Payload of a canonical chunk: big enough to amortise the per-chunk cost.
TARGET_CHUNK_BYTES = 1 << 20


def canonical_chunk_strokes(record_size: int) -> int:
    """Strokes in every chunk but the last: ``max(1, floor(1 MiB / record size))`` (spec: "Canonical chunking")."""
    return max(1, TARGET_CHUNK_BYTES // record_size)


def read_header(src) -> Header:
    """Read the magic, version and header of a binary member from ``src``."""
    magic, major, minor, hlen = PREFIX.unpack(src.read_exact(PREFIX.size, "the binary prefix"))
    if magic != MAGIC:
        raise StrokeError("bad-magic", f"bad magic {magic!r}", src.name)
    check_version(major, minor, src.name)
    if hlen > MAX_HEADER_BYTES:
        raise StrokeError("limit", f"header length {hlen} exceeds the limit of {MAX_HEADER_BYTES} bytes", src.name)
    data = src.read_exact(hlen, "the header")
    try:
        return Header.from_json_bytes(data, minor)
    except StrokeError as exc:
        raise exc.with_source(src.name)


def iter_chunks(src, header: Header, *, validate: bool = True):
    """Yield the record arrays of one binary member, then check its end.

    Raises
    ------
    StrokeError
        'truncated' if the input ends before the end marker, 'corrupt' on a
        bad chunk tag, 'limit' on an oversized chunk, 'count' if the end
        marker disagrees with the strokes read, 'value'/'shape' on bad data.
    """
    dtype = header.dtype
    batch = canonical_chunk_strokes(dtype.itemsize)
    # small chunks are gathered and validated together: a stream of one-stroke chunks costs what its bytes
    # cost, not a numpy pass per stroke
    pending, pending_n, total = bytearray(), 0, 0
    while True:
        n = _next_chunk_size(src, dtype, total + pending_n)
        if n is None:
            break
        if n >= batch and not pending_n:
            records = np.empty(n, dtype)
            src.readinto_exact(records, f"a chunk of {n} strokes")
            yield _checked(records, header, total, validate, src.name)
            total += n
            continue
        pending += src.read_exact(n * dtype.itemsize, f"a chunk of {n} strokes")
        pending_n += n
        if pending_n >= batch:
            yield _checked(np.frombuffer(pending, dtype), header, total, validate, src.name)
            total += pending_n
            pending, pending_n = bytearray(), 0
    if pending_n:
        yield _checked(np.frombuffer(pending, dtype), header, total, validate, src.name)
        total += pending_n
    (declared,) = TOTAL.unpack(src.read_exact(8, "the end marker"))
    if declared != total:
        raise StrokeError("count", f"end marker declares {declared} strokes, the stream holds {total}", src.name)


def _next_chunk_size(src, dtype, total: int):
    """The stroke count of the next DATA chunk, or None at the end marker (its tag read)."""
    if src.at_eof():
        raise StrokeError("truncated", f"stream ends at byte {src.offset} after {total} strokes, without "
                                       "its end marker: was it cut, or its writer killed?", src.name)
    tag = src.read_exact(4, "a chunk tag")
    if tag == DONE:
        return None
    if tag != DATA:
        raise StrokeError("corrupt", f"expected a chunk tag at byte {src.offset - 4}, found {tag!r}; "
                                     "the data do not match the header's record size", src.name)
    (n,) = COUNT.unpack(src.read_exact(4, "a chunk header"))
    if n == 0:
        raise StrokeError("corrupt", f"empty DATA chunk at byte {src.offset - 8}", src.name)
    if n * dtype.itemsize > MAX_CHUNK_BYTES:
        raise StrokeError("limit", f"chunk of {n} strokes ({n * dtype.itemsize} bytes) exceeds the "
                                   f"limit of {MAX_CHUNK_BYTES} bytes; the header may lie about sizes", src.name)
    return n


def _checked(records: np.ndarray, header: Header, offset: int, validate: bool, name: str) -> np.ndarray:
    if validate:
        try:
            check_values(records, header, offset)
        except StrokeError as exc:
            raise exc.with_source(name)
    return records


class WriteAll:
    """Write everything given, also to unbuffered files that may write less
    (``python -u`` makes stdout a raw file)."""

    def __init__(self, out):
        self.out = out

    def write(self, data) -> None:
        view = memoryview(data).cast("B")
        while view:
            n = self.out.write(view)
            if n is None or n >= len(view):
                return
            view = view[n:]


class MemberWriter:
    """What both encodings' writers share: the validated header, the record
    dtype every write must have, and the count of strokes written."""

    def __init__(self, out, header: Header):
        header.validate()
        self.out = WriteAll(out)
        self.header = header
        self.dtype = header.dtype
        self.count = 0

    def check(self, records: np.ndarray) -> None:
        """Refuse records a reader would refuse (spec 8: writers write only valid values)."""
        if records.dtype != self.dtype:
            raise StrokeError("usage", f"records have dtype {records.dtype}, the header says {self.dtype}")
        try:
            check_values(records, self.header, self.count)
        except StrokeError as exc:
            raise StrokeError(exc.code, f"the result would not be a valid painting: {exc.message}",
                              stroke=exc.stroke) from None


class BinaryWriter(MemberWriter):
    """Write one binary member: header first, chunks as they come, end marker.

    Parameters
    ----------
    out : binary file object
    header : Header
    """

    def __init__(self, out, header: Header):
        super().__init__(out, header)
        self.chunk = canonical_chunk_strokes(self.dtype.itemsize)
        self._pending = np.empty(self.chunk, self.dtype)
        self._filled = 0
        body = header.to_json_bytes()
        if len(body) > MAX_HEADER_BYTES:
            raise StrokeError("limit", f"header of {len(body)} bytes exceeds the limit of {MAX_HEADER_BYTES}")
        self.out.write(PREFIX.pack(MAGIC, FORMAT_MAJOR, header.write_minor(), len(body)) + body)

    def write(self, records: np.ndarray) -> None:
        """Append strokes; ``records`` must have the header's dtype.

        Chunks are cut by the count of strokes, never where a caller's writes
        end (spec: "Canonical chunking"), so any two writers of the same
        strokes write the same bytes.
        """
        self.check(records)
        self.count += len(records)
        start = 0
        if self._filled:
            start = min(len(records), self.chunk - self._filled)
            self._pending[self._filled:self._filled + start] = records[:start]
            self._filled += start
            if self._filled == self.chunk:
                self._emit(self._pending)
                self._filled = 0
        whole_end = start + (len(records) - start) // self.chunk * self.chunk
        for at in range(start, whole_end, self.chunk):
            self._emit(np.ascontiguousarray(records[at:at + self.chunk]))
        rest = len(records) - whole_end
        if rest:
            self._pending[:rest] = records[whole_end:]
            self._filled = rest

    def _emit(self, part: np.ndarray) -> None:
        self.out.write(DATA + COUNT.pack(len(part)))
        self.out.write(part.data)

    def close(self) -> None:
        """Write the last chunk and the end marker (the file itself is left open)."""
        if self._filled:
            self._emit(self._pending[:self._filled])
            self._filled = 0
        self.out.write(DONE + TOTAL.pack(self.count))
