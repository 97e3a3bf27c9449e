"""Example-based painting: brush libraries, the painter, its tools and their errors."""

import json
import os
import struct

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt.methods.guo import brushes as lib
from strokefmt.methods.guo import library_files as files


def stamped_painting(n=40, length=36, width=10, seed=0):
    """A synthetic painting: ``n`` known elliptical brush marks, each with bristle streaks along it."""
    rng = np.random.default_rng(seed)
    h, w = 330, 460
    img = np.empty((h, w, 3))
    img[:] = (0.55, 0.6, 0.65)
    rows, cols = np.mgrid[0:h, 0:w]
    placed = []
    for _ in range(100000):
        if len(placed) == n:
            break
        x, y = rng.uniform(30, w - 30), rng.uniform(30, h - 30)
        if any(np.hypot(x - px, y - py) < length + 6 for px, py in placed):
            continue
        t = np.radians(rng.uniform(0, 180))
        dx, dy = cols - x, -(rows - y)  # as displayed, y up
        along = dx * np.cos(t) + dy * np.sin(t)
        across = -dx * np.sin(t) + dy * np.cos(t)
        inside = (along / (length / 2)) ** 2 + (across / (width / 2)) ** 2 <= 1
        colour = rng.uniform(0.1, 0.9, 3)
        streak = 0.04 * np.sin(across * 2.2)  # bristle marks run along the stroke
        img[inside] = np.clip(colour + streak[inside, None], 0, 1)
        placed.append((x, y))
    assert len(placed) == n
    return img, length / width


def test_extraction_recovers_the_stamped_brushes():
    img, aspect = stamped_painting()
    library = lib.extract(img, classes=np.zeros(img.shape[:2], int), per_class=100)
    found = [b.aspect for b in library.brushes]
    # measured here: 41 marks for the 40 stamped, aspects 2.9-4.6 (median 3.15) for a true 3.6: the soft
    # alpha rounds the ends
    assert 30 <= len(found) <= 45
    assert np.median(found) == pytest.approx(aspect, rel=0.2)
    assert all(2.4 < a < 5 for a in found)
    assert all(b.image.shape[1] == 64 and b.image.shape[2] == 4 for b in library.brushes)
    # the cut-out keeps the mark's colour inside a soft alpha
    alpha = library.brushes[0].image[..., 3]
    assert alpha.max() > 0.95 and alpha.min() == 0 and ((alpha > 0.05) & (alpha < 0.95)).any()




def test_library_folder_round_trip_and_variants(tmp_path):
    img, _ = stamped_painting(n=12)
    library = lib.with_variants(lib.extract(img, classes=np.zeros(img.shape[:2], int)), 1, seed=3)
    assert len(library.brushes) == 2 * 12 and library.brushes[1].name.endswith("-v1")
    original, variant = library.brushes[0].image, library.brushes[1].image
    # a deformed brush: another shape, about the same amount of paint
    assert variant.shape != original.shape or np.abs(variant - original).max() > 0.2
    assert variant[..., 3].sum() == pytest.approx(original[..., 3].sum(), rel=0.2)
    files.write_library(str(tmp_path / "lib"), library)
    index = json.loads((tmp_path / "lib" / "index.json").read_text())
    assert index["format"] == "strokefmt-brushes 1" and len(index["brushes"]) == 24
    back = files.read_library(str(tmp_path / "lib"))
    assert [b.name for b in back.brushes] == [b.name for b in library.brushes]
    assert back.class_map.shape == img.shape[:2] and (back.class_map == library.class_map).all()
    for a, b in zip(back.brushes, library.brushes):
        assert a.image.shape == b.image.shape
        assert np.abs(a.image[..., 3] - b.image[..., 3]).max() <= 0.5 / 255 + 1e-6
    (tmp_path / "empty").mkdir()
    with pytest.raises(Exception, match="the brush folder holds no brush"):
        files.read_library(str(tmp_path / "empty"))
    with pytest.raises(Exception, match="no such brush folder"):
        files.read_library(str(tmp_path / "nowhere"))


def gbr(width, height, pixels, name="dot", depth=1):
    name_bytes = name.encode() + b"\0"
    header = struct.pack(">5I", 28 + len(name_bytes), 2, width, height, depth) + b"GIMP" + struct.pack(">I", 25)
    return header + name_bytes + bytes(pixels)




