"""strokes-lerp."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.ops.lerp import lerp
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
    curve = a.header.brush_index("curve")  # a 360-degree brush: only a whole turn leaves it as it was
    a.strokes["shape"][:3] = b.strokes["shape"][:3] = curve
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
    result = CliRunner().invoke(main, [pa, pb, "--frames", "5", "--match", "order", "-o", pattern])
    assert result.exit_code == 0, result.stderr
    frames = [decode((tmp_path / f"f-{i:03d}.strokes").read_bytes())[1] for i in range(5)]
    assert frames[0].tobytes() == a.strokes.tobytes() and frames[4].tobytes() == b.strokes.tobytes()
    xs = np.array([f["x"][7] for f in frames], np.float64)
    assert np.allclose(np.diff(xs), (xs[-1] - xs[0]) / 4, atol=1e-3)  # a straight, even path


def test_errors(ab, tmp_path):
    a, b, pa, pb = ab
    c = make_painting(99, width=320)
    pc = tmp_path / "c.strokes"
    pc.write_bytes(encode(c.header, c.strokes))
    result = CliRunner().invoke(main, [pa, str(pc), "--t", "0.5"])
    assert result.exit_code == 1 and "canvases differ (640x400 px and 320x400 px)" in result.stderr
    result = CliRunner().invoke(main, [pa, pb, "--t", "0.5", "--match", "id"])
    assert result.exit_code == 2 and "matching by id needs an 'id' column in both paintings" in result.stderr
    result = CliRunner().invoke(main, [pa, pb, "--frames", "3", "-o", "frame.strokes"])
    assert result.exit_code == 2 and "is not a pattern with one %d" in result.stderr
    result = CliRunner().invoke(main, [pa, pb])
    assert result.exit_code == 2 and "give exactly one of --t T or --frames N" in result.stderr


def shuffled_copy(a, seed=3, jitter=0.5):
    """B: A's strokes in another order, each moved a little."""
    from strokefmt.format.painting import Painting
    rng = np.random.default_rng(seed)
    perm = rng.permutation(len(a))
    s = a.strokes[perm].copy()
    s["x"] += rng.uniform(-jitter, jitter, len(s))
    s["y"] += rng.uniform(-jitter, jitter, len(s))
    return Painting(a.header, s), perm


@pytest.mark.parametrize("n, method", [(500, "exact"), (20000, "bucket")])
def test_assignment_finds_the_moved_strokes(n, method):
    from strokefmt.ops.match import match
    a = make_painting(n, seed=5, width=2000, height=1500)
    b, perm = shuffled_copy(a)
    m = match(a, b)
    assert m.method == method
    assert len(m.ia) == n and not len(m.only_a) and not len(m.only_b)
    right = perm[m.ib] == m.ia  # b[j] came from a[perm[j]]
    assert right.mean() >= (1.0 if method == "exact" else 0.99)


def test_match_by_id_and_fading():
    from strokefmt.format.painting import Painting
    from strokefmt.ops.lerp import Tween
    a = make_painting(50, seed=1, extra=("id",))
    a.strokes["id"] = np.arange(50) * 10
    keep = np.arange(50) % 5 != 0  # B loses every fifth stroke and gains two new ones
    extra = make_painting(2, seed=9, extra=("id",)).strokes
    extra["id"] = [1001, 1002]
    bs = np.concatenate([a.strokes[keep][::-1], extra])
    bs["x"] += 7
    b = Painting(a.header, bs)
    tween = Tween(a, b)
    assert tween.matching.method == "id" and len(tween.matching.ia) == 40
    assert (a.strokes["id"][tween.matching.ia] == b.strokes["id"][tween.matching.ib]).all()
    assert tween.at(0).strokes.tobytes() == a.strokes.tobytes()
    assert tween.at(1).strokes.tobytes() == b.strokes.tobytes()
    half = tween.at(0.5).strokes
    assert len(half) == 52
    by_id = {int(i): k for k, i in enumerate(half["id"])}
    gone = a.strokes[~keep][0]
    faded = half[by_id[int(gone["id"])]]
    assert faded["a"] == pytest.approx(gone["a"] / 2) and faded["size"] == pytest.approx(gone["size"] / 2)
    assert faded["x"] == gone["x"]  # a stroke that fades stays where it is
    new = half[by_id[1001]]
    assert new["a"] == pytest.approx(extra[0]["a"] / 2) and new["x"] == pytest.approx(bs["x"][-2])
    moved = half[by_id[10]]
    assert moved["x"] == pytest.approx(a.strokes["x"][1] + 3.5, abs=1e-4)


def test_different_counts_straight_paths_and_easing(tmp_path):
    # ids only to follow strokes: the matching is the assignment (--match exact)
    a = make_painting(100, seed=1, extra=("id",))
    b = make_painting(80, seed=2, extra=("id",))
    a.strokes["id"] = np.arange(100)
    b.strokes["id"] = np.arange(1000, 1080)
    pa, pb = tmp_path / "a.strokes", tmp_path / "b.strokes"
    pa.write_bytes(encode(a.header, a.strokes))
    pb.write_bytes(encode(b.header, b.strokes))
    from strokefmt.ops.match import match
    follow = int(match(a, b, "exact").ia[0])
    paths = {}
    for ease in ("linear", "smooth"):
        pattern = str(tmp_path / f"{ease}-%02d.strokes")
        result = CliRunner().invoke(main, [str(pa), str(pb), "--frames", "9", "--ease", ease, "--match", "exact",
                                           "-o", pattern])
        assert result.exit_code == 0, result.stderr
        frames = [decode((tmp_path / f"{ease}-{i:02d}.strokes").read_bytes())[1] for i in range(9)]
        assert frames[0].tobytes() == a.strokes.tobytes() and frames[8].tobytes() == b.strokes.tobytes()
        assert all(len(f) == 100 for f in frames[1:8])  # 80 matched, 20 fading out
        # ids of matched strokes are A's until halfway, B's after (integer columns switch at t = 0.5)
        paths[ease] = np.array([[f["x"][f["id"] == follow][0], f["y"][f["id"] == follow][0]] for f in frames[1:4]])
    d = np.diff(paths["linear"], axis=0)
    assert np.allclose(d, d[0], atol=1e-3)  # a straight path at constant speed
    s = np.diff(paths["smooth"], axis=0)
    assert np.abs(s[:, 0] * d[0, 1] - s[:, 1] * d[0, 0]).max() < 1e-2  # the same line
    assert np.hypot(*s[0]) < np.hypot(*s[-1])  # slow in


