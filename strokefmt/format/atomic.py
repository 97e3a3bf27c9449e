"""Write a file so that it appears whole or not at all.

Every output goes to a temporary file in the target's folder and is renamed
over the target only when it is complete (and, for images, verified), so a
failed or interrupted run leaves the old target and no temporary file.  The
target is followed through symbolic links; a target that is not a regular
file (a FIFO, ``/dev/null``, a terminal) is written in place, since renaming
over it would replace it; an existing target keeps its permission bits.
"""

from __future__ import annotations

import os
import stat

from strokefmt.format.errors import StrokeError


class CommitOnSuccess:
    """A ``with`` block that commits what it wrote when it ends normally and discards it on an exception."""

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            try:
                self.commit()
            except BaseException:
                self.discard()
                raise
        else:
            self.discard()
        return False


def resolve_target(path: str) -> tuple[str, bool]:
    """``(real path, is special)`` of an output target: symbolic links followed; special means it exists and is
    not a regular file (it is then written in place).

    Raises
    ------
    StrokeError
        'io' for a directory, or a folder that does not exist.
    """
    try:
        mode = os.stat(path).st_mode  # follows links: /dev/stdout is the pipe or terminal it names
    except FileNotFoundError:
        mode = None
    if mode is not None and stat.S_ISDIR(mode):
        raise StrokeError("io", "is a directory: give a file name to write", path)
    if mode is not None and not stat.S_ISREG(mode):
        return path, True  # written in place, through the link if it is one
    real = os.path.realpath(path)
    if not os.path.isdir(os.path.dirname(real)):
        raise StrokeError("io", "cannot write here: no such folder", path)
    return real, False


def temporary_beside(real: str, suffix: str = ".part", special: bool = False) -> str:
    """A new empty temporary file in the folder of ``real`` (hidden, named after it); for a special target
    (``/dev/stdout``, a FIFO) in the system's temporary folder, since it is copied, not renamed."""
    if special:
        import tempfile
        fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(real)}.", suffix=suffix)
        os.close(fd)
        return tmp
    # tempfile.mkstemp's way, without tempfile (it brings random and shutil: 7 ms of every tool's start-up)
    for _ in range(100):
        tmp = os.path.join(os.path.dirname(real), f".{os.path.basename(real)}.{os.urandom(6).hex()}{suffix}")
        try:
            os.close(os.open(tmp, os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600))
            return tmp
        except FileExistsError:
            continue
    raise StrokeError("io", "cannot make a temporary file beside it", real)


def publish(tmp: str, real: str, special: bool) -> None:
    """Put the finished temporary file ``tmp`` in place of ``real``: renamed over it (keeping an existing file's
    permission bits), or copied into it when it is special.  ``tmp`` is gone afterwards, whatever happens."""
    try:
        if special:
            import shutil

            with open(tmp, "rb") as src, open(real, "wb") as dst:
                shutil.copyfileobj(src, dst, 1 << 20)
            return
        try:
            mode = stat.S_IMODE(os.stat(real).st_mode)
        except FileNotFoundError:
            mode = 0o666 & ~_umask()
        os.chmod(tmp, mode)
        os.replace(tmp, real)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


class AtomicOutput(CommitOnSuccess):
    """A binary file that replaces ``path`` only when closed without error.

    The data go to a temporary file in the same folder, which is renamed
    over ``path`` by :meth:`commit`, so ``make`` never sees a half-written
    target; :meth:`discard` (or leaving a ``with`` block by an exception)
    removes it.  A special target (a FIFO) is written in place, as it comes.

    Examples
    --------
    >>> with AtomicOutput("out.strokes") as f:   # doctest: +SKIP
    ...     f.write(data)
    """

    def __init__(self, path: str):
        self.path = path
        self.real, self.special = resolve_target(path)
        self.tmp = None if self.special else temporary_beside(self.real)
        self.file = open(self.real if self.special else self.tmp, "wb")

    def write(self, data) -> int:
        return self.file.write(data)

    def flush(self) -> None:
        self.file.flush()

    def commit(self) -> None:
        if self.file.closed:
            return
        self.file.flush()
        if not self.special:
            os.fsync(self.file.fileno())
        self.file.close()
        if not self.special:
            publish(self.tmp, self.real, False)

    def discard(self) -> None:
        if not self.file.closed:
            try:
                self.file.close()
            except OSError:
                pass  # a full disk refuses the last flush too; the file is being thrown away
        if self.tmp is not None and os.path.exists(self.tmp):
            os.unlink(self.tmp)


def room_to_write(path: str) -> tuple[int, int | None]:
    """``(free bytes on the disk of path's folder, the file size limit or None)``: what a write can still use."""
    import resource

    try:
        st = os.statvfs(os.path.dirname(os.path.abspath(path)))
        free = st.f_bavail * st.f_frsize
    except OSError:
        free = 1 << 62
    limit = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    return free, (None if limit == resource.RLIM_INFINITY else limit)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
