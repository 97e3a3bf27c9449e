"""strokefmt: a stroke-file format for painterly rendering, and operations on paintings.

A painting is an ordered list of brush strokes (Haeberli, "Paint By
Numbers", SIGGRAPH 1990).  This package reads and writes the strokefmt
stream (spec/FORMAT.md) in its binary and text encodings and implements the
operations the command-line tools expose.

The names below are imported on first use, so ``import strokefmt`` costs
nothing until something is used (tools in a pipeline start every time).
"""

from strokefmt._version import __version__

_EXPORTS = {
    "StrokeError": "format.errors", "Header": "format.schema", "Brush": "format.schema",
    "STANDARD_COLUMNS": "format.schema", "STANDARD_BRUSHES": "format.schema", "CORE_COLUMNS": "format.schema",
    "StrokeReader": "format.stream", "StrokeWriter": "format.stream", "encode": "format.stream",
    "decode": "format.stream",
    "Painting": "format.painting", "read_painting": "format.painting", "write_painting": "format.painting",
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
