"""The compiled texture kernel against the numpy path."""

import numpy as np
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
