"""strokes-relax: the tool's options, outputs and errors (the search itself: test_relax_search.py)."""

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt import decode
from strokefmt.imaging.imageio import write_image
from strokefmt.methods.haeberli.relax import RelaxOptions, approximate
from strokefmt_tools.relax import main


def target():
    h, w = 40, 60
    yy, xx = np.mgrid[0:h, 0:w]
    img = np.zeros((h, w, 3), np.float32)
    img[..., 0] = xx / w
    img[..., 2] = ((xx - 30) ** 2 + (yy - 20) ** 2 < 150)
    img[..., 1] = 0.3
    return img


@pytest.fixture
def photo(tmp_path):
    path = tmp_path / "t.png"
    write_image(str(path), np.dstack([target(), np.ones((40, 60, 1), np.float32)]), blend="srgb")
    return str(path)


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_seeded_runs_are_byte_identical(photo):
    args = [photo, "--count", "6", "--iterations", "200", "--candidates", "10", "--climbs", "2"]
    a, b, c = run(*args, "--seed", "1"), run(*args, "--seed", "1"), run(*args, "--seed", "2")
    assert a.exit_code == 0, a.stderr
    assert a.stdout_bytes == b.stdout_bytes != c.stdout_bytes
    h, r = decode(a.stdout_bytes)
    assert len(r) == 6 and (h.width, h.height) == (60, 40)
    assert {h.brush_names[s] for s in r["shape"]} == {"rect"}
    assert ((r["a"] >= 0.01) & (r["a"] <= 1)).all() and len(set(r["a"].tolist())) > 1  # auto: each its own
    assert h.meta["blend"] == "srgb" and 0 < h.meta["rmse"] < 0.3 and h.meta["source"] == photo


def test_the_default_budget_needs_no_option(photo):
    """Neither --iterations nor --seconds: 50 relaxation rounds a shape, reproducible."""
    a, b = run(photo, "--count", "5"), run(photo, "--count", "5")
    assert a.exit_code == 0, a.stderr
    assert a.stdout_bytes == b.stdout_bytes and len(decode(a.stdout_bytes)[1]) == 5


@pytest.mark.parametrize("shape, brushes", [
    ("triangle", {"fill"}), ("rotated-ellipse", {"ellipse", "circle"}), ("line", {"circle"}),
    ("bezier", {"circle"}), ("polygon", {"fill"}), ("circle", {"circle"})])
def test_each_shape_becomes_its_strokes(photo, shape, brushes):
    result = run(photo, "--shape", shape, "--count", "4", "--iterations", "50", "--candidates", "10")
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert {h.brush_names[s] for s in r["shape"]} <= brushes
    heads = (r["vertex"] == 0).sum() if "vertex" in r.dtype.names else len(r)
    assert heads == 4


def test_a_mix_of_shapes_and_alpha_auto(photo):
    result = run(photo, "--shape", "triangle,circle", "--shape", "rectangle", "--alpha", "auto", "--count", "30",
                 "--iterations", "100", "--candidates", "20")
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert len({h.brush_names[s] for s in r["shape"]}) >= 2
    assert len(set(np.round(r["a"], 3))) > 3


def test_frames_out_keeps_every_nth_step(photo, tmp_path):
    """One frame every 2 shapes (3 of 6; the relaxation's one chunk of rounds is not a second one), and the
    last: each frame holds the shapes grown so far, the last is the painting written."""
    pattern = str(tmp_path / "step-%03d.strokes")
    result = run(photo, "--count", "6", "--iterations", "100", "--candidates", "10", "--frames-out", pattern,
                 "--frames-every", "2", "-o", tmp_path / "final.strokes")
    assert result.exit_code == 0, result.stderr
    frames = sorted(tmp_path.glob("step-*.strokes"))
    assert [f.name for f in frames] == [f"step-{k:03d}.strokes" for k in range(4)]
    counts = [len(decode(f.read_bytes())[1]) for f in frames]
    assert counts == [2, 4, 6, 6]
    assert decode(frames[-1].read_bytes())[1].tobytes() == decode((tmp_path / "final.strokes").read_bytes())[1].tobytes()
    assert [decode(f.read_bytes())[0].meta["frame"] for f in frames] == list(range(4))


def test_relaxing_a_given_painting_keeps_its_strokes(photo, tmp_path):
    start = tmp_path / "start.strokes"
    start.write_bytes(run(photo, "--count", "6", "--iterations", "10", "--candidates", "10",
                          "--shape", "triangle,rotated-ellipse,circle").stdout_bytes)
    result = run(photo, start, "--iterations", "300", "--work-size", "60")
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    h0, r0 = decode(start.read_bytes())
    # (a mix of shapes: their sequence shows the order kept, which a painting grown here may change)
    assert len(r) == 6 and h.brush_names == h0.brush_names and (r["shape"] == r0["shape"]).all()
    assert len(set(r0["shape"])) > 1 and h.history[:-1] == h0.history


