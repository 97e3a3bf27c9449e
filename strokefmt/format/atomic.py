"""Write a file so that it appears whole or not at all."""

from __future__ import annotations

import os
import tempfile


class CommitOnSuccess:
    """A ``with`` block that commits what it wrote when it ends normally and discards it on an exception."""

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.commit()
        else:
            self.discard()
        return False


class AtomicOutput(CommitOnSuccess):
    """A binary file that replaces ``path`` only when closed without error.

    The data go to a temporary file in the same folder, which is renamed
    over ``path`` by :meth:`commit`, so ``make`` never sees a half-written
    target; :meth:`discard` (or leaving a ``with`` block by an exception)
    removes it.

    Examples
    --------
    >>> with AtomicOutput("out.strokes") as f:   # doctest: +SKIP
    ...     f.write(data)
    """

    def __init__(self, path: str):
        self.path = path
        folder = os.path.dirname(os.path.abspath(path))
        base = os.path.basename(path)
        fd, self.tmp = tempfile.mkstemp(prefix=f".{base}.", suffix=".part", dir=folder)
        self.file = os.fdopen(fd, "wb")

    def write(self, data) -> int:
        return self.file.write(data)

    def flush(self) -> None:
        self.file.flush()

    def commit(self) -> None:
        if self.file.closed:
            return
        self.file.flush()
        os.fsync(self.file.fileno())
        self.file.close()
        mode = 0o666 & ~_umask()
        os.chmod(self.tmp, mode)
        os.replace(self.tmp, self.path)

    def discard(self) -> None:
        if not self.file.closed:
            self.file.close()
        try:
            os.unlink(self.tmp)
        except FileNotFoundError:
            pass


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
