"""Paths wider than a block of the path kernel (issue 37): in a medium each pixel takes its nearest segment,
and a wide path's segments are culled block by block before they are weighed (csrc/paths.c, cover_blocks and
seed_least), which must leave every pixel as the numpy twin, which weighs every segment everywhere, has it."""

import numpy as np
import pytest
from test_paths import path_painting

from strokefmt.render import render
from strokefmt.render.medium import MEDIA


@pytest.mark.parametrize("size", [100.0, 300.0], ids=["radius-75px", "radius-225px"])
def test_a_wide_path_in_a_medium_is_the_numpy_twins(size):
    p = path_painting(n_paths=4, points=7, seed=8, width=160, height=120, plain=0)
    p.strokes["size"] = size * np.random.default_rng(2).uniform(0.5, 1.0, len(p.strokes))
    fast = render(p, 240, 180, backend="compiled", medium=MEDIA["oil"])
    slow = render(p, 240, 180, backend="numpy", medium=MEDIA["oil"])
    assert np.abs(fast - slow).max() < 2e-4
    assert len(np.unique(fast[..., :3].reshape(-1, 3).round(3), axis=0)) > 500  # paint, not one flat colour
