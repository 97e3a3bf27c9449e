"""A whole painting in memory: a header and a record array of strokes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import Header, default_columns, default_type, dtype_for
from strokefmt.format.stream import StrokeReader, StrokeWriter, open_input


@dataclass
class Painting:
    """An ordered list of strokes (Haeberli 1990) with its header.

    Attributes
    ----------
    header : Header
    strokes : numpy structured array
        One record per stroke, fields named as ``header.columns``; painted in
        order, later strokes over earlier ones.
    """

    header: Header
    strokes: np.ndarray

    def __len__(self) -> int:
        return len(self.strokes)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.strokes[name]

    @classmethod
    def empty(cls, width: float, height: float, *, units: str = "px", extra_columns=(), n: int = 0,
              **header_fields) -> "Painting":
        """A painting of ``n`` zeroed strokes with the core (and ``extra``) columns."""
        header = Header(columns=default_columns(extra_columns), width=width, height=height, units=units,
                        **header_fields)
        header.validate()
        strokes = np.zeros(n, header.dtype)
        if n:
            strokes["a"] = 1
        return cls(header, strokes)

    def with_column(self, name: str, values=None, typ: str | None = None) -> "Painting":
        """Return the painting with column ``name`` added (or kept), set to ``values``."""
        if name in self.header.names:
            if values is not None:
                self.strokes[name] = values
            return self
        header = self.header.copy()
        header.columns.append((name, typ or default_type(name)))
        header.validate()
        strokes = np.zeros(len(self.strokes), header.dtype)
        for field in self.header.names:
            strokes[field] = self.strokes[field]
        if values is not None:
            strokes[name] = values
        return Painting(header, strokes)


def read_painting(path_or_file, name: str | None = None, *, validate: bool = True) -> Painting:
    """Read a whole painting from a path (``'-'``: stdin) or a binary file.

    Raises
    ------
    StrokeError
        For any problem of the stream; ``error.source`` names the file.
    """
    if isinstance(path_or_file, (str, type(None))):
        f, label = open_input(path_or_file)
        try:
            reader = StrokeReader(f, label, validate=validate)
            return Painting(reader.header, reader.read_all())
        finally:
            if path_or_file not in (None, "-"):
                f.close()
    reader = StrokeReader(path_or_file, name or getattr(path_or_file, "name", "<input>"), validate=validate)
    return Painting(reader.header, reader.read_all())


def write_painting(painting: Painting, file, *, text: bool = False) -> None:
    """Write ``painting`` to an open binary file in one encoding."""
    if painting.strokes.dtype != dtype_for(painting.header.columns):
        raise StrokeError("usage", "the strokes' dtype does not match the header's columns")
    with StrokeWriter(file, painting.header, text=text) as writer:
        writer.write(painting.strokes)
