"""Every brush against a reference render kept in tests/reference/ (made once by
``python tests/test_reference_renders.py``, then only compared), oiiotool-style: a
render fails if more than 0.5 % of its pixels are off by more than 3 levels of 255."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from conftest import make_painting  # noqa: E402

from strokefmt import Brush  # noqa: E402
from strokefmt.imaging.imageio import encode_pixels, read_image, write_image  # noqa: E402
from strokefmt.render import render  # noqa: E402

REFERENCE = Path(__file__).resolve().parent / "reference"
BRUSHES = ["circle", "ellipse", "rect", "line", "points", "polygon", "curve", "cone", "legacy", "curved",
           "texture:bristle", "texture:dab"]


def painting(brush):
    p = make_painting(40, seed=21, width=96, height=64, extra=("thinness", "bend"))
    p.strokes["size"] = np.linspace(6, 30, 40)
    p.strokes["thinness"] = np.linspace(0, 0.9, 40)
    p.strokes["bend"] = np.linspace(0, 1.5, 40)
    if brush.startswith("texture:"):
        p.header.brushes = [Brush(brush, {"path": "x.png"})]
        p.strokes["shape"] = 0
    else:
        p.strokes["shape"] = p.header.brush_index(brush)
    return p


def draw(brush):
    return encode_pixels(render(painting(brush), 192, 128), "linear", "uint8")


@pytest.mark.parametrize("brush", BRUSHES)
def test_reference(brush):
    expected = read_image(str(REFERENCE / f"{brush.replace(':', '-')}.png"))
    got = draw(brush)
    off = np.abs(np.round(got * 255) - np.round(expected * 255)).max(axis=2) > 3
    assert off.mean() <= 0.005, f"{off.mean():.2%} of pixels differ from the reference"


if __name__ == "__main__":
    REFERENCE.mkdir(exist_ok=True)
    for b in BRUSHES:
        path = REFERENCE / f"{b.replace(':', '-')}.png"
        if path.exists():
            continue  # references are made once, never regenerated
        img = draw(b)
        write_image(str(path), img, blend="srgb")
        print("wrote", path)
