"""img2strokes --method hertzmann: Hertzmann 1998's layers of curved strokes, its styles and parameters."""

import numpy as np
import pytest
from click.testing import CliRunner
from skimage import data, transform

from strokefmt import decode
from strokefmt.format.paths import runs, stroke_count
from strokefmt.methods.hertzmann.painter import paint, stroke_starts
from strokefmt.methods.hertzmann.styles import STYLES
from strokefmt_tools.img2strokes import main as img2strokes


@pytest.fixture(scope="module")
def photo():
    return transform.resize(data.chelsea() / 255, (120, 180), anti_aliasing=True)


@pytest.mark.parametrize("style", sorted(STYLES))
def test_each_style_paints_layers_whose_error_falls(photo, style):
    p = paint(photo, STYLES[style], seed=1)
    rmse = p.header.meta["rmse"]
    assert len(rmse) == len(STYLES[style].radii)
    if style == "impressionist":  # no jitter: each finer layer brings the canvas nearer the photo
        assert all(b < a for a, b in zip(rmse, rmse[1:]))
    # with jitter a layer can cost more than it brings; the painting still ends nearer than its sketch
    assert rmse[-1] <= rmse[0]
    # measured here: 0.091 impressionist, 0.12 expressionist and colorist wash, 0.18 pointillist (jittered dots)
    assert rmse[-1] < {"pointillist": 0.2}.get(style, 0.13)
    layers = p.strokes["layer"][runs(p.strokes)[0]]
    assert (np.diff(layers) >= 0).all()  # largest brush first


def test_strokes_follow_the_style_lengths_sizes_and_opacity(photo):
    style = STYLES["expressionist"]
    p = paint(photo, style, seed=2)
    starts, lengths = runs(p.strokes)
    assert lengths.max() <= style.max_length + 1
    assert set(np.unique(p.strokes["size"])) <= {2 * r for r in style.radii}
    assert np.allclose(p.strokes["a"], style.opacity)
    # control points a radius apart
    s = p.strokes
    step = np.hypot(np.diff(s["x"]), np.diff(s["y"]))[s["vertex"][1:] > 0]
    radius = (s["size"][1:][s["vertex"][1:] > 0]) / 2
    assert np.allclose(step, radius, rtol=1e-3)
    pointillist = paint(photo, STYLES["pointillist"], seed=2)
    assert stroke_count(pointillist.strokes) == len(pointillist.strokes)  # dots: one record each


def test_cells_above_the_threshold_start_a_stroke_at_their_worst_pixel():
    diff = np.zeros((8, 8))
    diff[1, 2] = 500  # cell (0, 0) of a 4-pixel grid: mean 31.25
    diff[6, 5] = 2000  # cell (1, 1): mean 125
    style = STYLES["impressionist"].with_changes(threshold=100, grid=1.0)
    x, y = stroke_starts(diff, 4, style)
    assert list(zip(x, y)) == [(5, 6)]


def test_the_same_seed_gives_the_same_bytes_and_the_parameters_are_options(tmp_path):
    from strokefmt.imaging.imageio import write_image
    photo = transform.resize(data.coffee() / 255, (60, 90), anti_aliasing=True)
    write_image(str(tmp_path / "p.png"), np.dstack([photo, np.ones((60, 90))]).astype(np.float32), blend="srgb")
    args = [str(tmp_path / "p.png"), "--method", "hertzmann", "--style", "colorist-wash", "--radii", "6,3",
            "--max-length", "5", "--jitter-rgb", "0.1,0,0", "--seed", "4"]
    outputs = []
    for run in ("one", "two"):
        (tmp_path / run).mkdir()
        with pytest.MonkeyPatch.context() as mp:  # the same command line: the history is part of the bytes
            mp.chdir(tmp_path / run)
            result = CliRunner().invoke(img2strokes, [*args, "-o", "p.strokes"])
        assert result.exit_code == 0, result.stderr
        outputs.append((tmp_path / run / "p.strokes").read_bytes())
    assert outputs[0] == outputs[1]
    h, s = decode(outputs[0])
    assert set(np.unique(s["size"])) <= {12.0, 6.0}
    assert runs(s)[1].max() <= 6
    bad = CliRunner().invoke(img2strokes, [*args[:5], "--radii", "4,-1"])
    assert bad.exit_code == 2 and "--radii" in bad.stderr
