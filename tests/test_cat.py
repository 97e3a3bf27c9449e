"""strokes-cat: concatenation and conversion."""

import numpy as np
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import Brush, decode, encode
from strokefmt_tools.cat import main


def files(tmp_path, *paintings, text=False):
    paths = []
    for i, p in enumerate(paintings):
        path = tmp_path / f"p{i}.strokes"
        path.write_bytes(encode(p.header, p.strokes, text=text))
        paths.append(str(path))
    return paths


def test_one_input_converts_byte_for_byte(tmp_path):
    p = make_painting(1000, extra=("thinness", "class"))
    binary = encode(p.header, p.strokes)
    text = CliRunner().invoke(main, ["--text"], input=binary).stdout_bytes
    assert text == encode(p.header, p.strokes, text=True)
    back = CliRunner().invoke(main, [], input=text).stdout_bytes
    assert back == binary


def test_later_paintings_follow_earlier_ones(tmp_path):
    a, b = make_painting(10, seed=1), make_painting(7, seed=2)
    result = CliRunner().invoke(main, files(tmp_path, a, b))
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert r.tobytes() == np.concatenate([a.strokes, b.strokes]).tobytes()
    assert h.history[-1].startswith("strokes-cat ")


def test_columns_united_with_fill_values(tmp_path):
    a = make_painting(3, extra=("group",))
    b = make_painting(2, extra=("thinness",))
    h, r = decode(CliRunner().invoke(main, files(tmp_path, a, b)).stdout_bytes)
    assert h.names == [*a.header.names, "thinness"]
    assert r["group"].tolist()[3:] == [-1, -1]
    assert r["thinness"].tolist()[:3] == [0, 0, 0]
    assert np.array_equal(r["thinness"][3:], b.strokes["thinness"])


def test_brush_tables_merged_by_name(tmp_path):
    a = make_painting(4)
    b = make_painting(4, seed=5)
    b.header.brushes = [Brush("cone"), Brush("texture:oil", {"path": "oil.png"})]
    b.strokes["shape"] = [0, 1, 1, 0]
    h, r = decode(CliRunner().invoke(main, files(tmp_path, a, b)).stdout_bytes)
    names = [h.brush_names[s] for s in r["shape"][4:]]
    assert names == ["cone", "texture:oil", "texture:oil", "cone"]
    assert h.brushes[-1].params == {"path": "oil.png"}


def test_differing_canvases_scale_by_default(tmp_path):
    a = make_painting(2, width=1000, height=500)
    b = make_painting(2, width=100, height=50)
    h, r = decode(CliRunner().invoke(main, files(tmp_path, a, b)).stdout_bytes)
    assert (h.width, h.height) == (1000, 500)
    assert np.allclose(r["x"][2:], b.strokes["x"] * 10) and np.allclose(r["size"][2:], b.strokes["size"] * 10)
    h, r = decode(CliRunner().invoke(main, ["--canvas", "keep", *files(tmp_path, a, b)]).stdout_bytes)
    assert np.array_equal(r["x"][2:], b.strokes["x"])
    h, r = decode(CliRunner().invoke(main, ["--canvas", "union", *files(tmp_path, b, a)]).stdout_bytes)
    assert (h.width, h.height) == (1000, 500)


def test_colour_spaces_must_agree(tmp_path):
    a = make_painting(2)
    b = make_painting(2, colorspace="linear-srgb")
    result = CliRunner().invoke(main, files(tmp_path, a, b))
    assert result.exit_code == 1
    assert "colour spaces differ (srgb and linear-srgb)" in result.stderr


def test_stdin_twice_is_refused():
    result = CliRunner().invoke(main, ["-", "-"], input=b"")
    assert result.exit_code == 2 and "stdin ('-') can be read only once" in result.stderr


def test_library_concatenate_and_with_column():
    from strokefmt.ops.combine import concatenate
    a, b = make_painting(3, seed=1), make_painting(2, seed=2, extra=("class",))
    c = concatenate([a, b])
    assert len(c) == 5 and c.header.names == [*a.header.names, "class"]
    assert c.strokes["class"][:3].tolist() == [0, 0, 0]
    d = a.with_column("bend", np.array([1.0, 2.0, 3.0]))
    assert d.header.column_type("bend") == "f32" and d.strokes["bend"].tolist() == [1, 2, 3]
    assert all(np.array_equal(d.strokes[n], a.strokes[n]) for n in a.header.names)
    assert a.with_column("x", np.zeros(3)) is a and (a.strokes["x"] == 0).all()