@pytest.fixture(scope="module")
def photo(tmp_path_factory):
    from skimage import data, transform

    from strokefmt.imaging.imageio import write_image
    d = tmp_path_factory.mktemp("photo")
    img = transform.resize(data.coffee() / 255, (60, 90), anti_aliasing=True)
    write_image(str(d / "coffee.png"), np.dstack([img, np.ones(img.shape[:2])]).astype(np.float32), blend="srgb")
    ex, _ = stamped_painting(n=30)
    write_image(str(d / "example.png"), np.dstack([ex, np.ones(ex.shape[:2])]).astype(np.float32), blend="srgb")
    return d


def test_example_method_end_to_end(photo, tmp_path):
    from strokefmt import decode
    from strokefmt_tools.brushes import main as brushes_main
    from strokefmt_tools.img2strokes import main
    from strokefmt_tools.render import main as render_main
    assert CliRunner().invoke(brushes_main, [str(photo / "example.png"), "-o", str(tmp_path / "lib"),
                                             "--variants", "1"]).exit_code == 0
    args = [str(photo / "coffee.png"), "--method", "example", "--example", str(photo / "example.png"),
            "--library", str(tmp_path / "lib"), "--ground-out", str(tmp_path / "ground.png"), "--seed", "4"]
    first = CliRunner().invoke(main, [*args, "-o", str(tmp_path / "a.strokes")])
    assert first.exit_code == 0, first.stderr
    again = CliRunner().invoke(main, [*args, "-o", str(tmp_path / "a.strokes")])
    assert again.exit_code == 0, again.stderr  # overwriting its own output
    header, s = decode((tmp_path / "a.strokes").read_bytes())
    assert set(np.unique(s["layer"])) == {0, 1, 2}
    assert (np.diff(s["layer"]) >= 0).all()  # coarse layers first
    assert ((s["x"] >= 0) & (s["x"] <= 90) & (s["y"] >= 0) & (s["y"] <= 60)).all()
    assert all(header.brush_names[k].startswith("texture:c") for k in np.unique(s["shape"]))
    other = CliRunner().invoke(main, [*args[:-1], "5", "-o", str(tmp_path / "b.strokes")])
    assert other.exit_code == 0
    assert (tmp_path / "a.strokes").read_bytes() != (tmp_path / "b.strokes").read_bytes()
    result = CliRunner().invoke(render_main, [str(tmp_path / "a.strokes"), "-o", str(tmp_path / "p.png"),
                                              "--brushes", str(tmp_path / "lib"), "--ground",
                                              str(tmp_path / "ground.png"), "--fuse", str(photo / "coffee.png")])
    assert result.exit_code == 0, result.stderr


def test_same_seed_same_bytes_with_the_builtin_library(photo, tmp_path):
    from strokefmt_tools.img2strokes import main
    out = []
    for k in range(2):
        path = tmp_path / f"{k}.strokes"
        result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--layers", "2",
                                           "-o", str(path)])
        assert result.exit_code == 0, result.stderr
        out.append(path.read_bytes().replace(str(path).encode(), b""))
    assert out[0] == out[1]


def test_curves_errors_through_the_tool(photo, tmp_path):
    from strokefmt_tools.img2strokes import main
    bad = tmp_path / "bad.txt"
    bad.write_text("10,10 40,20\n\n# fine so far\n10,30 nope\n")
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--curves", str(bad)])
    assert result.exit_code == 1
    assert result.stderr.strip() == f"img2strokes: error: {bad}: line 4: 'nope' is not a point x,y"
    outside = tmp_path / "outside.txt"
    outside.write_text("10,10 500,20\n")
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--curves", str(outside)])
    assert result.exit_code == 1 and "a key curve leaves the 90 x 60 photo" in result.stderr
    assert str(outside) in result.stderr
    good = tmp_path / "good.txt"
    good.write_text("0,50 90,10\n")
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--curves", str(good),
                                       "--layers", "1", "-o", str(tmp_path / "c.strokes")])
    assert result.exit_code == 0, result.stderr
    from strokefmt import decode
    _, s = decode((tmp_path / "c.strokes").read_bytes())
    # every brush follows the one key curve (23.96 degrees), give or take the angle noise
    assert np.abs(np.median(s["direction"]) - np.degrees(np.arctan2(40, 90))) < 2
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--library",
                                       str(tmp_path)])
    assert result.exit_code == 1 and "holds no brush" in result.stderr


