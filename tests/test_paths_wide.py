"""Paths wider than a block of the path kernel (issue 37): in a medium each pixel takes its nearest segment,
and a wide path's segments are culled block by block before they are weighed (csrc/paths.c, cover_blocks and
seed_least), which must leave every pixel as the numpy twin, which weighs every segment everywhere, has it."""

import numpy as np
import pytest
from test_paths import path_painting

from strokefmt.render import render
from strokefmt.render.medium import MEDIA


@pytest.mark.parametrize("size, scale, paths", [(100.0, 1.5, 4), (300.0, 1.5, 4), (2000.0, 0.75, 2)],
                         ids=["radius-75px", "radius-225px", "radius-750px-culled"])
def test_a_wide_path_in_a_medium_is_the_numpy_twins(size, scale, paths):
    # (a path culls only where a point's radius is 512 px or more: csrc/paths.c, CULL_RADIUS)
    p = path_painting(n_paths=paths, points=7, seed=8, width=160, height=120, plain=0)
    p.strokes["size"] = size * np.random.default_rng(2).uniform(0.5, 1.0, len(p.strokes))
    w, h = int(160 * scale), int(120 * scale)
    fast = render(p, w, h, backend="compiled", medium=MEDIA["oil"])
    slow = render(p, w, h, backend="numpy", medium=MEDIA["oil"])
    assert np.abs(fast - slow).max() < 2e-4
    assert len(np.unique(fast[..., :3].reshape(-1, 3).round(3), axis=0)) > 200  # paint, not one flat colour
