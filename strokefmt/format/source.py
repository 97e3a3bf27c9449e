"""A small buffered reader over any binary file, pipe included.

Readers need three things a pipe does not give: a look at the first bytes
(to tell the encodings apart), exact reads that report where the stream
ended, and reads straight into numpy buffers (``readinto``: the fast path;
``numpy.fromfile`` does not work on pipes).
"""

from __future__ import annotations

from strokefmt.format.errors import StrokeError

#: Largest piece read at once where the size comes from the input, so a
#: lying size costs only what the input really holds.
PIECE = 1 << 20


class Source:
    """Wrap a binary file object for exact and peeking reads.

    Parameters
    ----------
    raw : binary file object
        Anything with ``read``; ``readinto`` is used when present.
    name : str
        Name used in error messages (a path, or ``"<stdin>"``).
    """

    def __init__(self, raw, name: str = "<input>"):
        self.raw = raw
        self.name = name
        self._pending = b""
        self.offset = 0  # bytes consumed so far, for messages
        self._readinto = getattr(raw, "readinto", None)

    def peek(self, n: int) -> bytes:
        """Return up to ``n`` next bytes without consuming them."""
        while len(self._pending) < n:
            more = self.raw.read(n - len(self._pending))
            if not more:
                break
            self._pending += more
        return self._pending[:n]

    def at_eof(self) -> bool:
        return not self.peek(1)

    def skip_whitespace(self) -> None:
        """Consume spaces, tabs, CR and LF."""
        while True:
            head = self.peek(1)
            if not head or head not in b" \t\r\n":
                return
            stripped = self._pending.lstrip(b" \t\r\n")
            self.offset += len(self._pending) - len(stripped)
            self._pending = stripped

    def read(self, n: int) -> bytes:
        """Read up to ``n`` bytes (fewer only at end of input)."""
        parts = []
        if self._pending:
            parts.append(self._pending[:n])
            self._pending = self._pending[n:]
            n -= len(parts[0])
        while n > 0:
            more = self.raw.read(min(n, PIECE))
            if not more:
                break
            parts.append(more)
            n -= len(more)
        data = b"".join(parts)
        self.offset += len(data)
        return data

    def read_exact(self, n: int, what: str) -> bytes:
        """Read exactly ``n`` bytes or raise ``StrokeError('truncated')``."""
        start = self.offset
        data = self.read(n)
        if len(data) < n:
            raise StrokeError("truncated", f"stream ends inside {what} at byte {start + len(data)} "
                                           f"({len(data)} of {n} bytes); was it cut or its writer killed?",
                              self.name)
        return data

    def readinto_exact(self, buf, what: str) -> None:
        """Fill the writable buffer ``buf`` exactly, or raise 'truncated'."""
        view = memoryview(buf).cast("B")
        total = len(view)
        got = 0
        if self._pending:
            k = min(len(self._pending), total)
            view[:k] = self._pending[:k]
            self._pending = self._pending[k:]
            got = k
        while got < total:
            if self._readinto is not None:
                k = self._readinto(view[got:])
            else:
                chunk = self.raw.read(total - got)
                k = len(chunk) if chunk else 0
                view[got:got + k] = chunk
            if not k:
                break
            got += k
        self.offset += got
        if got < total:
            raise StrokeError("truncated", f"stream ends inside {what} ({got} of {total} bytes); "
                                           "was it cut or its writer killed?", self.name)

    def readline(self, limit: int) -> bytes:
        """Read one line (with its newline) of at most ``limit`` bytes before it; the pieces are joined once, so
        a long line that arrives a few bytes at a time costs its length, not its square."""
        i = self._pending.find(b"\n")
        if i < 0:
            pieces, size = [self._pending], len(self._pending)
            while size <= limit:
                more = self.raw.read(65536)
                if not more:
                    break
                pieces.append(more)
                size += len(more)
                j = more.find(b"\n")
                if j >= 0:
                    i = size - len(more) + j
                    break
            self._pending = b"".join(pieces)
            if i < 0 and size > limit:
                raise StrokeError("limit", f"a line longer than {limit} bytes at byte {self.offset}", self.name)
            if i < 0:
                i = len(self._pending) - 1
        line, self._pending = self._pending[:i + 1], self._pending[i + 1:]
        self.offset += len(line)
        return line

    def read_block(self, n: int) -> bytes:
        """Read what is buffered plus up to ``n`` more bytes; b"" only at EOF."""
        data = self._pending
        self._pending = b""
        if len(data) < n:
            more = self.raw.read(n)
            if more:
                data += more
        self.offset += len(data)
        return data

    def unread(self, data: bytes) -> None:
        """Push ``data`` back in front of the input."""
        if data:
            self._pending = data + self._pending
            self.offset -= len(data)
