"""Frame sequences: a printf pattern with one integer field names the files of
an animation ('frame-%04d.strokes').  Reading starts at the lowest number
that exists unless told otherwise, and runs without gaps; writing numbers
from 0 (spec 4.1)."""

from __future__ import annotations

import glob
import os
import re

from strokefmt.format.atomic import AtomicOutput
from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import write_painting

_FIELD = re.compile(r"%(0?\d*)d")


def is_pattern(path: str) -> bool:
    """Whether ``path`` holds one printf integer field (``%d``, ``%04d``)."""
    return path is not None and len(_FIELD.findall(path.replace("%%", ""))) == 1


def check_pattern(pattern: str, what: str = "pattern") -> None:
    """Raise a usage error unless ``pattern`` has exactly one ``%d`` field."""
    if not is_pattern(pattern):
        raise StrokeError("usage", f"{what} {pattern!r} is not a pattern with one %d (e.g. 'frame-%04d.png')")


def frame_files(pattern: str, start: int | None = None) -> list[str]:
    """The files of the sequence ``pattern``, in order.

    Raises
    ------
    StrokeError
        'io' when no frame exists, or when a number is missing between the
        first and the last frame found.
    """
    check_pattern(pattern)
    field = _FIELD.search(pattern.replace("%%", "\0\0"))
    head, tail = pattern[:field.start()].replace("%%", "%"), pattern[field.end():].replace("%%", "%")
    found = {}
    for path in glob.glob(glob.escape(head) + "*" + glob.escape(tail)):
        middle = path[len(head):len(path) - len(tail)] if tail else path[len(head):]
        if middle.isdigit() and os.path.normpath(path) == os.path.normpath(_format(pattern, int(middle))):
            found[int(middle)] = path
    if not found:
        raise StrokeError("io", "no frame of this sequence exists", pattern)
    first = min(found) if start is None else start
    if first not in found:
        raise StrokeError("io", f"frame {first} is missing", _format(pattern, first))
    last = max(found)
    for i in range(first, last + 1):
        if i not in found:
            raise StrokeError("io", f"frame {i} of {first}..{last} is missing", _format(pattern, i))
    return [found[i] for i in range(first, last + 1)]


def _format(pattern: str, i: int) -> str:
    return pattern % i


def output_names(pattern: str, count: int) -> list[str]:
    """``count`` distinct names from ``pattern``, numbered from 0."""
    check_pattern(pattern, "output")
    names = [pattern % i for i in range(count)]
    if len(set(names)) != count:
        raise StrokeError("usage", f"{pattern!r} gives the same name to several frames")
    folder = os.path.dirname(os.path.abspath(names[0]))
    if not os.path.isdir(folder):
        raise StrokeError("io", "cannot write here: no such folder", names[0])
    return names


class FrameWriter:
    """Writes the frames of an animation to the names of a printf ``pattern``, numbered from 0, each file
    whole or not at all (AtomicOutput): what strokes-lerp --frames, video2strokes and strokes-relax
    --frames-out write, and the names strokes-render gives an image sequence.

    Parameters
    ----------
    pattern : str
        One ``%d`` field ('frame-%04d.strokes').
    count : int, optional
        How many frames will come, when known: the names are checked all at once, before any is written.
    text : bool
        Stroke files in the text encoding.
    what : str
        What the errors call the pattern (``--frames-out``).

    Raises
    ------
    StrokeError
        'usage' for a pattern without one ``%d`` or one that gives two frames the same name; 'io' when the
        folder does not exist.
    """

    def __init__(self, pattern: str, count: int | None = None, *, text: bool = False, what: str = "output"):
        check_pattern(pattern, what)
        self.pattern, self.text, self.number, self.written = pattern, text, 0, set()
        self.names = output_names(pattern, count) if count is not None else None

    def next_name(self) -> str:
        """The name of the next frame (and the number moves on)."""
        name = self.names[self.number] if self.names is not None and self.number < len(self.names) else \
            self.pattern % self.number
        if name in self.written:
            raise StrokeError("usage", f"{self.pattern!r} gives the same name to several frames")
        folder = os.path.dirname(os.path.abspath(name))
        if not os.path.isdir(folder):
            raise StrokeError("io", "cannot write here: no such folder", name)
        self.written.add(name)
        self.number += 1
        return name

    def write(self, painting, **meta) -> str:
        """Write ``painting`` (its meta updated with ``meta``, e.g. frame=, source=) as the next frame."""
        painting.header.meta.update(meta)
        name = self.next_name()
        with AtomicOutput(name) as f:
            write_painting(painting, f, text=self.text)
        return name
