"""Hostile input, second sweep (issue 25): degenerate geometry through every renderer, other programs' files
made to hurt, replay files from elsewhere, and budgets that cannot be met.

Each case is a one-line error naming the file (or the option) and what is wrong, or a valid result, within
bounded time; the tests/sanitize corpus renders the same geometry through the kernels built with ASan and
UBSan (float-cast-overflow included: a huge coordinate cast to a row index was a loop of 2**63 rows).
"""

import json
import struct

import numpy as np
import pytest
from test_hostile import assert_one_line_error, run

from strokefmt import decode, encode
from strokefmt.format.schema import Header
from strokefmt.imaging.imageio import load_image, write_image
from strokefmt.ops.grid import grid


def _rgba(h, w):
    image = np.ones((h, w, 4), np.float32)
    image[..., :3] = np.random.default_rng(0).random((h, w, 3))
    return image


def _painting(tmp_path, name, **columns):
    p = grid(100, 80, 10, shape="rect")
    for key, value in columns.items():
        if key in ("width", "height"):
            setattr(p.header, key, value)
        else:
            p.strokes[key] = value
    path = tmp_path / name
    path.write_bytes(encode(p.header, p.strokes))
    return str(path)


def _path_painting(tmp_path, size, points=65536):
    """One path stroke of ``points`` points (the limit: 65,536), of width ``size``."""
    base = grid(100, 80, 10, shape="curved").header
    header = Header(columns=base.columns + [("vertex", "u16")], width=100, height=80, brushes=base.brushes)
    rec = np.zeros(points, header.dtype)
    t = np.linspace(0, 1, len(rec))
    rec["x"], rec["y"], rec["r"], rec["a"], rec["size"] = 10 + 80 * t, 40 + 30 * np.sin(40 * t), 0.3, 1, size
    rec["shape"] = [b.name for b in base.brushes].index("curved")
    rec["vertex"] = np.arange(len(rec))
    path = tmp_path / "path.strokes"
    path.write_bytes(encode(header, rec))
    return str(path)


@pytest.mark.parametrize("backend", ["compiled", "numpy"])
def test_a_path_wider_than_the_float_range_covers_the_canvas(tmp_path, backend):
    # the compiled renderer cast the first row of a 3e38-wide path to a long (undefined; LONG_MIN on x86)
    # and drew nothing; now both renderers cover the canvas with its colour
    out = tmp_path / "o.png"
    src = _path_painting(tmp_path, 3e38, 65536 if backend == "compiled" else 2048)  # numpy: 1 ms a segment here
    code, err = run(["strokes-render", src, "-o", str(out), "--backend", backend])
    assert code == 0, err
    image = load_image(str(out), 10**6)[..., :3]
    assert np.abs(image - [76 / 255, 0, 0]).max() < 1e-6


@pytest.mark.parametrize("columns", [{"size": 3e38}, {"x": 3e38, "y": -3e38}, {"size": 1e-38}, {"size": 0.0},
                                     {"direction": 3e38}, {"width": 1e-30, "height": 1e-30}, {"width": 3e38}])
@pytest.mark.parametrize("out", ["o.png", "o.svg", "o.psd", "oil.png"])
def test_degenerate_geometry_renders(tmp_path, columns, out):
    src = _painting(tmp_path, "p.strokes", **columns)
    medium = ["--medium", "oil"] if out == "oil.png" else []
    argv = ["strokes-render", src, "-o", str(tmp_path / out), "--width", "100", *medium]
    code, err = run(argv, timeout=60)
    assert code == 0 and err == "", err
    if out.endswith(".png"):
        image = load_image(str(tmp_path / out), 10**8)
        assert np.isfinite(image).all()
        if columns == {"size": 3e38}:  # every stroke covers the canvas: the last one's grey
            assert np.abs(image[..., :3] - 0.5).max() < 0.02
    elif out.endswith(".svg"):  # well-formed, 100 px wide, and no number in it that is not one
        import re
        import xml.etree.ElementTree as ET
        text = (tmp_path / out).read_text()
        root = ET.fromstring(text)
        assert root.tag.endswith("svg") and float(root.get("width")) == 100
        assert not re.search(r"\b(nan|inf|infinity)\b", text, re.IGNORECASE)
    else:  # the PSD opens in psd-tools at the render's size, its layers and composite finite
        from psd_tools import PSDImage
        psd = PSDImage.open(tmp_path / out)
        assert psd.width == 100 and len(list(psd)) >= 2
        composite = np.asarray(psd.composite(), np.float64)
        assert composite.shape[:2] == (psd.height, 100) and np.isfinite(composite).all()


