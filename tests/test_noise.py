"""strokes-noise."""


import numpy as np
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.ops.noise import NoiseAmounts, Noiser
from strokefmt_tools.noise import main


def noise(painting, *args):
    result = CliRunner().invoke(main, list(args), input=encode(painting.header, painting.strokes))
    assert result.exit_code == 0, result.stderr
    return result.stdout_bytes


def test_each_attribute_gets_only_its_noise():
    p = make_painting(20000)
    r = decode(noise(p, "--direction", "10"))[1]
    d = r["direction"].astype(np.float64) - p.strokes["direction"]
    assert abs(d.std() - 10) < 0.3 and abs(d.mean()) < 0.3
    for col in ("x", "y", "r", "g", "b", "a", "size", "shape"):
        assert r[col].tobytes() == p.strokes[col].tobytes()
    r = decode(noise(p, "--position", "3", "--distribution", "uniform"))[1]
    dx = r["x"].astype(np.float64) - p.strokes["x"]
    assert np.abs(dx).max() <= 3.0001 and abs(dx.std() - 3 / np.sqrt(3)) < 0.05
    assert r["direction"].tobytes() == p.strokes["direction"].tobytes()


def test_colour_and_alpha_stay_in_range():
    p = make_painting(5000)
    r = decode(noise(p, "--color", "0.5", "--alpha", "0.5", "--size", "2"))[1]
    for c in "rgba":
        assert r[c].min() >= 0 and r[c].max() <= 1
    assert r["size"].min() >= 0
    assert (r["size"] == 0).any()  # clipped, never negative


def test_same_seed_same_bytes():
    p = make_painting(100)
    a = noise(p, "--position", "2", "--seed", "5")
    assert a == noise(p, "--position", "2", "--seed", "5")
    assert a != noise(p, "--position", "2", "--seed", "6")


def test_noise_does_not_depend_on_chunking():
    p = make_painting(3000)
    n1 = Noiser(p.header, NoiseAmounts(position=2, color=0.1, direction=5), seed=1)
    n2 = Noiser(p.header, NoiseAmounts(position=2, color=0.1, direction=5), seed=1)
    whole = n1(p.strokes)
    parts = np.concatenate([n2(p.strokes[a:b]) for a, b in ((0, 1), (1, 1500), (1500, 3000))])
    assert whole.tobytes() == parts.tobytes()


def test_negative_amount_is_refused():
    p = make_painting(3)
    result = CliRunner().invoke(main, ["--size", "-1"], input=encode(p.header, p.strokes))
    assert result.exit_code == 2 and "--size amount must be a finite number >= 0" in result.stderr


def test_unknown_columns_pass_through():
    p = make_painting(50, extra=("x_custom", "class"))
    r = decode(noise(p, "--position", "1", "--color", "0.1"))[1]
    assert r["x_custom"].tobytes() == p.strokes["x_custom"].tobytes()
    assert r["class"].tobytes() == p.strokes["class"].tobytes()