def test_the_library_rmse_falls_with_more_rounds():
    def rmse(rounds):
        return approximate(target(), RelaxOptions(count=8, iterations=rounds, candidates=10, climbs=1, age=5,
                                                  seed=4)).header.meta["rmse"]
    assert rmse(2000) < rmse(0)


@pytest.mark.parametrize("args, message", [
    (["--shape", "hexagon"], "hexagon: use triangle"),
    (["--alpha", "2"], "--alpha"),
    (["--frames-out", "frames.strokes"], "--frames-out"),
    (["--seconds", "0"], "--seconds"),
    (["--count", "2000000"], "--count"),
    (["--work-size", "9000"], "--work-size"),
])
def test_bad_options_are_one_line_errors(photo, args, message):
    result = run(photo, *args)
    assert result.exit_code == 2
    assert message in result.stderr and "Traceback" not in result.stderr


def test_a_missing_target_names_the_file(tmp_path):
    result = run(tmp_path / "nope.png")
    assert result.exit_code != 0 and "nope.png" in result.stderr and "Traceback" not in result.stderr


def _target():
    from skimage import data, transform
    return transform.resize(data.astronaut() / 255.0, (64, 64), anti_aliasing=True)


def test_annealing_leaves_the_hill_climbs_minimum_and_keeps_the_best_it_passed():
    # the same rounds: the plain hill climb stalls where single-stroke moves stop helping; annealed, the search
    # (measured here: 0.1211 against 0.1227) ends lower, and the same seed gives the same strokes
    target = _target()
    plain, annealed = ([] for _ in range(2))
    options = dict(count=30, iterations=4000, seed=3)
    p0 = approximate(target, RelaxOptions(anneal=0.0, **options), history=plain)
    p1 = approximate(target, RelaxOptions(**options), history=annealed)
    assert all(b <= a for a, b in zip(plain, plain[1:]))  # no worse change is kept at temperature 0
    assert any(b > a for a, b in zip(annealed, annealed[1:]))  # annealed, some are
    assert p1.header.meta["rmse"] < p0.header.meta["rmse"]
    again = approximate(target, RelaxOptions(**options))
    assert again.strokes.tobytes() == p1.strokes.tobytes()


def test_a_short_annealed_run_never_ends_above_where_it_began():
    from strokefmt.methods.haeberli import relax as relax_module
    target = _target()
    grown = approximate(target, RelaxOptions(count=20, iterations=0, seed=5))
    for rounds in (1, 50, 300):
        hot = approximate(target, RelaxOptions(count=20, iterations=rounds, seed=5, anneal=50.0))
        assert hot.header.meta["rmse"] <= grown.header.meta["rmse"] + 1e-6, rounds
    assert relax_module.ANNEAL > 0  # the default anneals


def test_relaxation_keeps_its_image_the_composite_of_its_strokes_as_they_move_in_the_order():
    # the relaxation moves strokes in the painting's order as well as in place; the image it keeps as it goes
    # must stay the painting of its strokes in their new order
    from strokefmt.methods.haeberli import relax as relax_module
    small = relax_module.working_target(_target(), 256)
    search = relax_module.Search(small, small.reshape(-1, 3).mean(axis=0))
    o = RelaxOptions(count=40, seed=2, anneal=0.0)
    rows = relax_module.grow(search, o, None, lambda *a, **k: None)
    grown = rows.copy()
    relax_module.relax(search, rows, o, 3000, None, lambda *a, **k: None)
    kept = search.current.copy()
    search.paint(rows)
    assert np.abs(search.current - kept).max() < 1e-6
    assert not np.array_equal(rows, grown)


def test_a_hidden_stroke_is_brought_forward():
    # a light square with a dark one inside it, on a dark ground, painted with the dark square first: the light
    # one hides it, and no single rectangle makes the light ring, so only a move in the order mends it
    from strokefmt.methods.haeberli import relax as relax_module
    from strokefmt.methods.haeberli.relax_shapes import ROW, SHAPES
    target = np.full((32, 32, 3), 0.1, np.float32)
    target[4:28, 4:28] = 0.9
    target[12:20, 12:20] = 0.1
    search = relax_module.Search(target, np.array([0.1, 0.1, 0.1]))
    rows = np.zeros((2, ROW))
    rect = SHAPES.index("rotated-rectangle")  # cx cy half-length half-width angle
    rows[0, :13] = [rect, 16, 16, 4, 4, 0, 0, 0, 0, 1.0, 0.1, 0.1, 0.1]  # the dark square, drawn first
    rows[1, :13] = [rect, 16, 16, 12, 12, 0, 0, 0, 0, 1.0, 0.9, 0.9, 0.9]  # the light one over it
    search.paint(rows)
    before = search.rmse()
    relax_module.relax(search, rows, RelaxOptions(count=2, seed=1, anneal=0.0, alpha=1.0), 400, None,
                       lambda *a, **k: None)
    assert search.rmse() < 0.3 * before
    assert rows[1, 3] < rows[0, 3]  # the small square is last now
