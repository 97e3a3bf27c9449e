"""Coverage-guided fuzzing of the parsers of what people type (`make fuzz`): colours, expressions of
strokes-select and strokes-map, and header JSON values.

The body is the suite's property test (tests/test_hostile_fuzz.py): each parser may fail only with its own error.
"""

import sys
from pathlib import Path

import atheris

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

with atheris.instrument_imports():
    from test_hostile_fuzz import typed_text_errors_only


def test_one_input(data: bytes) -> None:
    typed_text_errors_only(atheris.FuzzedDataProvider(data).ConsumeUnicodeNoSurrogates(4096))


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
