"""strokes-brushes: libraries cut from a painting, built in, or imported from GIMP."""


import numpy as np
import pytest
from click.testing import CliRunner
from test_example_painting import gbr  # noqa: E402

from strokefmt.methods.guo import gimp


def test_no_brush_marks_in_a_flat_painting(tmp_path):
    from strokefmt.imaging.imageio import write_image
    from strokefmt_tools.brushes import main
    flat = tmp_path / "flat.png"
    write_image(str(flat), np.full((60, 80, 4), 0.5, np.float32), blend="srgb")
    result = CliRunner().invoke(main, [str(flat), "-o", str(tmp_path / "lib")])
    assert result.exit_code == 1
    assert result.stderr.strip() == (f"strokes-brushes: error: {flat}: the example holds no usable brush mark "
                                     "(no elongated strokes of one colour)")
    result = CliRunner().invoke(main, [str(tmp_path / "missing.jpg"), "-o", str(tmp_path / "lib")])
    assert result.exit_code == 1 and "missing.jpg" in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "lib").exists()


def test_gimp_brushes(tmp_path):
    pixels = np.arange(6 * 4, dtype=np.uint8).reshape(4, 6) * 10
    (tmp_path / "a.gbr").write_bytes(gbr(6, 4, pixels.ravel()))
    one = gimp.import_gimp(str(tmp_path / "a.gbr"))
    assert len(one.brushes) == 1 and np.allclose(one.brushes[0].image, pixels / 255)
    hose = b"hose\n2 ncells:2 cellwidth:6 cellheight:4\n" + gbr(6, 4, pixels.ravel(), "c1") + \
        gbr(3, 2, [255] * 6, "c2")
    (tmp_path / "b.gih").write_bytes(hose)
    two = gimp.import_gimp(str(tmp_path / "b.gih"))
    assert [b.image.shape for b in two.brushes] == [(4, 6), (2, 3)]
    (tmp_path / "c.gbr").write_bytes(gbr(6, 4, pixels.ravel())[:-5])
    with pytest.raises(Exception, match="truncated GIMP brush pixels"):
        gimp.import_gimp(str(tmp_path / "c.gbr"))
    from strokefmt_tools.brushes import main
    result = CliRunner().invoke(main, ["--gimp", str(tmp_path / "a.gbr"), "--gimp", str(tmp_path / "b.gih"),
                                       "-o", str(tmp_path / "g")])
    assert result.exit_code == 0, result.stderr
    listing = CliRunner().invoke(main, ["--list", str(tmp_path / "g")]).stdout
    assert listing.count("class 1") >= 2 and "a  class 0  6 x 4" in listing