def test_relax_of_a_painting_on_a_tiny_canvas_ends(tmp_path):
    # the canvas of 1e-30 scaled its shapes to 1e32 working pixels: relax's row loop ran from LONG_MIN
    photo = tmp_path / "photo.png"
    write_image(str(photo), _rgba(24, 32))
    src = _painting(tmp_path, "tiny.strokes", width=1e-30, height=1e-30)
    out = tmp_path / "r.strokes"
    code, err = run(["strokes-relax", str(photo), src, "--iterations", "2", "-o", str(out)], timeout=60)
    assert code == 0, err
    assert len(decode(out.read_bytes())[1]) == 80


# -- other programs' files, made to hurt --------------------------------------------------------------------
NPY_HEADER = "{'descr': '<f4', 'fortran_order': False, 'shape': (10, 13), }"
IMPORTS = {
    "deep.svg": ('<svg width="10" height="10">' + "<g>" * 5000 + "</g>" * 5000 + "</svg>", "nested more than 256"),
    "width.svg": ('<svg width="1e400" height="10"/>', "width: '1e400' is not a finite number"),
    "viewbox.svg": ('<svg viewBox="0 0 10"/>', "viewBox: '0 0 10' is not 4 finite numbers"),
    "far.json": (json.dumps([{"type": 1, "data": [0, 0, 1e308, 5], "color": [1, 2, 3, 255]}]),
                 "shape 0: data 1e+308: beyond a 32-bit float's range"),
    "colour.json": (json.dumps([{"type": 1, "data": [0, 0, 5, 5], "color": [1e20, -5, 300, 255]}]),
                    "each value must be in 0..255"),
    "header.npy": (b"\x93NUMPY\x01\x00\xff\xff" + b"{" * 65535, "not a .npy array: Header info length (65535)"),
    "short.npy": (b"\x93NUMPY\x01\x00" + struct.pack("<H", 118) + (NPY_HEADER.ljust(117) + "\n").encode(),
                  "shorter than its header says"),
}


@pytest.mark.parametrize("name", sorted(IMPORTS))
def test_hostile_imports_name_the_file(tmp_path, name):
    content, message = IMPORTS[name]
    path = tmp_path / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    argv = ["strokes-import", str(path), "-o", str(tmp_path / "o.strokes")]
    if name.endswith(".npy"):
        argv += ["--from", "learning-to-paint", "--canvas", "10x10"]
    code, err = run(argv)
    assert_one_line_error(code, err, 1)
    assert err.startswith(f"strokes-import: error: {path}: ") and message in err, err
    assert not (tmp_path / "o.strokes").exists()


REPLAYS = {
    "deep.json": ("[" * 5000 + "]" * 5000, "the events are not JSON: arrays and objects nested more than 64 deep"),
    "nan.json": ('[{"type": "down", "x": NaN, "y": 1}]', "the events are not JSON: NaN is not allowed"),
    "geometrize.json": (json.dumps([{"type": 1, "data": [0, 0, 5, 5], "color": [1, 2, 3, 4]}]),
                        "event 0: event {'type': 1"),
    "lottie.json": (json.dumps({"v": "5.7.0", "layers": []}), "the events must be a JSON list"),
    "far.json": ('[{"type": "down", "x": 1e400, "y": 1}]', "not JSON: 1e400 is beyond the range of a float"),
    "string.json": ('[{"type": "down", "x": "1", "y": 1}]', "event 0: x: '1' is not a number"),
    "count.json": (json.dumps([{"type": "settings", "values": {"count": 10**12}}]),
                   "event 0: count: 1000000000000 is not in [1, 50]"),
    "binary.json": ("\udcff\x00", "the events are not JSON: 'utf-8' codec can't decode"),
}


