"""Frame sequences: a printf pattern with one integer field names the files of
an animation ('frame-%04d.strokes').  Reading starts at the lowest number
that exists unless told otherwise, and runs without gaps; writing numbers
from 0 (spec 4.1)."""

from __future__ import annotations

import glob
import os
import re

from strokefmt.format.errors import StrokeError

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
