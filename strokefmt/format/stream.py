"""Reading and writing stroke streams in either encoding, chunk by chunk.

The encoding is told by the first bytes, never by a file name.  A stream
may be the byte concatenation of several members (``cat a b``); reading it
as one painting appends the later members' strokes, which requires them to
share the first member's layout (spec: "Concatenation").
"""

from __future__ import annotations

import io
import sys

import numpy as np

from strokefmt.format import binary, text
from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import Header
from strokefmt.format.source import Source

_GUESSES = (
    (b"\x89PNG", "a PNG image: img2strokes paints images into strokes"),
    (b"\xff\xd8\xff", "a JPEG image: img2strokes paints images into strokes"),
    (b"\x1f\x8b", "gzip data: decompress it first (gunzip -c)"),
    (b"PK\x03\x04", "a zip archive"),
    (b"\x93NUMPY", "a NumPy .npy file"),
    (b"<", "XML or SVG"),
    (b"{", "JSON"),
)


def sniff(head: bytes) -> str:
    """Return ``'binary'`` or ``'text'`` from a stream's first bytes.

    Raises
    ------
    StrokeError
        'empty' for no bytes, 'bad-magic' for anything else.
    """
    if not head:
        raise StrokeError("empty", "input is empty (most often the program before it in the pipe failed)")
    if binary.MAGIC.startswith(head[:8]) and head[:1] == b"\x89":
        if len(head) < len(binary.MAGIC):
            raise StrokeError("truncated", "stream ends inside the magic")
        if head[:8] == binary.MAGIC:
            return "binary"
    if head.startswith(text.MAGIC):
        return "text"
    if text.MAGIC.startswith(head):
        raise StrokeError("truncated", "stream ends inside the magic")
    for magic, what in _GUESSES:
        if head.startswith(magic):
            raise StrokeError("bad-magic", f"not a stroke stream: it looks like {what}")
    if head[:1] == b"\x89":
        raise StrokeError("bad-magic", f"not a stroke stream: bad binary magic {head[:8]!r}")
    raise StrokeError("bad-magic", f"not a stroke stream (it starts {head[:12]!r}; a stroke stream "
                                   "starts with '#strokes' or the binary magic)")


class StrokeReader:
    """Read a stroke stream chunk by chunk with bounded memory.

    Parameters
    ----------
    file : binary file object
    name : str
        Name for error messages.
    validate : bool
        Check every value against the spec's rules (default ``True``).

    Attributes
    ----------
    header : Header
        The first member's header.
    encoding : str
        ``'binary'`` or ``'text'``, of the first member.

    Examples
    --------
    >>> with open("painting.strokes", "rb") as f:   # doctest: +SKIP
    ...     reader = StrokeReader(f, "painting.strokes")
    ...     for chunk in reader:
    ...         print(len(chunk), chunk["x"].mean())
    """

    def __init__(self, file, name: str = "<input>", *, validate: bool = True):
        self.src = Source(file, name)
        self.name = name
        self.validate = validate
        self.header, self.encoding, self._chunks = self._open_member()
        self.count = 0
        self.members = 1

    def _open_member(self):
        try:
            kind = sniff(self.src.peek(8))
        except StrokeError as exc:
            raise exc.with_source(self.name)
        if kind == "binary":
            header = binary.read_header(self.src)
            chunks = binary.iter_chunks(self.src, header, validate=self.validate)
        else:
            header, lineno = text.read_header(self.src)
            chunks = text.iter_chunks(self.src, header, lineno, validate=self.validate)
        return header, kind, chunks

    def iter_members(self):
        """Yield ``(header, chunk_iterator)`` for each member in turn.

        Unlike iterating the reader, members may differ in layout.
        """
        header, chunks = self.header, self._chunks
        while True:
            yield header, self._counted(chunks)
            for _ in chunks:  # drain what the caller left unread
                pass
            self.src.skip_whitespace()
            if self.src.at_eof():
                return
            header, _, chunks = self._open_member()
            self.members += 1

    def _counted(self, chunks):
        for chunk in chunks:
            self.count += len(chunk)
            yield chunk

    def __iter__(self):
        """Yield record arrays of every member; later members must match."""
        for header, chunks in self.iter_members():
            if header is not self.header and not self.header.same_layout(header):
                raise StrokeError("member", f"stream member {self.members} has a different canvas, colour space, "
                                            "brushes or columns from the first; combine such paintings with "
                                            "strokes-cat", self.name)
            yield from chunks

    def read_all(self) -> np.ndarray:
        """All remaining strokes as one record array."""
        chunks = list(self)
        if not chunks:
            return np.empty(0, self.header.dtype)
        return chunks[0] if len(chunks) == 1 else np.concatenate(chunks)


class StrokeWriter:
    """Write one stroke stream in the binary or text encoding.

    Parameters
    ----------
    file : binary file object
    header : Header
    text : bool
        Write the text encoding instead of binary.

    Notes
    -----
    Nothing needs the stroke count up front; :meth:`close` writes the end
    marker, without which readers report the stream as truncated.
    """

    def __init__(self, file, header: Header, *, text: bool = False):
        self.header = header
        self._impl = (_text_writer if text else binary.BinaryWriter)(file, header)
        self.closed = False

    def write(self, records: np.ndarray) -> None:
        self._impl.write(records)

    @property
    def count(self) -> int:
        return self._impl.count

    def close(self) -> None:
        if not self.closed:
            self._impl.close()
            self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close()
        return False


def _text_writer(file, header):
    return text.TextWriter(file, header)


def open_input(path: str | None):
    """Open ``path`` for binary reading (``None`` or ``'-'``: stdin)."""
    if path in (None, "-"):
        return sys.stdin.buffer, "<stdin>"
    try:
        return open(path, "rb"), path
    except FileNotFoundError:
        raise StrokeError("io", "no such file", path) from None
    except IsADirectoryError:
        raise StrokeError("io", "is a directory, not a stroke file", path) from None
    except PermissionError:
        raise StrokeError("io", "permission denied", path) from None


def encode(header: Header, records: np.ndarray, *, text: bool = False) -> bytes:
    """Return the complete stream of a painting as bytes."""
    buf = io.BytesIO()
    with StrokeWriter(buf, header, text=text) as w:
        w.write(records)
    return buf.getvalue()


def decode(data: bytes, name: str = "<bytes>", *, validate: bool = True):
    """Return ``(header, records)`` of a complete stream given as bytes."""
    reader = StrokeReader(io.BytesIO(data), name, validate=validate)
    return reader.header, reader.read_all()
