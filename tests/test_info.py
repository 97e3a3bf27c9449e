"""strokes-info."""

import json

from click.testing import CliRunner
from conftest import ROOT, make_painting

from strokefmt import encode
from strokefmt_tools.info import main


def test_json_has_the_promised_keys():
    p = make_painting(30, extra=("class",))
    result = CliRunner().invoke(main, ["--json"], input=encode(p.header, p.strokes))
    assert result.exit_code == 0
    info = json.loads(result.stdout)
    assert info["version"] == "1.0" and info["count"] == 30 and info["encoding"] == "binary"
    assert info["canvas"] == {"width": 640, "height": 400, "units": "px"}
    assert info["columns"]["class"] == "u8" and info["columns"]["x"] == "f32"
    assert info["stats"]["size"]["min"] == float(p.strokes["size"].min())
    assert sum(info["brush_counts"].values()) == 30


def test_human_output():
    p = make_painting(3, history=["strokes-grid --canvas 1x1 --spacing 1"])
    result = CliRunner().invoke(main, [], input=encode(p.header, p.strokes, text=True))
    lines = result.stdout.splitlines()
    assert lines[0] == "<stdin>: strokefmt 1.0 text, 3 strokes"
    assert "history 1   strokes-grid --canvas 1x1 --spacing 1" in lines
    assert any(line.startswith("size        f32") for line in lines)


def test_validate():
    valid = ROOT / "spec" / "conformance" / "valid" / "v-brushes.strokes"
    result = CliRunner().invoke(main, ["--validate", str(valid)])
    assert result.exit_code == 0 and result.stdout == f"{valid}: ok (8 strokes, format 1.0 binary)\n"
    bad = ROOT / "spec" / "conformance" / "invalid" / "x-value-negative-size.strokes"
    result = CliRunner().invoke(main, ["--validate", str(bad)])
    assert result.exit_code == 1
    assert result.stderr == f"strokes-info: error: {bad}: stroke 3: size is -1.0; it must be >= 0\n"