def test_each_layer_its_own_field_density_brushes_and_colours(photo, tmp_path):
    from strokefmt import decode
    from strokefmt_tools.brushes import main as brushes_main
    from strokefmt_tools.img2strokes import main
    assert CliRunner().invoke(brushes_main, [str(photo / "example.png"), "-o", str(tmp_path / "lib"),
                                             "--variants", "1"]).exit_code == 0
    curves = tmp_path / "curves.txt"
    curves.write_text("0,30 90,30\n")  # horizontal
    result = CliRunner().invoke(main, [
        str(photo / "coffee.png"), "--method", "example", "--library", str(tmp_path / "lib"), "--curves", str(curves),
        "--layer", "spacing=10,field=curves,brushes=*-v1,angle=0",
        "--layer", "spacing=5,size=2,field=edges,brushes=c0-00[0-4],colour=0.2",
        "-o", str(tmp_path / "p.strokes")])
    assert result.exit_code == 0, result.stderr
    header, s = decode((tmp_path / "p.strokes").read_bytes())
    names = np.array(header.brush_names)[s["shape"]]
    first, second = s["layer"] == 0, s["layer"] == 1
    assert set(np.unique(s["layer"])) == {0, 1}
    assert all(n.endswith("-v1") for n in names[first])
    assert all(n[len("texture:"):] in {f"c0-00{i}" for i in range(5)} for n in names[second])
    assert second.sum() == pytest.approx(4 * first.sum(), rel=0.15)  # half the spacing, four times the seeds
    assert np.allclose(s["direction"][first], 0, atol=1e-6)  # the curve's field, no angle noise
    assert np.abs(s["direction"][second]).max() > 20  # the photo's edges
    assert np.allclose(s["size"][second].mean() / s["size"][first].mean(), 2 * 5 / (3 * 10), rtol=0.1)
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--layer", "field=curves"])
    assert result.exit_code == 2 and "layer 0 asks for the key curves' field: give key curves (--curves FILE)" in result.stderr
    result = CliRunner().invoke(main, [str(photo / "coffee.png"), "--method", "example", "--layer", "brushes=zz*"])
    assert result.exit_code == 2 and "no brush of the library matches 'zz*'" in result.stderr




# Covers issue 11.10: `--example PAINTING` alone painted with the built-in bristles; Guo's method paints with the
# painting's own brushes, cut once and cached, and strokes-render finds them with no --brushes.
def test_example_alone_paints_with_its_own_cached_library(photo, tmp_path, monkeypatch):
    from strokefmt import decode
    from strokefmt.format.cache import libraries_folder
    from strokefmt_tools.img2strokes import main
    from strokefmt_tools.render import main as render_main
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path / "cache"))
    args = [str(photo / "coffee.png"), "--method", "example", "--example", str(photo / "example.png")]
    first = CliRunner().invoke(main, [*args, "-o", str(tmp_path / "a.strokes")])
    assert first.exit_code == 0, first.stderr
    (key,) = os.listdir(libraries_folder())
    index = os.path.join(libraries_folder(), key, "index.json")
    made = os.stat(index).st_mtime_ns
    header, s = decode((tmp_path / "a.strokes").read_bytes())
    used = [header.brushes[k] for k in np.unique(s["shape"])]
    assert used and all(b.params["path"].startswith(key + "/c") for b in used)  # the painting's marks, not bristles
    again = CliRunner().invoke(main, [*args, "-o", str(tmp_path / "b.strokes")])
    assert again.exit_code == 0 and os.stat(index).st_mtime_ns == made  # read from the cache, not cut again
    assert decode((tmp_path / "b.strokes").read_bytes())[1].tobytes() == s.tobytes()
    rendered = CliRunner().invoke(render_main, [str(tmp_path / "a.strokes"), "-o", str(tmp_path / "a.png")])
    assert rendered.exit_code == 0, rendered.stderr
