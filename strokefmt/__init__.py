"""strokefmt: a stroke-file format for painterly rendering, and operations on paintings.

A painting is an ordered list of brush strokes (Haeberli, "Paint By
Numbers", SIGGRAPH 1990).  This package reads and writes the strokefmt
stream (spec/FORMAT.md) in its binary and text encodings and implements the
operations the command-line tools expose.

The names below are imported on first use, so ``import strokefmt`` costs
nothing until something is used (tools in a pipeline start every time).
"""

from ._version import __version__

_EXPORTS = {
    "StrokeError": "errors", "Header": "schema", "Brush": "schema",
    "STANDARD_COLUMNS": "schema", "STANDARD_BRUSHES": "schema", "CORE_COLUMNS": "schema",
    "StrokeReader": "stream", "StrokeWriter": "stream", "encode": "stream", "decode": "stream",
    "Painting": "painting", "read_painting": "painting", "write_painting": "painting",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'strokefmt' has no attribute {name!r}")
    import importlib
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value
