"""strokes-field: directions of any painting from key curves or an example."""


import numpy as np
import pytest
from click.testing import CliRunner


def test_strokes_field_tool(tmp_path):
    from strokefmt import decode, encode
    from strokefmt.imaging.imageio import write_image
    from strokefmt.ops.grid import grid
    from strokefmt_tools.field import main
    p = grid(200, 100, spacing=10, shape="rect")
    (tmp_path / "g.strokes").write_bytes(encode(p.header, p.strokes))
    (tmp_path / "c.txt").write_text("0,80 200,30\n0,20 200,20\n")
    result = CliRunner().invoke(main, [str(tmp_path / "g.strokes"), "--curves", str(tmp_path / "c.txt"),
                                       "-o", str(tmp_path / "f.strokes")])
    assert result.exit_code == 0, result.stderr
    _, s = decode((tmp_path / "f.strokes").read_bytes())
    near_top = (np.abs(s["y"] - 20) < 6) & (s["x"] < 120)  # 5 pixels off the flat curve, where the two are apart
    assert np.abs(s["direction"][near_top]).max() < 3  # measured here: up to 2.4 degrees
    assert s["direction"][np.abs(s["y"] - (80 - 50 * s["x"] / 200)) < 4].mean() == pytest.approx(14.04, abs=3)
    # from an example: stripes at 60 degrees give strokes at 60 degrees
    rows, xs = np.mgrid[0:160, 0:160]
    t = np.radians(60)
    stripes = np.where(np.sin(2 * np.pi * (-np.sin(t) * xs - np.cos(t) * rows) / 12) > 0, 0.9, 0.2)
    write_image(str(tmp_path / "ex.png"), np.dstack([stripes] * 3 + [np.ones_like(stripes)]).astype(np.float32),
                blend="srgb")
    result = CliRunner().invoke(main, [str(tmp_path / "g.strokes"), "--example", str(tmp_path / "ex.png"),
                                       "-o", str(tmp_path / "e.strokes")])
    assert result.exit_code == 0, result.stderr
    _, e = decode((tmp_path / "e.strokes").read_bytes())
    assert np.median(np.abs((e["direction"] - 60 + 90) % 180 - 90)) < 4
    (tmp_path / "out.txt").write_text("0,80 300,30\n")
    result = CliRunner().invoke(main, [str(tmp_path / "g.strokes"), "--curves", str(tmp_path / "out.txt")])
    assert result.exit_code == 1 and "out.txt: a key curve leaves the 200 x 100 canvas" in result.stderr
    result = CliRunner().invoke(main, [str(tmp_path / "g.strokes")])
    assert result.exit_code == 2 and "give --curves FILE or --example PAINTING" in result.stderr
