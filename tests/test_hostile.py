"""Hostile input (issue 14): a test per class of defect, each run against every tool the input reaches.

Every case runs the installed commands in a subprocess (real file descriptors, real signals, real limits), and
each asserts the same contract: a one-line error naming what is wrong, the right exit status, no traceback,
the old target intact and no temporary file left.
"""

import os
import pty
import resource
import signal
import struct
import subprocess
import time

import numpy as np
import pytest
from conftest import tool_path

from strokefmt import decode, encode
from strokefmt.ops.grid import grid


def run(argv, cwd=None, stdin=None, fsize=None, timeout=120):
    """(exit status, stderr) of a command, with the file size limit ``fsize`` if given."""
    def limits():
        if fsize is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    argv = [tool_path(argv[0]), *argv[1:]]
    r = subprocess.run(argv, cwd=cwd, input=stdin, capture_output=True, timeout=timeout, preexec_fn=limits)
    return r.returncode, r.stderr.decode(errors="replace")


def assert_one_line_error(code, err, status=(1, 2)):
    assert code in ((status,) if isinstance(status, int) else status), err
    assert "Traceback" not in err, err
    lines = [x for x in err.splitlines() if x.strip()]
    assert len(lines) == 1 or lines[-1].startswith("Error: "), err  # click's usage errors: Usage, Try, Error
    assert len(err) < 1200, err[:300]


def leftovers(folder):
    return sorted(p for p in os.listdir(folder) if p.startswith("."))


@pytest.fixture
def painting_text():
    p = grid(40, 30, 10, shape="polygon")
    return encode(p.header, p.strokes, text=True).decode()


def use_brush(text: str, name: str) -> str:
    """``text`` with every data line drawn with brush ``name`` (header lines untouched)."""
    return "\n".join(line.rsplit(" ", 1)[0] + " " + name if line and not line.startswith("#") else line
                     for line in text.split("\n"))


def write_text(path, text):
    path.write_text(text)
    return str(path)


# -- class 1: a stroke file names no file outside its brush folders --------------------------------------------
@pytest.mark.parametrize("brush_line", [
    '#brush texture:x {"path":"/etc/hostname"}',
    '#brush texture:x {"path":"../secret.png"}',
    '#brush texture:x {"path":"sub/../../secret.png"}',
    '#brush texture:../secret {"path":"ok.png"}',
    '#brush texture:x {"path":"link.png"}',          # a symbolic link that leads out of the folder
    '#brush texture:x {"path":"cwd-only.png"}',      # exists only in the current directory
])
@pytest.mark.parametrize("out", ["o.png", "o.svg"])
def test_brush_paths_stay_inside_the_brush_folders(tmp_path, painting_text, brush_line, out):
    from strokefmt.imaging.imageio import write_image
    secret = tmp_path / "secret.png"
    write_image(str(secret), np.ones((4, 4, 4), np.float32))
    inside = tmp_path / "paintings"
    inside.mkdir()
    (inside / "link.png").symlink_to(secret)
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    write_image(str(cwd / "cwd-only.png"), np.ones((4, 4, 4), np.float32))
    text = use_brush(painting_text.replace("#brush curved", "#brush curved\n" + brush_line), brush_line.split()[1])
    src = write_text(inside / "p.txt", text)
    code, err = run(["strokes-render", src, "-o", str(tmp_path / out)], cwd=cwd)
    assert_one_line_error(code, err, 1)
    assert "brush" in err and not (tmp_path / out).exists()
    assert leftovers(tmp_path) == []


def test_brush_library_index_cannot_name_files_outside(tmp_path):
    import json

    from strokefmt.imaging.imageio import write_image
    write_image(str(tmp_path / "secret.png"), np.ones((8, 20, 4), np.float32))
    lib = tmp_path / "lib"
    lib.mkdir()
    for entries in ([{"file": "../secret.png", "class": 0}], [{"file": "/etc/hostname"}], [{"file": 5}],
                    [{"file": "a.png", "class": "zero"}], "not a list"):
        (lib / "index.json").write_text(json.dumps({"format": "strokefmt-brushes 1", "brushes": entries,
                                                    "classes": [{"id": 0}]}))
        code, err = run(["img2strokes", "--method", "guo", "--library", str(lib), "-o", str(tmp_path / "p.s")])
        assert_one_line_error(code, err, 1)
        assert "index.json" in err or "brush library entry" in err