@pytest.mark.parametrize("name", sorted(REPLAYS))
def test_replay_files_from_elsewhere_name_the_file(tmp_path, name):
    content, message = REPLAYS[name]
    photo = tmp_path / "photo.png"
    write_image(str(photo), _rgba(16, 16))
    events = tmp_path / name
    events.write_bytes(content.encode("utf-8", "surrogateescape"))
    code, err = run(["strokes-paint", str(photo), "--replay", str(events), "-o", str(tmp_path / "o.strokes")])
    assert_one_line_error(code, err, 1)
    assert err.startswith(f"strokes-paint: error: {events}: ") and message in err, err


# -- budgets that cannot be met, and options asking for more than any machine has -------------------------
@pytest.mark.parametrize("argv, message", [
    (["img2strokes", "PHOTO", "--count", "1000000000"], "gives 31623 x 31623 strokes, more than the limit of 200000000"),
    (["img2strokes", "PHOTO", "--spacing", "1e-6"], "more than the limit of 200000000"),
    (["strokes-relax", "PHOTO", "--candidates", "1000000000"], "1<=x<=100000"),
    (["strokes-relax", "PHOTO", "--age", "1000000000"], "1<=x<=100000"),
    (["strokes-relax", "PHOTO", "--seconds", "1e300"], "0<x<=86400"),
    (["strokes-lerp", "P", "P", "--frames", "100000000", "-o", "f%d.strokes"], "1<=x<=100000"),
    (["strokes-duplicate", "P", "--where", "1", "--copies", "100000000"], "0<=x<=1000"),
])
def test_impossible_requests_are_refused_up_front(tmp_path, argv, message):
    photo = tmp_path / "photo.png"
    write_image(str(photo), _rgba(128, 128))
    src = _painting(tmp_path, "p.strokes")
    argv = [{"PHOTO": str(photo), "P": src}.get(a, a) for a in argv] + ["-o", str(tmp_path / "o")] * ("-o" not in argv)
    code, err = run(argv, timeout=60)
    assert_one_line_error(code, err, 2)
    assert message in err, err


def test_a_relax_budget_overrun_is_said(tmp_path):
    photo = tmp_path / "photo.png"
    write_image(str(photo), _rgba(32, 32))
    out = tmp_path / "o.strokes"
    code, err = run(["strokes-relax", str(photo), "--count", "20000", "--seconds", "0.01", "--work-size", "16",
                     "-o", str(out)], timeout=120)
    assert code == 0
    assert err.startswith("strokes-relax: warning: 20000 shapes took ") and "past --seconds 0.01" in err, err
    assert len(decode(out.read_bytes())[1]) == 20000


def test_a_file_that_is_no_video_says_what_ffmpeg_said(tmp_path):
    bad = tmp_path / "clip.mp4"
    bad.write_text("no video here")
    code, err = run(["video2strokes", str(bad), "-o", str(tmp_path / "f%d.strokes")])
    assert_one_line_error(code, err, 1)
    assert err == f"video2strokes: error: {bad}: cannot decode video: Invalid data found when processing input\n"


@pytest.mark.parametrize("backend", ["compiled", "numpy"])
def test_a_fill_stroke_of_the_most_corners_round_the_canvas_ends(tmp_path, backend):
    # a filled polygon weighed every corner at every pixel: 65,536 corners round a 100 x 80 canvas, 1e5 px away,
    # at 2000 px wide, were 4 MP x 65,536 edges; now each row weighs the edges that reach it
    base = grid(100, 80, 10, shape="polygon").header
    header = Header(columns=base.columns + [("vertex", "u16")], width=100, height=80,
                    brushes=base.brushes + [type(base.brushes[0])("fill")])
    rec = np.zeros(65536 if backend == "compiled" else 4096, header.dtype)
    t = np.linspace(0, 2 * np.pi, len(rec), endpoint=False)
    rec["x"], rec["y"], rec["r"], rec["g"], rec["a"] = 50 + 1e5 * np.cos(t), 40 + 1e5 * np.sin(t), 0.2, 0.6, 1
    rec["size"], rec["shape"], rec["vertex"] = 1, len(base.brushes), np.arange(len(rec))
    src = tmp_path / "fill.strokes"
    src.write_bytes(encode(header, rec))
    out = tmp_path / "o.png"
    code, err = run(["strokes-render", str(src), "-o", str(out), "--width", "2000", "--backend", backend], timeout=60)
    assert code == 0 and err == "", err
    image = load_image(str(out), 10**7)[..., :3]
    assert np.abs(image - [0.2, 0.6, 0]).max() < 0.5 / 255 + 1e-6
