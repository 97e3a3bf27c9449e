"""Opening a stroke file (strokefmt/format/stream.py, painting.py): the errors a missing, unreadable or wrong kind
of file gets, by exact code, message and name, in the library itself (the tools' own tests see them only
through a subprocess, which make mutate cannot watch), and whole paintings read and written by path, by file
and by stdin, byte for byte."""

import io
import sys

import numpy as np
import pytest
from conftest import make_painting

from strokefmt import encode
from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting, read_painting, write_painting
from strokefmt.format.stream import open_input


def refused(call, *args, **kwargs):
    with pytest.raises(StrokeError) as caught:
        call(*args, **kwargs)
    return caught.value.code, caught.value.message, caught.value.source


def test_a_file_that_cannot_be_opened(tmp_path, monkeypatch):
    missing = str(tmp_path / "gone.strokes")
    assert refused(open_input, missing) == ("io", "no such file", missing)
    assert refused(read_painting, missing) == ("io", "no such file", missing)
    assert refused(open_input, str(tmp_path)) == ("io", "is a directory, not a stroke file", str(tmp_path))

    def denied(*args, **kwargs):  # as root a chmod 000 file opens, so the refusal is staged
        raise PermissionError(13, "Permission denied")
    monkeypatch.setattr("builtins.open", denied)
    assert refused(open_input, "locked.strokes") == ("io", "permission denied", "locked.strokes")


def test_stdin_is_named_so(monkeypatch):
    fake = io.TextIOWrapper(io.BytesIO(b""))
    monkeypatch.setattr(sys, "stdin", fake)
    for path in (None, "-"):
        f, label = open_input(path)
        assert f is fake.buffer and label == "<stdin>"


def test_a_painting_read_by_path_file_and_stdin_is_the_same(tmp_path, monkeypatch):
    p = make_painting(20, seed=3)
    data = encode(p.header, p.strokes)
    (tmp_path / "p.strokes").write_bytes(data)
    by_path = read_painting(str(tmp_path / "p.strokes"))
    with open(tmp_path / "p.strokes", "rb") as f:
        by_file = read_painting(f)
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data)))
    by_stdin = read_painting("-")
    for got in (by_path, by_file, by_stdin):
        assert encode(got.header, got.strokes) == data
    damaged = data[:-3]
    assert refused(read_painting, io.BytesIO(damaged), "cut.strokes")[0] == "truncated"
    assert refused(read_painting, io.BytesIO(damaged))[2] == "<input>"


def test_a_painting_written_is_its_bytes_and_a_wrong_dtype_is_refused():
    p = make_painting(12, seed=4)
    out = io.BytesIO()
    write_painting(p, out)
    assert out.getvalue() == encode(p.header, p.strokes)
    text = io.BytesIO()
    write_painting(p, text, text=True)
    assert text.getvalue() == encode(p.header, p.strokes, text=True)
    wrong = Painting(p.header, np.zeros(3, [("x", "<f4")]))
    assert refused(write_painting, wrong, io.BytesIO()) == (
        "usage", "the strokes' dtype does not match the header's columns", None)


def test_a_tool_writes_to_stdout_a_file_or_refuses(tmp_path, monkeypatch):
    from strokefmt.format.files import Output
    out = io.TextIOWrapper(io.BytesIO())
    out.isatty = lambda: True
    monkeypatch.setattr(sys, "stdout", out)
    assert refused(Output, "-") == ("usage", "refusing to write binary strokes to a terminal: use --text, -o FILE, or "
                                             "a pipe", None)
    with Output("-", binary=False) as f:  # text to a terminal is fine
        f.write(b"#strokes")
    assert out.buffer.getvalue() == b"#strokes"
    missing = str(tmp_path / "no" / "p.strokes")
    assert refused(Output, missing) == ("io", "cannot write here: no such folder", missing)
    with Output(str(tmp_path / "p.strokes")) as f:
        f.write(b"abc")
    assert (tmp_path / "p.strokes").read_bytes() == b"abc"


@pytest.mark.parametrize("sides, ok", [(3, True), (256, True), (2, False), (257, False), (True, False), (4.0, False)])
def test_a_polygons_sides(sides, ok):
    from strokefmt.format.schema import Brush
    brush = Brush("polygon", {"sides": sides})
    if ok:
        assert brush.sides() == sides
    else:
        assert refused(brush.sides) == ("value", f"brush 'polygon': sides {sides!r} is not an integer in 3..256", None)
    assert Brush("polygon").sides() == 6