# -- class 2: a failed write is an error, the old target stays, no temporary file ------------------------------
@pytest.mark.parametrize("ext", ["png", "jpg", "tif", "exr", "svg", "strokes"])
def test_a_full_disk_keeps_the_old_target(tmp_path, ext):
    p = grid(600, 400, 2, jitter=1, seed=1)
    p.strokes["r"] = np.random.default_rng(0).random(len(p.strokes))  # incompressible
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    target = tmp_path / f"out.{ext}"
    target.write_bytes(b"the good old print")
    argv = (["strokes-cat", str(src), "--text", "-o", str(target)] if ext == "strokes"
            else ["strokes-render", str(src), "-o", str(target), "--width", "1200"])
    code, err = run(argv, fsize=150_000)
    assert_one_line_error(code, err, 1)
    assert str(target) in err or "File too large" in err or "size limit" in err
    assert target.read_bytes() == b"the good old print"
    assert leftovers(tmp_path) == []


def test_output_targets(tmp_path):
    p = grid(40, 30, 10)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    # a directory
    (tmp_path / "d.png").mkdir()
    code, err = run(["strokes-render", str(src), "-o", str(tmp_path / "d.png")])
    assert_one_line_error(code, err, 1) or True
    assert "directory" in err and leftovers(tmp_path) == []
    # an existing file keeps its mode; a symbolic link is followed, not replaced
    kept = tmp_path / "kept.strokes"
    kept.write_bytes(b"x")
    os.chmod(kept, 0o600)
    link = tmp_path / "link.strokes"
    link.symlink_to(kept)
    assert run(["strokes-cat", str(src), "-o", str(link)])[0] == 0
    assert link.is_symlink() and oct(kept.stat().st_mode & 0o777) == "0o600"
    assert decode(kept.read_bytes())[1].tobytes() == p.strokes.tobytes()
    # a FIFO is written in place, as it comes
    fifo = tmp_path / "pipe.strokes"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    assert run(["strokes-cat", str(src), "-o", str(fifo)])[0] == 0
    assert decode(reader.communicate(timeout=30)[0])[1].tobytes() == p.strokes.tobytes()
    assert fifo.is_fifo()
    # a link to a descriptor (/dev/stdout) is written through, not replaced by a file
    (tmp_path / "out.strokes").symlink_to("/dev/stdout")
    r = subprocess.run([tool_path("strokes-cat"), str(src), "-o", str(tmp_path / "out.strokes")], capture_output=True)
    assert r.returncode == 0 and decode(r.stdout)[1].tobytes() == p.strokes.tobytes()
    assert (tmp_path / "out.strokes").is_symlink()


def test_no_image_to_a_terminal_and_signals_leave_nothing(tmp_path):
    p = grid(40, 30, 10)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(tool_path("strokes-render"), [tool_path("strokes-render"), str(src), "-o", "-"])
    out = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    status = os.waitpid(pid, 0)[1]
    assert os.waitstatus_to_exitcode(status) == 2 and b"terminal" in out and b"PNG" not in out
    big = grid(2000, 2000, 1.5)
    (tmp_path / "big.strokes").write_bytes(encode(big.header, big.strokes))
    for signum in (signal.SIGHUP, signal.SIGQUIT, signal.SIGTERM):
        proc = subprocess.Popen([tool_path("strokes-render"), str(tmp_path / "big.strokes"), "-o",
                                 str(tmp_path / "o.png"), "--width", "12000"], stderr=subprocess.PIPE)
        time.sleep(2.5)
        proc.send_signal(signum)
        proc.wait(timeout=60)
        assert proc.returncode == 128 + signum, proc.stderr.read()
        assert not (tmp_path / "o.png").exists() and leftovers(tmp_path) == []


