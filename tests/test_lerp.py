"""strokes-lerp."""

import numpy as np
import pytest
from click.testing import CliRunner

from conftest import make_painting
from strokefmt import decode, encode
from strokefmt.lerp import lerp
from strokefmt_tools.lerp import main


@pytest.fixture
def ab(tmp_path):
    a, b = make_painting(100, seed=1), make_painting(100, seed=2)
    pa, pb = tmp_path / "a.strokes", tmp_path / "b.strokes"
    pa.write_bytes(encode(a.header, a.strokes))
    pb.write_bytes(encode(b.header, b.strokes))
    return a, b, str(pa), str(pb)


def test_ends_are_the_paintings(ab):
    a, b, pa, pb = ab
    for t, p in ((0, a), (1, b)):
        r = decode(CliRunner().invoke(main, [pa, pb, "--t", str(t)]).stdout_bytes)[1]
        assert r.tobytes() == p.strokes.tobytes()


def test_halfway_and_shorter_arc(ab):
    a, b, _, _ = ab
    a.strokes["direction"][:3] = [350, 10, 90]
    b.strokes["direction"][:3] = [10, 350, 270]
    m = lerp(a, b, 0.5).strokes
    assert np.allclose(m["x"], (a.strokes["x"].astype(float) + b.strokes["x"]) / 2, atol=1e-4)
    assert np.allclose(m["direction"][:2] % 360, [0, 0], atol=1e-4)
    assert m["direction"][2] % 360 in (0, 180)  # opposite directions: either arc is shortest
    q = lerp(a, b, 0.25).strokes
    assert np.allclose(q["direction"][0], 355)


def test_extrapolation_keeps_colours_in_range(ab):
    a, b, _, _ = ab
    for t in (-3, 4):
        m = lerp(a, b, t).strokes
        for c in "rgba":
            assert m[c].min() >= 0 and m[c].max() <= 1
        assert m["size"].min() >= 0
    m = lerp(a, b, 2).strokes
    expected = np.clip(2 * b.strokes["size"].astype(float) - a.strokes["size"], 0, None)
    assert np.allclose(m["size"], expected, atol=1e-4)


def test_integer_columns_switch_at_half(ab):
    a, b, _, _ = ab
    assert lerp(a, b, 0.49).strokes["shape"].tobytes() == a.strokes["shape"].tobytes()
    assert lerp(a, b, 0.5).strokes["shape"].tobytes() == b.strokes["shape"].tobytes()


def test_frames(ab, tmp_path):
    a, b, pa, pb = ab
    pattern = str(tmp_path / "f-%03d.strokes")
    result = CliRunner().invoke(main, [pa, pb, "--frames", "5", "-o", pattern])
    assert result.exit_code == 0, result.stderr
    frames = [decode((tmp_path / f"f-{i:03d}.strokes").read_bytes())[1] for i in range(5)]
    assert frames[0].tobytes() == a.strokes.tobytes() and frames[4].tobytes() == b.strokes.tobytes()
    xs = np.array([f["x"][7] for f in frames], np.float64)
    assert np.allclose(np.diff(xs), (xs[-1] - xs[0]) / 4, atol=1e-3)  # a straight, even path


def test_errors(ab, tmp_path):
    a, b, pa, pb = ab
    c = make_painting(99)
    pc = tmp_path / "c.strokes"
    pc.write_bytes(encode(c.header, c.strokes))
    result = CliRunner().invoke(main, [pa, str(pc), "--t", "0.5"])
    assert result.exit_code == 1 and "have 100 and 99 strokes" in result.stderr
    result = CliRunner().invoke(main, [pa, pb, "--frames", "3", "-o", "frame.strokes"])
    assert result.exit_code == 2 and "is not a pattern with one %d" in result.stderr
    result = CliRunner().invoke(main, [pa, pb])
    assert result.exit_code == 2 and "give exactly one of --t T or --frames N" in result.stderr
