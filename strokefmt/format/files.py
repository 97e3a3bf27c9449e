"""Paintings to and from a tool's paths: ``-`` is stdin or stdout; a file is written to a temporary file
beside it and renamed only when complete (strokefmt.format.atomic); binary strokes never go to a terminal.
"""

from __future__ import annotations

import sys

from strokefmt.format.errors import StrokeError


def _no_terminal_input(path) -> None:
    if path in (None, "-") and sys.stdin.isatty():
        raise StrokeError("usage", "no input: give a FILE or pipe a stroke stream in")


def open_reader(path: str):
    """A :class:`strokefmt.StrokeReader` on ``path`` (``-``: stdin)."""
    from strokefmt.format.stream import StrokeReader, open_input

    _no_terminal_input(path)
    f, label = open_input(path)
    return StrokeReader(f, label)


def read_whole(path: str):
    """A whole painting from ``path`` (``-``: stdin)."""
    from strokefmt.format.painting import read_painting

    _no_terminal_input(path)
    return read_painting(path)


class Output:
    """Where a tool writes: stdout, or a file replaced atomically on success.

    Use as a context manager; on an exception a file output is discarded and the target left as it was.
    """

    def __init__(self, path: str, *, binary: bool = True):
        from strokefmt.format.atomic import AtomicOutput

        self.path = path
        if path in (None, "-"):
            if binary and sys.stdout.isatty():
                raise StrokeError("usage", "refusing to write binary strokes to a terminal: "
                                           "use --text, -o FILE, or a pipe")
            self.file = sys.stdout.buffer
            self.atomic = None
        else:
            try:
                self.atomic = AtomicOutput(path)
            except OSError as exc:
                raise StrokeError("io", f"cannot write here: {exc.strerror}", path) from None
            self.file = self.atomic

    def __enter__(self):
        return self.file

    def __exit__(self, exc_type, exc, tb):
        if self.atomic is None:
            if exc_type is None:
                self.file.flush()
            return False
        if exc_type is None:
            try:
                self.atomic.commit()
            except OSError as err:
                self.atomic.discard()
                raise StrokeError("io", f"cannot write: {err.strerror}", self.path) from None
        else:
            self.atomic.discard()
        return False


def write_whole(painting, output: str, as_text: bool) -> None:
    """Write a whole painting to ``output`` (``-``: stdout)."""
    from strokefmt.format.stream import StrokeWriter

    with Output(output, binary=not as_text) as f:
        with StrokeWriter(f, painting.header, text=as_text) as writer:
            writer.write(painting.strokes)


def stream_chunks(reader, header, transform, output: str, as_text: bool) -> None:
    """Write ``transform(chunk)`` for every chunk of ``reader`` under ``header``: a streaming tool's body."""
    from strokefmt.format.stream import StrokeWriter

    with Output(output, binary=not as_text) as f:
        with StrokeWriter(f, header, text=as_text) as writer:
            for chunk in reader:
                writer.write(transform(chunk))