# -- class 3: every size a file or option asks for has a limit that costs it something -------------------------
def test_header_sizes_are_bounded(tmp_path, painting_text):
    import OpenImageIO as oiio
    sides = write_text(tmp_path / "sides.txt", painting_text.replace("#brush polygon", '#brush polygon {"sides":100000000}'))
    for out in ("o.png", "o.svg"):
        code, err = run(["strokes-render", sides, "-o", str(tmp_path / out)])
        assert_one_line_error(code, err, 1)
        assert "sides" in err
    # a small file that decodes to a huge brush image
    path = str(tmp_path / "huge.png")
    o = oiio.ImageOutput.create(path)
    o.open(path, oiio.ImageSpec(5000, 5000, 1, "uint8"))
    o.write_image(np.zeros((5000, 5000, 1), np.uint8))
    o.close()
    text = use_brush(painting_text.replace("#brush curved", '#brush curved\n#brush texture:huge {"path":"huge.png"}'),
                     "texture:huge")
    code, err = run(["strokes-render", write_text(tmp_path / "t.txt", text), "-o", str(tmp_path / "o.png")])
    assert_one_line_error(code, err, 1)
    assert "more than the limit" in err


def test_a_wide_canvas_renders_in_bounded_memory(tmp_path):
    p = grid(400_000, 60, 30)
    src = tmp_path / "wide.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    code = subprocess.run([tool_path("strokes-render"), str(src), "-o", str(tmp_path / "w.tif")],
                          preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30)),
                          capture_output=True, timeout=300)
    assert code.returncode == 0, code.stderr[-500:]  # 24 Mpixel: 390 MB as one band, bands of 10 rows here


def test_many_key_points_are_thinned(tmp_path):
    from strokefmt.methods.guo.direction import MAX_RBF_CENTRES, rbf_field
    t = np.linspace(0, 20 * np.pi, 20_000)
    points = np.column_stack([500 + 400 * np.cos(t) * t / t[-1], 500 + 400 * np.sin(t) * t / t[-1]])
    angles = np.degrees(t) % 360
    out = rbf_field(points, angles, np.array([[500.0, 500.0], [900.0, 500.0]]))
    assert out.shape == (2,) and MAX_RBF_CENTRES <= 2000

    def turn(a, b):  # between two orientations (modulo 180), in degrees
        return np.abs((np.asarray(a) - np.asarray(b) + 90) % 180 - 90)

    # thinned evenly along the spiral to MAX_RBF_CENTRES centres, which the spline passes through exactly
    kept = np.linspace(0, len(points) - 1, MAX_RBF_CENTRES).round().astype(np.int64)
    assert turn(rbf_field(points, angles, points[kept[::50]]), angles[kept[::50]]).max() < 1e-6
    # the points between them were dropped, not weighed: near their own direction, not exactly on it
    between = np.setdiff1d(np.arange(2000, len(points), 997), kept)
    gaps = turn(rbf_field(points, angles, points[between]), angles[between])
    assert gaps.max() < 5 and gaps.max() > 1e-6


# -- class 4: hostile headers and options are one-line errors, never tracebacks -------------------------------
HOSTILE_HEADERS = {
    "deep-json": ("#types", "#meta deep " + "[" * 50_000 + "]" * 50_000 + "\n#types"),
    "huge-number": ("#canvas 40 30 px", "#canvas 1e400 30 px"),
    "huge-integer": ("#canvas 40 30 px", "#canvas 1" + "0" * 400 + " 30 px"),  # an int with no float
    "huge-background": ("#background 1 1 1 1", "#background 1" + "0" * 400 + " 1 1 1"),
    "lone-surrogate": ("#types", '#meta note "\\ud800"\n#types'),  # no UTF-8 writer can write it back
    "sides-string": ("#brush polygon", '#brush polygon {"sides":"6"}'),
    "sides-float": ("#brush polygon", '#brush polygon {"sides":6.5}'),
    "path-number": ("#brush curved", '#brush curved\n#brush texture:x {"path":5}'),
    "ink-list": ("#brush curved", '#brush curved\n#brush texture:x {"path":"a.png","ink":[]}'),
    "meta-nan": ("#types", "#meta x NaN\n#types"),
    "background-words": ("#background 1 1 1 1", "#background red green blue 1"),
}
TOOLS_READING = [["strokes-info"], ["strokes-cat"], ["strokes-sort", "--by", "size"], ["strokes-noise"],
                 ["strokes-xform", "--scale", "2"], ["strokes-select", "x > 1"], ["strokes-render", "-o", "OUT.png"],
                 ["strokes-render", "-o", "OUT.svg"]]


