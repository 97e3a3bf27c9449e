"""Where a stroke file's brushes may come from (spec 12, "Security"): paths inside the brush folders only.

A painting is a file people download and share, and a brush library's
index.json likewise: a path they name is looked up inside the brush
folders (``--brushes``, the stroke file's own folder, the library cache)
and nowhere else.
"""

from __future__ import annotations

import os

from strokefmt.format.errors import StrokeError


def resolve_brush(name: str, path, folders) -> str | None:
    """The file of texture brush ``name`` (brush-table ``path``) inside one of ``folders``, or None.

    A stroke file is untrusted (spec 12, "Security"): its paths are looked
    up inside the brush folders and nowhere else.  Absolute paths, ``..``
    and paths that leave a folder through a symbolic link are refused,
    and the current directory is never searched.

    Raises
    ------
    StrokeError
        'security' for a path that names a file outside the brush folders.
    """
    relative = []
    if path:
        relative.append(confined_relative(path, f"texture brush {name!r}"))
    relative += [confined_relative(name + ext, f"texture brush {name!r}") for ext in (".png", ".tif", ".exr", ".jpg")]
    for folder in folders:
        root = os.path.realpath(folder)
        for rel in relative:
            candidate = os.path.realpath(os.path.join(root, rel))
            if os.path.commonpath([root, candidate]) != root:
                raise StrokeError("security", f"texture brush {name!r}: {rel!r} leads out of the brush folder "
                                              f"{folder!r} (through a symbolic link)")
            if os.path.isfile(candidate):
                return candidate
    return None


def confined_relative(path, what: str) -> str:
    """``path`` checked to be a relative path with ``/`` separators and no ``..``: returned normalised."""
    if not isinstance(path, str) or not path or "\0" in path or "\\" in path:
        raise StrokeError("security", f"{what}: path {path!r} is not a relative path with / separators")
    if path.startswith("/") or os.path.isabs(path) or ".." in path.split("/"):
        raise StrokeError("security", f"{what}: path {path!r} leaves the brush folders (absolute or with ..); "
                                      "brush paths are relative to a --brushes folder or the stroke file's folder")
    return os.path.normpath(path)
