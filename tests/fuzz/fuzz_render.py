"""Coverage-guided fuzzing of what a renderer does with a stream (`make fuzz`): brush tables, brush parameters,
canvases and values that the readers accept, drawn to a small image and to SVG.

Any exception other than StrokeError is a bug.  Seeds are the conformance files.
"""

import sys
from pathlib import Path

import atheris

with atheris.instrument_imports():
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.painting import Painting
    from strokefmt.format.stream import decode
    from strokefmt.render.compose import render
    from strokefmt.render.svg import painting_to_svg


def test_one_input(data: bytes) -> None:
    try:
        header, strokes = decode(data)
        painting = Painting(header, strokes[:2000])
        render(painting, 32, 24, max_pixels=10_000)
        painting_to_svg(painting, 32, 24)
    except StrokeError:
        pass


if __name__ == "__main__":
    corpus = Path(__file__).resolve().parents[2] / "spec" / "conformance"
    seeds = [str(corpus / "valid"), str(corpus / "invalid")]
    atheris.Setup(sys.argv + [a for a in seeds if a not in sys.argv], test_one_input)
    atheris.Fuzz()
