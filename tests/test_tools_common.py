"""Behaviour every tool shares (README, "Common options", "Exit status")."""

import os
import pty
import subprocess

import pytest
from click.testing import CliRunner
from conftest import make_painting, tool_path

from strokefmt import decode, encode

TOOLS = {
    "strokes-cat": [], "strokes-sort": ["--by", "size"], "strokes-noise": ["--position", "1"],
    "strokes-xform": ["--direction", "5"], "strokes-info": [], "strokes-select": ["size > 1"],
    "strokes-map": ["size = size * 2"],
}
ALL = [*TOOLS, "strokes-lerp", "strokes-grid", "strokes-render", "img2strokes", "strokes-recolor", "strokes-relax",
       "img-spice", "strokes-flow", "strokes-duplicate", "video2strokes", "strokes-brushes", "strokes-field"]


def module(name):
    import importlib
    return importlib.import_module(f"strokefmt_tools.{name.split('-')[-1]}").main


@pytest.mark.parametrize("name", ALL)
def test_help_has_examples(name):
    result = CliRunner().invoke(module(name), ["--help"])
    assert result.exit_code == 0
    assert "Examples:" in result.output and name in result.output


@pytest.mark.parametrize("name", ALL)
def test_version(name):
    result = CliRunner().invoke(module(name), ["--version"])
    assert result.exit_code == 0
    assert result.output.startswith(f"{name} (strokefmt) ")


@pytest.mark.parametrize("name", ALL)
def test_bad_flag_is_usage_error(name):
    result = CliRunner().invoke(module(name), ["--no-such-flag"])
    assert result.exit_code == 2
    assert "No such option" in result.output


@pytest.mark.parametrize("name", TOOLS)
def test_garbage_in_is_one_line_error(name):
    result = CliRunner().invoke(module(name), [*TOOLS[name], "-"], input=b"this is not a painting\n")
    assert result.exit_code == 1
    lines = result.output.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith(f"{name}: error: <stdin>: not a stroke stream")
    assert "Traceback" not in result.output


@pytest.mark.parametrize("name", TOOLS)
def test_missing_file(name, tmp_path):
    result = CliRunner().invoke(module(name), [*TOOLS[name], str(tmp_path / "nope.strokes")])
    assert result.exit_code == 1
    assert result.output == f"{name}: error: {tmp_path / 'nope.strokes'}: no such file\n"


@pytest.mark.parametrize("name", [n for n in TOOLS if n != "strokes-info"])
def test_stdin_dash_and_file_agree(name, tmp_path):
    p = make_painting(20)
    data = encode(p.header, p.strokes)
    path = tmp_path / "in.strokes"
    path.write_bytes(data)
    a = CliRunner().invoke(module(name), [*TOOLS[name], "-"], input=data)
    b = CliRunner().invoke(module(name), [*TOOLS[name], str(path)])
    c = CliRunner().invoke(module(name), [*TOOLS[name]], input=data)
    assert a.exit_code == b.exit_code == c.exit_code == 0
    ha, ra = decode(a.stdout_bytes)
    hb, rb = decode(b.stdout_bytes)
    hc, rc = decode(c.stdout_bytes)
    assert ra.tobytes() == rb.tobytes() == rc.tobytes()
    assert name == "strokes-cat" or hb.history[-1].endswith(str(path))


@pytest.mark.parametrize("name", [n for n in TOOLS if n != "strokes-info"])
def test_truncated_input_is_reported(name):
    p = make_painting(20)
    data = encode(p.header, p.strokes)[:-30]
    result = CliRunner().invoke(module(name), [*TOOLS[name]], input=data)
    assert result.exit_code == 1
    assert "was it cut or its writer killed?" in result.output


@pytest.mark.parametrize("name", [n for n in TOOLS if n != "strokes-info"])
def test_failed_run_leaves_no_output_file(name, tmp_path):
    out = tmp_path / "out.strokes"
    out.write_bytes(b"old contents")
    p = make_painting(20)
    data = encode(p.header, p.strokes)[:-30]
    result = CliRunner().invoke(module(name), [*TOOLS[name], "-o", str(out)], input=data)
    assert result.exit_code == 1
    assert out.read_bytes() == b"old contents"
    assert os.listdir(tmp_path) == ["out.strokes"]


@pytest.mark.parametrize("name", [n for n in TOOLS if n != "strokes-info"])
def test_binary_is_never_written_to_a_terminal(name, env):
    p = make_painting(5)
    primary, secondary = pty.openpty()
    try:
        proc = subprocess.run([tool_path(name), *TOOLS[name]], input=encode(p.header, p.strokes),
                              stdout=secondary, stderr=subprocess.PIPE, env=env, timeout=60)
    finally:
        os.close(secondary)
        os.close(primary)
    assert proc.returncode == 2
    assert b"refusing to write binary strokes to a terminal" in proc.stderr


def test_no_input_from_a_terminal(env):
    primary, secondary = pty.openpty()
    try:
        proc = subprocess.run([tool_path("strokes-info")], stdin=secondary, capture_output=True, env=env,
                              timeout=60)
    finally:
        os.close(secondary)
        os.close(primary)
    assert proc.returncode == 2
    assert proc.stderr == b"strokes-info: error: no input: give a FILE or pipe a stroke stream in\n"


def test_verbose_shows_traceback():
    result = CliRunner().invoke(module("strokes-info"), ["-v", "-"], input=b"junk")
    assert result.exit_code == 1
    assert "Traceback" in result.output and "strokes-info: error:" in result.output
