"""Coverage-guided fuzzing of the parsers of what people type (`make fuzz`): colours, expressions of
strokes-select and strokes-map, and header JSON values.

A colour may only raise ValueError, an expression and a JSON value only StrokeError or ValueError.
"""

import sys

import atheris

with atheris.instrument_imports():
    from strokefmt.format.colour_names import parse_colour
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.values import read_json
    from strokefmt.ops.expr import Expression, parse_assignment


def test_one_input(data: bytes) -> None:
    text = atheris.FuzzedDataProvider(data).ConsumeUnicodeNoSurrogates(4096)
    try:
        parse_colour(text)
    except ValueError:
        pass
    for parse in (Expression, parse_assignment):
        try:
            parse(text)
        except StrokeError:
            pass
    try:
        read_json(text)
    except ValueError:
        pass


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
