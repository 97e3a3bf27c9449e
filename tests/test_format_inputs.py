"""Opening a stroke file (strokefmt/format/stream.py, painting.py): the errors a missing, unreadable or wrong kind
of file gets, by exact code, message and name, in the library itself (the tools' own tests see them only
through a subprocess, which make mutate cannot watch), and whole paintings read and written by path, by file
and by stdin, byte for byte."""

import io
import sys

import numpy as np
import pytest
from conftest import make_painting
from conftest import refusal as refused

from strokefmt import encode
from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting, read_painting, write_painting
from strokefmt.format.stream import open_input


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


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    import os

    from strokefmt.format.files import Output
    target = tmp_path / "p.strokes"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):  # the tool's own error passes through, nothing is written
        with Output(str(target)) as f:
            f.write(b"new")
            raise RuntimeError("the tool failed")
    assert target.read_bytes() == b"old" and os.listdir(tmp_path) == ["p.strokes"]

    def full(fd):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(StrokeError) as caught:
        with Output(str(target)) as f:
            f.write(b"new")
    assert (caught.value.code, caught.value.message, caught.value.source) == (
        "io", "cannot write: No space left on device", str(target))
    assert target.read_bytes() == b"old" and os.listdir(tmp_path) == ["p.strokes"]


def test_text_may_go_to_a_terminal_and_binary_may_not(tmp_path, monkeypatch):
    from strokefmt.format.files import Output, open_reader, read_whole, stream_chunks, write_whole
    p = make_painting(4, seed=6)
    out = io.TextIOWrapper(io.BytesIO())
    out.isatty = lambda: True
    monkeypatch.setattr(sys, "stdout", out)
    write_whole(p, "-", True)
    assert out.buffer.getvalue() == encode(p.header, p.strokes, text=True)
    assert refused(write_whole, p, "-", False)[0] == "usage"
    assert refused(stream_chunks, iter([p.strokes]), p.header, lambda c: c, "-", False)[0] == "usage"
    stream_chunks(iter([p.strokes]), p.header, lambda c: c, "-", True)
    with pytest.raises(RuntimeError):  # an error while writing to stdout passes through
        with Output("-", binary=False):
            raise RuntimeError("the tool failed")
    # a stdin that is a terminal does not stop a named file from being read
    monkeypatch.setattr(sys.stdin, "isatty", lambda: True, raising=False)
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes)[:-2])
    reader = open_reader(str(tmp_path / "p.strokes"))
    assert refused(reader.read_all)[2] == str(tmp_path / "p.strokes")
    assert refused(read_whole, str(tmp_path / "p.strokes"))[2] == str(tmp_path / "p.strokes")


def test_reading_validates_by_default_and_names_the_file(tmp_path, monkeypatch):
    p = make_painting(3)
    p.strokes["size"][1] = 7.25
    data = encode(p.header, p.strokes, text=True).replace(b" 7.25 ", b" -7.25 ")  # past what a writer allows
    (tmp_path / "bad.strokes").write_bytes(data)
    assert refused(read_painting, str(tmp_path / "bad.strokes"))[::2] == ("value", str(tmp_path / "bad.strokes"))
    assert refused(read_painting, io.BytesIO(data), "b.strokes")[::2] == ("value", "b.strokes")
    assert len(read_painting(io.BytesIO(data), validate=False).strokes) == 3
    assert len(read_painting(str(tmp_path / "bad.strokes"), validate=False).strokes) == 3
    with open(tmp_path / "bad.strokes", "rb") as f:  # a file's own name names it
        assert refused(read_painting, f)[::2] == ("value", str(tmp_path / "bad.strokes"))
    fake = io.TextIOWrapper(io.BytesIO(encode(p.header, p.strokes[:1])))
    monkeypatch.setattr(sys, "stdin", fake)
    read_painting("-")
    assert not fake.buffer.closed  # stdin is not the reader's to close


def test_room_to_write_is_the_disks_and_the_limits():
    import os
    import resource

    from strokefmt.format.atomic import room_to_write
    free, limit = room_to_write("here.strokes")
    st = os.statvfs(os.path.abspath("."))
    assert abs(free - st.f_bavail * st.f_frsize) < 1 << 30  # the disk's free bytes, as statvfs counts them
    soft = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    assert limit == (None if soft == resource.RLIM_INFINITY else soft)


def test_a_column_added_takes_its_standard_type():
    p = make_painting(3)
    with_thinness = p.with_column("thinness", 0.5)
    assert ("thinness", "f32") in with_thinness.header.columns and with_thinness.strokes["thinness"].tolist() == [0.5] * 3
    assert ("class", "u8") in make_painting(2).with_column("class", 2).header.columns