# Covers: every brush symmetry of spec 1.5 in the middle frames of an animation (half-turn brushes turned the
# long way filled every middle frame with strokes standing across).
@pytest.mark.parametrize("brush, params, a_dir, b_dir, halfway", [
    ("rect", {}, 170, 0, 175),          # period 180: 170 -> 180 (= 0), not back through 85
    ("ellipse", {}, 10, 190, 10),       # 190 is 10 turned half way round: no turn at all
    ("line", {}, 100, 260, 90),         # 260 = 80 modulo 180: turn by -20
    ("polygon", {"sides": 6}, 50, 0, 55),   # period 60: 50 -> 60
    ("polygon", {"sides": 4}, 10, 350, 0),  # period 90
    ("curve", {}, 170, 0, 85),          # period 360: the shorter way is through 85
    ("texture:dab", {"path": "dab.png"}, 300, 20, 340),
])
def test_direction_turns_by_the_brush_symmetry(brush, params, a_dir, b_dir, halfway):
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Brush, Header, default_columns

    header = Header(columns=default_columns(), width=10, height=10, brushes=[Brush(brush, params)])
    s = np.zeros(1, header.dtype)
    s["size"], s["a"] = 2, 1
    a, b = s.copy(), s.copy()
    a["direction"], b["direction"] = a_dir, b_dir
    m = lerp(Painting(header, a), Painting(header, b), 0.5).strokes
    assert (float(m["direction"][0]) - halfway) % 360 == pytest.approx(0, abs=1e-4) or \
        (float(m["direction"][0]) - halfway) % 360 == pytest.approx(360, abs=1e-4)


def test_round_brushes_do_not_turn_and_mixed_pairs_take_the_shaped_period():
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Brush, Header, default_columns

    header = Header(columns=default_columns(), width=10, height=10, brushes=[Brush("circle"), Brush("rect")])
    a, b = np.zeros(2, header.dtype), np.zeros(2, header.dtype)
    a["direction"], b["direction"] = [10, 170], [80, 0]
    a["shape"], b["shape"] = [0, 0], [0, 1]
    pa, pb = Painting(header, a), Painting(header, b)
    early, late = lerp(pa, pb, 0.4).strokes["direction"], lerp(pa, pb, 0.6).strokes["direction"]
    assert (early[0], late[0]) == (10, 80)          # a circle never turns: it steps halfway
    assert early[1] == pytest.approx(170 + 0.4 * 10)  # circle -> rect: the rect's period of 180


def test_the_frame_writer_numbers_checks_and_writes_each_frame_whole(tmp_path):
    """One FrameWriter for strokes-lerp, video2strokes and strokes-relax: names from 0, a folder that is not
    there or a name without one %d refused before anything is written, meta set per frame."""
    from conftest import make_painting

    from strokefmt.format.errors import StrokeError
    from strokefmt.format.painting import read_painting
    from strokefmt.format.sequence import FrameWriter

    writer = FrameWriter(str(tmp_path / "f-%03d.strokes"), 3, text=True)
    for k in range(3):
        assert writer.write(make_painting(5, seed=k), frame=k).endswith(f"f-{k:03d}.strokes")
    assert read_painting(str(tmp_path / "f-002.strokes")).header.meta["frame"] == 2
    assert (tmp_path / "f-001.strokes").read_bytes().startswith(b"#strokes")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f-000.strokes", "f-001.strokes", "f-002.strokes"]
    with pytest.raises(StrokeError, match="no such folder"):
        FrameWriter(str(tmp_path / "missing" / "f-%d.strokes"), 2)
    with pytest.raises(StrokeError, match="--frames-out 'frames.strokes' is not a pattern with one %d"):
        FrameWriter("frames.strokes", what="--frames-out")
    open_ended = FrameWriter(str(tmp_path / "g-%d.strokes"))
    open_ended.write(make_painting(2))
    assert open_ended.number == 1 and (tmp_path / "g-0.strokes").exists()


def test_tracks_follow_strokes_through_a_sequence_by_id_place_or_matching():
    from conftest import make_painting

    from strokefmt import Painting
    from strokefmt.ops.match import tracks

    a = make_painting(3, seed=1, width=200, height=200)
    a.strokes["x"], a.strokes["y"] = [20, 100, 180], [20, 100, 180]
    b = Painting(a.header, a.strokes[[2, 0, 1, 1]].copy())
    b.strokes["x"] = [182, 21, 100, 60]  # a's strokes reordered, two moved a little, and a new one at (60, 140)
    b.strokes["y"] = [181, 22, 100, 140]
    rows = tracks([a, b])  # counts differ: matched frame to frame
    assert sorted(map(tuple, rows.tolist())) == [(-1, 3), (0, 1), (1, 2), (2, 0)]
    same = tracks([a, Painting(a.header, a.strokes.copy())])
    assert (same == np.array([[0, 0], [1, 1], [2, 2]])).all()
