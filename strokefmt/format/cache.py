"""The user's strokefmt cache folder: brush libraries made on demand (strokefmt.methods.guo.library_cache).

``$STROKEFMT_CACHE``, else ``$XDG_CACHE_HOME/strokefmt``, else
``~/.cache/strokefmt`` (the XDG base directory convention).
"""

from __future__ import annotations

import os


def cache_root() -> str:
    """The strokefmt cache folder (not created)."""
    explicit = os.environ.get("STROKEFMT_CACHE")
    if explicit:
        return explicit
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "strokefmt")


def libraries_folder() -> str:
    """Where cached brush libraries live; strokes-render searches it after its other brush folders."""
    return os.path.join(cache_root(), "libraries")
