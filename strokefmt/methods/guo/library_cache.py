"""Brush libraries made from example paintings on demand, kept in the user's cache.

Guo et al.'s method paints with the example painting's own brushes (section
2, "Brush library"), so ``img2strokes --method guo --example PAINTING``
without ``--library`` cuts the painting's library itself, as
``strokes-brushes PAINTING`` would with its defaults, and keeps it under
the cache folder (``$STROKEFMT_CACHE``, else ``$XDG_CACHE_HOME/strokefmt``,
else ``~/.cache/strokefmt``), in ``libraries/KEY/``, KEY a hash of the
painting's bytes and the extraction settings.  The painting's brush table
names ``KEY/NAME.png``; strokes-render looks in the library cache as one of
its brush folders, so the pipe needs no ``--brushes``.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile

from strokefmt.format.cache import libraries_folder

#: Changes when the extraction would give other brushes for the same painting.
EXTRACTION_VERSION = "guo-extract-1 per_class=24 classes=5 variants=2"


def library_key(example_path: str, seed: int) -> str:
    """The cache key of the library of the painting in ``example_path`` with ``seed``.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    digest = hashlib.sha256(f"{EXTRACTION_VERSION} seed={seed}\n".encode())
    with open(example_path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()[:20]


def library_for_example(example_path: str, image, seed: int = 0):
    """The brush library of the example painting, made once and then read from the cache.

    Parameters
    ----------
    example_path : str
        The painting's file (its bytes make the key).
    image : (h, w, 3) float array
        The painting, as loaded.
    seed : int

    Returns
    -------
    (Library, str)
        The library, and the prefix its brushes' paths take in a brush
        table (``KEY/``), relative to :func:`libraries_folder`.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, section 2.
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo import brushes
    from strokefmt.methods.guo.library_files import read_library

    key = library_key(example_path, seed)
    folder = os.path.join(libraries_folder(), key)
    if not os.path.isfile(os.path.join(folder, "index.json")):
        try:
            library = brushes.with_variants(brushes.extract(image), 2, seed)
        except StrokeError as exc:
            raise StrokeError(exc.code, exc.message + " (give a brush library, or make one with "
                                                      "strokes-brushes)", exc.source or example_path) from None
        _write_once(folder, library)
    return read_library(folder), key + "/"


def _write_once(folder: str, library) -> None:
    """Write the library to a folder of its own, then rename it into place (two painters at once under
    ``make -j`` both succeed; the first rename wins)."""
    from strokefmt.methods.guo.library_files import write_library

    parent = os.path.dirname(folder)
    os.makedirs(parent, exist_ok=True)
    work = tempfile.mkdtemp(prefix=".library.", dir=parent)
    try:
        write_library(work, library)
        try:
            os.rename(work, folder)
        except OSError:
            if not os.path.isfile(os.path.join(folder, "index.json")):
                raise
    finally:
        if os.path.isdir(work):
            shutil.rmtree(work, ignore_errors=True)
