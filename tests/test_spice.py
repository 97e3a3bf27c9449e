"""img-spice: the spice alone, on an image."""

import numpy as np
from click.testing import CliRunner
from test_img2strokes import write_image  # noqa: E402


def test_img_spice_tool(tmp_path):
    from strokefmt.imaging.imageio import read_image
    from strokefmt_tools.spice import main as spice_main
    rng = np.random.default_rng(3)
    src = tmp_path / "in.png"
    write_image(src, rng.random((30, 40, 3)))
    out = tmp_path / "out.png"
    result = CliRunner().invoke(spice_main, [str(src), str(out), "--image-noise", "0.05", "--palette", "6"])
    assert result.exit_code == 0, result.stderr
    img = read_image(str(out))
    assert img.shape[:2] == (30, 40)
    assert len(np.unique(np.round(img[..., :3] * 255).reshape(-1, 3), axis=0)) <= 6
    grey = tmp_path / "grey.png"
    write_image(grey, np.repeat(rng.random((20, 20, 1)), 3, axis=2))
    result = CliRunner().invoke(spice_main, [str(grey), str(out), "--saturate", "2"])
    assert result.exit_code == 0
    assert np.allclose(read_image(str(out))[..., :3], read_image(str(grey))[..., :3], atol=1 / 255)


def test_the_depth_cue_warms_the_near_cools_the_far_and_keeps_lightness():
    """Haeberli's depth cue: a* b* pushed towards orange where the depth is white, towards cyan-blue where it is
    black, untouched at mid-grey; L* kept (measured within 0.01 for colours that stay in gamut)."""
    from strokefmt.format.colorspace import linear_to_lab, srgb_to_linear
    from strokefmt.imaging.spice import COOL_HUE, DEPTH_SHIFT, WARM_HUE, depth_cue

    rng = np.random.default_rng(0)
    rgb = rng.uniform(0.4, 0.6, (30, 40, 3)).astype(np.float32)  # near grey: the shifts stay in gamut
    depth = np.tile(np.array([1.0, 0.5, 0.0]).repeat([14, 12, 14]), (30, 1))
    out = depth_cue(rgb, depth)
    lab = lambda img: linear_to_lab(srgb_to_linear(img, np.float64).reshape(-1, 3)).reshape(img.shape)  # noqa: E731
    before, after = lab(rgb), lab(out)
    assert np.abs(after[..., 0] - before[..., 0]).max() < 0.05
    moved = after[..., 1:] - before[..., 1:]
    for columns, hue in ((slice(0, 14), WARM_HUE), (slice(26, 40), COOL_HUE)):
        d = moved[:, columns].reshape(-1, 2)
        unit = np.array([np.cos(np.radians(hue)), np.sin(np.radians(hue))])
        assert np.allclose(d @ unit, DEPTH_SHIFT, atol=0.1)
    assert np.abs(moved[:, 14:26]).max() < 1e-3


def test_img_spice_and_img2strokes_take_a_depth_image(tmp_path):
    from click.testing import CliRunner
    from skimage import io

    from strokefmt.format.painting import read_painting
    from strokefmt_tools.img2strokes import main as paint
    from strokefmt_tools.spice import main as spice

    photo = np.full((40, 60, 3), 128, np.uint8)
    io.imsave(tmp_path / "grey.png", photo, check_contrast=False)
    io.imsave(tmp_path / "depth.png", np.tile(np.linspace(255, 0, 30).astype(np.uint8), (20, 1)))  # other size
    result = CliRunner().invoke(spice, [str(tmp_path / "grey.png"), str(tmp_path / "cued.png"), "--depth-cue",
                                        str(tmp_path / "depth.png")])
    assert result.exit_code == 0, result.stderr
    cued = io.imread(tmp_path / "cued.png")[..., :3].astype(int)
    assert cued[20, 2, 0] > cued[20, 2, 2] + 10 and cued[20, 57, 2] > cued[20, 57, 0] + 10  # warm left, cool right
    result = CliRunner().invoke(paint, [str(tmp_path / "grey.png"), "--depth-cue", str(tmp_path / "depth.png"),
                                        "-o", str(tmp_path / "p.strokes")])
    assert result.exit_code == 0, result.stderr
    s = read_painting(str(tmp_path / "p.strokes")).strokes
    left, right = s[s["x"] < 15], s[s["x"] > 45]
    assert left["r"].mean() > left["b"].mean() + 0.04 and right["b"].mean() > right["r"].mean() + 0.04