@pytest.mark.parametrize("case", sorted(HOSTILE_HEADERS))
def test_hostile_headers_reach_no_traceback(tmp_path, painting_text, case):
    old, new = HOSTILE_HEADERS[case]
    text = painting_text.replace(old, new, 1)
    if "texture:x" in new:
        text = use_brush(text, "texture:x")
    src = write_text(tmp_path / "h.txt", text)
    for argv in TOOLS_READING:
        argv = [a.replace("OUT", str(tmp_path / "o")) for a in argv]
        head = argv[:1] + ([src] if argv[0] != "strokes-select" else [])
        code, err = run([*head, *argv[1:], *([src] if argv[0] == "strokes-select" else [])])
        brush_only = case.startswith(("sides", "ink"))  # brush parameters matter only to a renderer
        if brush_only and argv[0] != "strokes-render":
            assert code == 0 and "Traceback" not in err, err
            continue
        assert_one_line_error(code, err, 1)
        assert not (tmp_path / "o.png").exists()


@pytest.mark.parametrize("argv", [
    ["strokes-render", "P", "-o", "o.png", "--scale", "nan"], ["strokes-render", "P", "-o", "o.png", "--dpi", "inf"],
    ["strokes-render", "P", "-o", "o.png", "--region", "nan,0,1,1"],
    ["strokes-render", "P", "-o", "o.png", "--background", "nan,0,0"],
    ["strokes-render", "P", "-o", "o.mp4", "--fps", "inf"], ["strokes-xform", "P", "--rotate", "nan"],
    ["strokes-noise", "P", "--position", "inf"], ["strokes-grid", "--canvas", "10x10", "--spacing", "nan"],
    ["strokes-grid", "--canvas", "10x10", "--spacing", "5", "--size", "-1"],
    ["strokes-lerp", "P", "P", "--t", "nan"], ["img2strokes", "--jitter", "inf"],
    ["img2strokes", "--saturate", "1e999"], ["strokes-select", "(" * 2000 + "x" + ")" * 2000, "P"],
    ["strokes-select", "+".join(["x"] * 5000) + " > 0", "P"], ["strokes-map", "x = " + "-" * 3000 + "x", "P"],
])
def test_hostile_options_are_usage_or_data_errors(tmp_path, argv):
    p = grid(40, 30, 10)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    argv = [str(src) if a == "P" else (str(tmp_path / a) if a.startswith("o.") else a) for a in argv]
    code, err = run(argv)
    assert_one_line_error(code, err)
    assert leftovers(tmp_path) == []


def test_malformed_key_curves(tmp_path):
    p = grid(100, 100, 10)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    for name, text in (("a.svg", '<svg><path d="M 1e999 0 L 1 1"/></svg>'), ("b.svg", '<svg><path d="M a b"/></svg>'),
                       ("c.svg", "<svg><path d='M 1 1 L'/></svg>"), ("d.svg", "<svg><path"),
                       ("e.txt", "1,2 3\n"), ("f.txt", "nan,1 2,2\n")):
        (tmp_path / name).write_text(text)
        code, err = run(["strokes-field", str(src), "--curves", str(tmp_path / name)])
        assert_one_line_error(code, err, 1)


# -- class 5: no silent wrong results ------------------------------------------------------------------------
def test_values_never_wrap_or_merge_silently(tmp_path, painting_text):
    p = grid(20, 20, 10, ids=True)
    data = encode(p.header, p.strokes)
    for expr in ("id = 2**70", "shape = -1", "id = 1e300"):
        r = subprocess.run([tool_path("strokes-map"), expr], input=data, capture_output=True)
        assert_one_line_error(r.returncode, r.stderr.decode(), 1)
        assert b"does not fit" in r.stderr
    text = ("#strokes 1.0\n#canvas 10 10\n#types f32 f32 f32 f32 f32 f32 f32 f32 u16 u32\n"
            "# x y r g b a size direction shape n\n1 1 0 0 0 1 1 0 circle -3\n#end 1\n")
    code, err = run(["strokes-info", write_text(tmp_path / "u.txt", text)])
    assert_one_line_error(code, err, 1)
    a = painting_text.replace("#brush polygon", '#brush polygon {"sides":5}')
    b = painting_text.replace("#brush polygon", '#brush polygon {"sides":8}')
    code, err = run(["strokes-info", write_text(tmp_path / "ab.txt", a + b)])
    assert_one_line_error(code, err, 1)
    assert "member" in err


