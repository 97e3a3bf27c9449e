"""strokes-grid."""

import numpy as np
from click.testing import CliRunner

from strokefmt import decode
from strokefmt_tools.grid import main


def grid(*args):
    result = CliRunner().invoke(main, list(args))
    assert result.exit_code == 0, result.stderr
    return decode(result.stdout_bytes)


def test_regular_grid():
    h, r = grid("--canvas", "40x20", "--spacing", "10")
    assert (h.width, h.height) == (40, 20) and len(r) == 8
    assert r["x"].tolist() == [5, 15, 25, 35] * 2 and r["y"].tolist() == [5] * 4 + [15] * 4
    assert (r["size"] == 15).all() and (r["a"] == 1).all()
    assert h.history == ["strokes-grid --canvas 40x20 --spacing 10"]


def test_jitter_is_seeded_and_bounded():
    _, a = grid("--canvas", "100x100", "--spacing", "10", "--jitter", "1", "--seed", "3")
    _, b = grid("--canvas", "100x100", "--spacing", "10", "--jitter", "1", "--seed", "3")
    _, c = grid("--canvas", "100x100", "--spacing", "10", "--jitter", "1", "--seed", "4")
    assert a.tobytes() == b.tobytes() != c.tobytes()
    cx = (np.arange(100) % 10 + 0.5) * 10
    assert np.abs(a["x"] - cx).max() <= 5


def test_options():
    h, r = grid("--canvas", "30x30", "--spacing", "10", "--shape", "rect", "--color", "1,0,0", "--direction",
                "45", "--size", "3", "--ids", "--units", "mm")
    assert h.units == "mm" and h.names[-1] == "id" and r["id"].tolist() == list(range(9))
    assert {h.brush_names[s] for s in r["shape"]} == {"rect"}
    assert (r["r"] == 1).all() and (r["g"] == 0).all() and (r["direction"] == 45).all()


def test_bad_canvas():
    result = CliRunner().invoke(main, ["--canvas", "40", "--spacing", "10"])
    assert result.exit_code == 2 and "expected 2 numbers separated by 'x'" in result.stderr
    result = CliRunner().invoke(main, ["--canvas", "40x20", "--spacing", "0"])
    assert result.exit_code == 2 and "--spacing" in result.stderr and "0<x" in result.stderr
    result = CliRunner().invoke(main, ["--canvas", "40x20", "--spacing", "1", "--shape", "blob"])
    assert result.exit_code == 1 and "brush 'blob' is not in the brush table" in result.stderr
