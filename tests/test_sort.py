"""strokes-sort."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.format.colorspace import hue, luminance
from strokefmt.ops.order import hilbert_index
from strokefmt_tools.sort import main


def sort(painting, *args):
    result = CliRunner().invoke(main, list(args), input=encode(painting.header, painting.strokes))
    assert result.exit_code == 0, result.stderr
    return decode(result.stdout_bytes)[1]


def test_sort_by_size_is_stable():
    p = make_painting(300)
    p.strokes["size"] = np.repeat([3, 1, 2], 100)
    r = sort(p, "--by", "size")
    assert r["size"].tolist() == [1] * 100 + [2] * 100 + [3] * 100
    assert r["x"][:100].tobytes() == p.strokes["x"][100:200].tobytes()  # equal keys keep their order
    r = sort(p, "--by", "size", "--reverse")
    assert r["size"].tolist() == [3] * 100 + [2] * 100 + [1] * 100
    assert r["x"][:100].tobytes() == p.strokes["x"][:100].tobytes()


@pytest.mark.parametrize("key", ["x", "y", "direction", "a"])
def test_sort_by_column(key):
    p = make_painting(100)
    assert np.all(np.diff(sort(p, "--by", key)[key]) >= 0)


def test_sort_by_several_keys():
    p = make_painting(200, extra=("class",))
    r = sort(p, "--by", "class,size")
    order = np.lexsort([p.strokes["size"], p.strokes["class"]])
    assert r.tobytes() == p.strokes[order].tobytes()


def test_luminance_and_hue():
    p = make_painting(100)
    r = sort(p, "--by", "luminance")
    assert np.all(np.diff(luminance(r["r"], r["g"], r["b"])) >= 0)
    r = sort(p, "--by", "hue")
    assert np.all(np.diff(hue(r["r"], r["g"], r["b"])) >= 0)
    assert hue(np.array([1, 0, 0, 1, 0.5]), np.array([0, 1, 0, 1, 0.5]), np.array([0, 0, 1, 0, 0.5])).tolist() == \
        [0, 120, 240, 60, 0]
    assert luminance(1, 1, 1) == pytest.approx(1.0)


def test_hilbert_order_visits_neighbours():
    side = 16
    yy, xx = np.mgrid[0:side, 0:side]
    d = hilbert_index(xx.ravel() + 0.5, yy.ravel() + 0.5, side, side, bits=4)
    assert sorted(d.tolist()) == list(range(side * side))
    order = np.argsort(d)
    steps = np.abs(np.diff(xx.ravel()[order])) + np.abs(np.diff(yy.ravel()[order]))
    assert (steps == 1).all()


def test_sort_by_position_is_spatially_coherent():
    p = make_painting(2000)
    r = sort(p, "--by", "position")
    jump = np.hypot(np.diff(r["x"]), np.diff(r["y"])).mean()
    before = np.hypot(np.diff(p.strokes["x"]), np.diff(p.strokes["y"])).mean()
    assert jump < before / 5


def test_unknown_key():
    p = make_painting(3)
    result = CliRunner().invoke(main, ["--by", "weight"], input=encode(p.header, p.strokes))
    assert result.exit_code == 2
    assert "cannot sort by 'weight'" in result.stderr


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.uint16, np.int32, np.int64])
@pytest.mark.parametrize("reverse", [False, True])
def test_stable_argsort_matches_numpy(dtype, reverse):
    from strokefmt.ops.order import stable_argsort
    rng = np.random.default_rng(2)
    if np.dtype(dtype).kind == "f":
        key = np.round(rng.normal(0, 10, 5000), 1).astype(dtype)
        key[:3] = [-0.0, 0.0, -0.0]
    else:
        info = np.iinfo(dtype)
        key = rng.integers(max(info.min, -50), min(info.max, 50), 5000).astype(dtype)
    expected = np.argsort(-key.astype(np.float64) if reverse else key, kind="stable")
    got = stable_argsort(key, reverse=reverse)
    assert np.array_equal(got, expected)