# -- class 6: writers never write what a reader must refuse ----------------------------------------------------
@pytest.mark.parametrize("argv", [
    ["strokes-xform", "P", "--scale", "1e300"], ["strokes-noise", "P", "--position", "1e39"],
    ["strokes-map", "size = -size", "P"], ["strokes-map", "a = 2", "P"], ["strokes-xform", "P", "--stroke-scale", "-1"],
])
def test_writers_refuse_invalid_results(tmp_path, argv):
    p = grid(40, 30, 10)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    out = tmp_path / "out.strokes"
    code, err = run([str(src) if a == "P" else a for a in argv] + ["-o", str(out)])
    assert_one_line_error(code, err)
    assert not out.exists()


def test_svg_stays_well_formed_for_any_history(tmp_path, painting_text):
    import xml.etree.ElementTree as ET
    for line in ("a -- b", "ends with -", "]]> <x> & '\"", "\ufffe\uffff odd", "--->"):
        text = painting_text.replace("#types", f"#history {line}\n#types")
        code, err = run(["strokes-render", write_text(tmp_path / "p.txt", text), "-o", str(tmp_path / "o.svg")])
        assert code == 0, err
        ET.parse(tmp_path / "o.svg")


# -- class 7: no amplification ------------------------------------------------------------------------------
def test_tiny_chunks_are_read_together_and_long_lines_refused(tmp_path):
    from strokefmt.format.stream import StrokeReader
    p = grid(100, 100, 1)
    whole = encode(p.header, p.strokes)
    head = whole[:whole.index(b"DATA")]
    body = b"".join(b"DATA" + struct.pack("<I", 1) + r.tobytes() for r in p.strokes)
    with open(tmp_path / "tiny.strokes", "wb") as f:
        f.write(head + body + b"DONE" + struct.pack("<Q", len(p.strokes)))
    with open(tmp_path / "tiny.strokes", "rb") as f:
        chunks = list(StrokeReader(f, "tiny"))
    assert len(chunks) == 1 and chunks[0].tobytes() == p.strokes.tobytes()  # 10,000 chunks, one validation
    text = encode(p.header, p.strokes[:2], text=True).decode()
    long_line = text.replace("#end 2", "1 " * 2_000_000 + "\n#end 3")
    code, err = run(["strokes-info", write_text(tmp_path / "long.txt", long_line)])
    assert_one_line_error(code, err, 1)
    assert "longer than" in err


@pytest.mark.parametrize("expr, column_type", [("id = 2**63", "i64"), ("id = 2**64", "u64"), ("id = -5", "u64"),
                                               ("id = 2**63 + 4096", "i64")])
def test_strokes_map_refuses_an_integer_its_column_cannot_hold(tmp_path, expr, column_type):
    """2**63 is float(2**63 - 1), so a check against the type's largest value let it wrap to -2**63."""
    p = grid(20, 20, 10, ids=True)
    text = encode(p.header, p.strokes, text=True).decode().replace(" i64\n", f" {column_type}\n")
    r = subprocess.run([tool_path("strokes-map"), expr], input=text.encode(), capture_output=True)
    err = r.stderr.decode()
    assert_one_line_error(r.returncode, err, 1)
    assert f"does not fit the column's type {column_type}" in err
    assert b"DONE" not in r.stdout  # the stream it began has no end marker: the next tool reports it


@pytest.mark.parametrize("value, fits", [("-5", False), ("18446744073709551615", True),
                                         ("18446744073709551616", False), ("1" + "0" * 30, False), ("0", True)])
def test_a_text_u64_value_out_of_range_is_refused_not_wrapped(tmp_path, value, fits):
    p = grid(20, 20, 10, ids=True)
    text = encode(p.header, p.strokes, text=True).decode().replace(" i64\n", " u64\n")
    lines = text.split("\n")
    first = next(i for i, line in enumerate(lines) if line and not line.startswith("#"))
    lines[first] = lines[first].rsplit(" ", 1)[0] + " " + value
    src = write_text(tmp_path / "u.txt", "\n".join(lines))
    r = subprocess.run([tool_path("strokes-cat"), "--text", src], capture_output=True)
    if fits:
        assert r.returncode == 0 and f" {value}\n".encode() in r.stdout
    else:
        err = r.stderr.decode()
        assert_one_line_error(r.returncode, err, 1)
        assert f"line {first + 1}: id = " in err and "does not fit u64" in err and "u.txt" in err

