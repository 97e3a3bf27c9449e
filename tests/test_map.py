"""strokes-map: assign columns from expressions."""

import numpy as np
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt_tools.map import main as map_main


def run(main, args, painting):
    result = CliRunner().invoke(main, args, input=encode(painting.header, painting.strokes))
    return result






def test_map_the_issue_example():
    p = make_painting(100, extra=("class",))
    result = run(map_main, ["--where", "class == 2", "size = size * 1.5", "bend = 1.6"], p)
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert h.names == [*p.header.names, "bend"] and h.column_type("bend") == "f32"
    two = p.strokes["class"] == 2
    assert np.array_equal(r["size"][two], (p.strokes["size"][two] * np.float64(1.5)).astype(np.float32))
    assert np.array_equal(r["size"][~two], p.strokes["size"][~two])
    assert (r["bend"][two] == np.float32(1.6)).all() and (r["bend"][~two] == 0).all()


def test_map_assignments_are_sequential_and_shapes_by_name():
    p = make_painting(10)
    result = run(map_main, ["size = 2", "size = size + 1", 'shape = "polygon"', "x_weight = size * 2"], p)
    h, r = decode(result.stdout_bytes)
    assert (r["size"] == 3).all() and (r["x_weight"] == 6).all()
    assert {h.brush_names[s] for s in r["shape"]} == {"polygon"}


def test_map_integer_columns_round_and_range_check():
    p = make_painting(4, extra=("class",))
    h, r = decode(run(map_main, ["class = 1.6"], p).stdout_bytes)
    assert (r["class"] == 2).all()
    result = run(map_main, ["class = 300"], p)
    assert result.exit_code == 1
    assert "class = 300.0 does not fit the column's type u8" in result.stderr
    result = run(map_main, ["class = 9"], p)
    assert result.exit_code == 1 and "class is 9; it must be [0, 3]" in result.stderr


def test_map_refuses_invalid_values():
    p = make_painting(4)
    result = run(map_main, ["size = size - 100"], p)
    assert result.exit_code == 1
    assert result.stderr.startswith("strokes-map: error: stroke 0: size is ")
    assert "it must be >= 0" in result.stderr


def test_map_file_argument_and_usage(tmp_path):
    p = make_painting(4)
    path = tmp_path / "p.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(map_main, ["size = 1", str(path)])
    assert result.exit_code == 0 and (decode(result.stdout_bytes)[1]["size"] == 1).all()
    result = CliRunner().invoke(map_main, [str(path)])
    assert result.exit_code == 2 and "give at least one assignment" in result.stderr
    result = CliRunner().invoke(map_main, [str(path), "size = 1"])
    assert result.exit_code == 2 and "is not an assignment" in result.stderr
