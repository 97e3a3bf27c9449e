"""The compiled texture kernel against the numpy path."""

import numpy as np
from conftest import make_painting

from strokefmt.format.schema import Brush
from strokefmt.render import render


def test_compiled_textures_equal_numpy(tmp_path):
    from strokefmt.imaging.imageio import write_image
    rng = np.random.default_rng(0)
    rgba = np.dstack([rng.random((12, 40, 3)), np.clip(rng.random((12, 40)) * 1.5, 0, 1)]).astype(np.float32)
    write_image(str(tmp_path / "mark.png"), np.dstack([rgba[..., :3] * rgba[..., 3:], rgba[..., 3:]]), blend="srgb")
    p = make_painting(400, seed=3, width=200, height=150)
    p.header.brushes += [Brush("texture:bristle", {"path": "bristle.png"}), Brush("texture:mark", {"path": "mark.png"})]
    p.header.validate()
    n = len(p.header.brushes)
    p.strokes["shape"] = rng.choice([n - 2, n - 1, 0], len(p.strokes))  # textures between plain circles
    a = render(p, 300, 225, backend="compiled", brush_folders=(str(tmp_path),))
    b = render(p, 300, 225, backend="numpy", brush_folders=(str(tmp_path),))
    assert np.abs(a - b).max() < 1e-5  # measured here: 1.8e-7
    assert (a[..., 3] > 0).mean() > 0.5
