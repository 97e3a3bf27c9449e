"""The compiled texture kernel against the numpy path."""

import numpy as np
import pytest
from conftest import make_painting, with_mark_brushes

from strokefmt.render import render


def test_compiled_textures_equal_numpy(tmp_path):
    rng = np.random.default_rng(0)
    p = make_painting(400, seed=3, width=200, height=150)
    bristle, mark = with_mark_brushes(p, tmp_path, rng)
    p.strokes["shape"] = rng.choice([bristle, mark, 0], len(p.strokes))  # textures between plain circles
    a = render(p, 300, 225, backend="compiled", brush_folders=(str(tmp_path),))
    b = render(p, 300, 225, backend="numpy", brush_folders=(str(tmp_path),))
    assert np.abs(a - b).max() < 1e-5  # measured here: 1.8e-7
    assert (a[..., 3] > 0).mean() > 0.5


@pytest.mark.parametrize("backend", ["compiled", "numpy"])
@pytest.mark.parametrize("path", [False, True])
def test_a_colour_brush_keeps_its_colour_to_its_soft_edge(tmp_path, backend, path):
    """A red mark in a border of transparent black texels, stamped 60 times its size (and along a path): its
    colour is filtered premultiplied, so where its edge fades the paint is still the mark's red times the
    stroke's colour, never darkened by the black of the texels past it."""
    from strokefmt import Header, Painting
    from strokefmt.format.schema import Brush, default_columns
    from strokefmt.imaging.imageio import write_image
    rgba = np.zeros((4, 6, 4), np.float32)
    rgba[1:3, 1:5] = (1.0, 0.25, 0.0, 1.0)
    write_image(str(tmp_path / "red.png"), rgba, blend="srgb")
    extra = ["thinness", "vertex"] if path else ["thinness"]
    header = Header(columns=default_columns(extra), width=100, height=100, brushes=[Brush("texture:red",
                                                                                          {"path": "red.png"})])
    header.background = (1.0, 1.0, 1.0, 0.0)
    s = np.zeros(2 if path else 1, header.dtype)
    s["x"], s["y"], s["size"], s["thinness"], s["a"] = [30, 70] if path else 50, 50, 80, 0.2, 1.0
    s["r"], s["g"], s["b"] = 0.8, 0.8, 0.8
    if path:
        s["vertex"] = [0, 1]
    out = render(Painting(header, s), 200, 200, backend=backend, brush_folders=(str(tmp_path),), blend="srgb")
    alpha = out[..., 3]
    edge = (alpha > 0.05) & (alpha < 0.95)
    assert edge.sum() > 200
    straight = out[edge][:, :3] / alpha[edge][:, None]
    assert np.abs(straight - [0.8, 0.2, 0.0]).max() < 2e-3


@pytest.mark.parametrize("blend", ["srgb", "linear"])
def test_a_half_transparent_brush_paints_its_files_colour(tmp_path, blend):
    """A brush file of orange at alpha 0.5 over its whole image: the stroke's paint is the file's orange (times
    the stroke's colour) at half its alpha, not the orange darkened by its alpha once more."""
    from strokefmt.format.colorspace import srgb_to_linear
    from strokefmt.format.schema import Brush
    from strokefmt.imaging.imageio import write_image
    write_image(str(tmp_path / "half.png"), np.tile(np.float32([0.5, 0.25, 0.0, 0.5]), (8, 8, 1)), blend="srgb")
    p = make_painting(1, seed=1, width=100, height=100)
    p.header.brushes = [Brush("texture:half", {"path": "half.png"})]
    p.header.background = (1.0, 1.0, 1.0, 0.0)
    s = p.strokes
    s["x"], s["y"], s["size"], s["direction"], s["shape"], s["a"] = 50, 50, 90, 0, 0, 1.0
    s["r"], s["g"], s["b"] = 1.0, 1.0, 1.0
    for backend in ("compiled", "numpy"):
        out = render(p, 100, 100, backend=backend, brush_folders=(str(tmp_path),), blend=blend)[50, 50]
        orange = np.array([1.0, 0.5, 0.0]) if blend == "srgb" else srgb_to_linear(np.array([1.0, 0.5, 0.0]))
        assert abs(out[3] - 0.5) < 2e-3 and np.abs(out[:3] / out[3] - orange).max() < 4e-3, (backend, out)
