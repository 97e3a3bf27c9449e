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
