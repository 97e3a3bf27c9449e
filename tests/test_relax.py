"""strokes-relax: approximation by relaxation."""

import numpy as np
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


def test_rmse_falls_monotonically_with_iterations():
    history = []
    p = approximate(target(), RelaxOptions(count=12, iterations=400, candidates=20, climbs=1, age=10,
                                           work_size=60, seed=2), history=history)
    assert len(p) == 12
    assert len(history) > 10
    assert all(b <= a for a, b in zip(history, history[1:]))
    assert history[-1] < history[0]


def test_more_iterations_never_worse():
    def rmse(iterations):
        h = []
        approximate(target(), RelaxOptions(count=8, iterations=iterations, candidates=10, climbs=1, age=5,
                                           work_size=60, seed=4), history=h)
        return h[-1] if h else None
    a, b = rmse(50), rmse(500)
    assert b <= a


def test_cli_seeded_runs_are_byte_identical(tmp_path):
    path = tmp_path / "t.png"
    write_image(str(path), np.dstack([target(), np.ones((40, 60, 1), np.float32)]), blend="srgb")
    args = [str(path), "--count", "6", "--iterations", "200", "--candidates", "10", "--climbs", "1",
            "--work-size", "60"]
    a = CliRunner().invoke(main, args + ["--seed", "1"])
    b = CliRunner().invoke(main, args + ["--seed", "1"])
    c = CliRunner().invoke(main, args + ["--seed", "2"])
    assert a.exit_code == 0, a.stderr
    assert a.stdout_bytes == b.stdout_bytes != c.stdout_bytes
    h, r = decode(a.stdout_bytes)
    assert len(r) == 6 and (h.width, h.height) == (60, 40)
    assert {h.brush_names[s] for s in r["shape"]} == {"rect"} and (r["a"] == 0.5).all()
    # relax the painting further, starting from the file
    start = tmp_path / "start.strokes"
    start.write_bytes(a.stdout_bytes)
    d = CliRunner().invoke(main, [str(path), str(start), "--iterations", "100", "--work-size", "60"])
    assert d.exit_code == 0, d.stderr
    assert len(decode(d.stdout_bytes)[1]) == 6


def test_needs_a_budget(tmp_path):
    path = tmp_path / "t.png"
    write_image(str(path), np.dstack([target(), np.ones((40, 60, 1), np.float32)]), blend="srgb")
    result = CliRunner().invoke(main, [str(path)])
    assert result.exit_code == 2 and "give --iterations N or --seconds S" in result.stderr
