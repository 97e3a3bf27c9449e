"""Coverage-guided fuzzing of both readers with atheris (`make fuzz`).

Any exception other than StrokeError is a bug; so is a hang (atheris's
-timeout) or an allocation beyond -rss_limit_mb.  Seeds are the
conformance files.
"""

import sys
from pathlib import Path

import atheris

with atheris.instrument_imports():
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.stream import decode


def test_one_input(data: bytes) -> None:
    try:
        decode(data)
    except StrokeError:
        pass


if __name__ == "__main__":
    corpus = Path(__file__).resolve().parents[2] / "spec" / "conformance"
    seeds = [str(corpus / "valid"), str(corpus / "invalid")]
    atheris.Setup(sys.argv + [a for a in seeds if a not in sys.argv], test_one_input)
    atheris.Fuzz()
