"""The medium's light from first principles (issue 39): a mound of paint lit from the upper left, as
docs/MEDIUM.md says, is lighter on its upper-left slope and darker on its lower-right one, in the compiled
light and in its numpy twin alike (the twin test cannot see an error both share: flipping the light's vertical
component passed the whole suite before)."""

import numpy as np
import pytest

from strokefmt.render.impasto import PaintLayer, finish
from strokefmt.render.medium import Medium

SIDE, CENTRE = 121, 60


def _lit(light: float, compiled: bool) -> np.ndarray:
    """A flat grey canvas over a round mound of paint (10 px high, sigma 15 px), lit from ``light`` degrees."""
    canvas = np.zeros((SIDE, SIDE, 4), np.float32)
    canvas[..., :3], canvas[..., 3] = 0.5, 1.0
    layer = PaintLayer.over(Medium(light=light, gloss=0.0, weave=0.0, relief=0.3), SIDE, SIDE, (0, 0), 1.0, SIDE)
    yy, xx = np.mgrid[0:SIDE, 0:SIDE] - CENTRE
    layer.height[:] = (10 * np.exp(-(xx ** 2 + yy ** 2) / (2 * 15.0 ** 2))).astype(np.float32)
    finish(canvas, layer, compiled=compiled)
    return canvas[..., 0]


@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "numpy"])
def test_a_mound_lit_from_the_upper_left_is_light_on_that_side(compiled):
    lit = _lit(135.0, compiled)
    k = 12  # pixels from the top of the mound, on its steep slopes
    upper_left, lower_right = lit[CENTRE - k, CENTRE - k], lit[CENTRE + k, CENTRE + k]
    assert upper_left > 0.5 + 0.02 and lower_right < 0.5 - 0.02
    assert lit[CENTRE, CENTRE - k] > lit[CENTRE, CENTRE + k]  # left lighter than right
    assert lit[CENTRE - k, CENTRE] > lit[CENTRE + k, CENTRE]  # top (smaller y: up as displayed) lighter than bottom
    # the slopes across the light are lit as flat paint is: upper right and lower left alike
    assert abs(lit[CENTRE - k, CENTRE + k] - lit[CENTRE + k, CENTRE - k]) < 1e-3
    assert abs(lit[0, 0] - 0.5) < 1e-3  # flat paint keeps its colour


@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "numpy"])
def test_the_light_turns_with_its_angle(compiled):
    # from the lower right (315 degrees, counter-clockwise from +x as displayed) the mound is lit the other way
    lit = _lit(315.0, compiled)
    k = 12
    assert lit[CENTRE + k, CENTRE + k] > 0.52 and lit[CENTRE - k, CENTRE - k] < 0.48
    # from the top (90 degrees): the upper slope lighter, left and right alike
    top = _lit(90.0, compiled)
    assert top[CENTRE - k, CENTRE] > 0.52 and top[CENTRE + k, CENTRE] < 0.48
    assert abs(top[CENTRE, CENTRE - k] - top[CENTRE, CENTRE + k]) < 1e-3
