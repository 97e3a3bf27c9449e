"""strokes-recolor."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.imaging.imageio import write_image
from strokefmt_tools.recolor import main


@pytest.fixture
def image(tmp_path):
    """Left half red, right half blue; luminance ramps down the rows."""
    img = np.zeros((50, 100, 4), np.float32)
    img[:, :50, 0] = 1
    img[:, 50:, 2] = 1
    img[..., 1] = np.linspace(0, 1, 50)[:, None]
    img[..., 3] = 1
    path = tmp_path / "img.png"
    write_image(str(path), img, blend="srgb")
    return str(path)


def run(args, painting):
    result = CliRunner().invoke(main, args, input=encode(painting.header, painting.strokes))
    assert result.exit_code == 0, result.stderr
    return decode(result.stdout_bytes)


def test_colour_from_the_image_under_each_stroke(image):
    p = make_painting(200, width=200, height=100)  # the image is stretched over the canvas
    h, r = run([image], p)
    left = (r["x"] < 95) & (r["x"] > 5)
    right = (r["x"] > 105) & (r["x"] < 195)
    assert np.allclose(r["r"][left], 1, atol=0.01) and np.allclose(r["b"][left], 0, atol=0.01)
    assert np.allclose(r["b"][right], 1, atol=0.01) and np.allclose(r["r"][right], 0, atol=0.01)
    assert np.allclose(r["g"], np.clip((r["y"] / 2 - 0.5) / 49, 0, 1), atol=0.03)
    for col in ("x", "y", "size", "direction", "shape"):
        assert r[col].tobytes() == p.strokes[col].tobytes()
    assert h.history[-1].startswith("strokes-recolor ")


def test_size_and_direction(image, tmp_path):
    p = make_painting(300, width=200, height=100)
    h, r = run(["--no-color", "--size", "g", "--size-range", "2,10", image], p)
    assert r["r"].tobytes() == p.strokes["r"].tobytes()
    assert r["size"].min() >= 2 and r["size"].max() <= 10
    assert np.corrcoef(r["size"], r["y"])[0, 1] > 0.95
    halves = np.zeros((50, 100, 3), np.float32)
    halves[:, :50, 0] = 1
    halves[:, 50:, 2] = 1
    write_image(str(tmp_path / "halves.png"), np.dstack([halves, np.ones((50, 100, 1))]), blend="srgb")
    h, r = run(["--no-color", "--direction", "gradient", str(tmp_path / "halves.png")], p)
    # the red/blue border is a vertical edge in luminance (0.3 vs 0.11): strokes near it run vertically
    near = np.abs(r["x"] - 100) < 4
    assert near.sum() > 3
    assert np.all(np.abs((r["direction"][near] - 90 + 90) % 180 - 90) < 15)


def test_bad_image(tmp_path):
    p = make_painting(5)
    result = CliRunner().invoke(main, [str(tmp_path / "none.png")], input=encode(p.header, p.strokes))
    assert result.exit_code == 1 and "no such file" in result.stderr
