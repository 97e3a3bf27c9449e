"""Errors raised by the strokefmt library.

Every error carries a stable ``code`` (a short kebab-case string) so tools and
conformance tests can match on it, and a message meant for a person.  The
codes are listed in ``spec/FORMAT.md`` ("Error codes"); they never change
meaning once published.
"""

from __future__ import annotations

#: Every stable error code and its one-line meaning.
CODES = {
    "bad-magic": "the first bytes are neither a binary nor a text stroke stream",
    "empty": "the input is empty",
    "truncated": "the stream ends before its end marker",
    "version": "the stream's major version is newer than this reader's",
    "header": "the header is malformed",
    "column": "the column schema is invalid (missing core column, duplicate, bad type)",
    "limit": "a size in the stream exceeds the format's limits",
    "corrupt": "the data do not match what the header declares",
    "shape": "a stroke names a brush that is not in the brush table",
    "value": "a value is not allowed (NaN, infinity, negative size, alpha out of range)",
    "syntax": "a line of the text encoding cannot be parsed",
    "count": "the end marker's stroke count does not match the strokes read",
    "member": "a concatenated stream does not match the first one",
    "expression": "an expression cannot be parsed or evaluated",
    "mismatch": "two paintings cannot be combined",
    "io": "a file cannot be opened, read or written",
    "security": "a stroke file or brush library names a file outside its brush folders",
    "usage": "a request is invalid (bad option value, bad argument)",
}


class StrokeError(Exception):
    """An error in stroke data or in a request made of the library.

    Parameters
    ----------
    code : str
        One of the keys of :data:`CODES`.
    message : str
        What is wrong, for a person; it should say what to do where possible.
    source : str, optional
        The file (or ``"<stdin>"``) the error was found in, if known.
    stroke : int, optional
        Index (from 0) of the offending stroke in the stream, if one.
    option : str, optional
        The setting that would change the outcome, by its long option's name
        without dashes (``"max-pixels"``, ``"curves"``).  The library names no
        command-line flag in its messages; a tool that has that option adds it.
    """

    def __init__(self, code: str, message: str, source: str | None = None, *, stroke: int | None = None,
                 option: str | None = None):
        if code not in CODES:
            raise ValueError(f"unknown strokefmt error code {code!r}")
        super().__init__(message)
        self.code = code
        self.message = message
        self.source = source
        self.stroke = stroke  # index in the stream of the offending stroke, if one
        self.option = option

    def __str__(self) -> str:
        if self.source:
            return f"{self.source}: {self.message}"
        return self.message

    def with_source(self, source: str) -> "StrokeError":
        """Return this error, naming ``source`` if it names no file yet."""
        if self.source is None:
            self.source = source
        return self
