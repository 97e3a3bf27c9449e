"""What a new user tripped over (issue 11): each test says the blind spot it covers."""

import io
import json

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.format.binary import canonical_chunk_strokes
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Brush, Header, default_columns
from strokefmt.format.stream import StrokeReader


def invoke(main, args, input=None):
    return CliRunner().invoke(main, args, input=input)


def chunk_sizes(data: bytes):
    return [len(c) for c in StrokeReader(io.BytesIO(data), "s")]


# -- 2. canonical chunking --------------------------------------------------------------------------------
# Covers: sizes past one chunk.  Chunks were cut where a writer's callers' writes ended, and the text reader
# yields 1 MiB blocks, so binary -> text -> binary changed the chunking past ~14k strokes.
BIG = 300_000


@pytest.fixture(scope="module")
def big():
    p = make_painting(BIG, seed=11)
    return p, encode(p.header, p.strokes)


def test_binary_text_binary_is_byte_identical_past_many_chunks(big):
    p, data = big
    per_chunk = canonical_chunk_strokes(p.strokes.dtype.itemsize)
    assert chunk_sizes(data) == [per_chunk] * (BIG // per_chunk) + [BIG % per_chunk]
    text = encode(*decode(data), text=True)
    assert encode(*decode(text)) == data


@pytest.mark.parametrize("tool, args", [
    ("cat", []), ("cat", ["--text"]), ("select", ["x >= 0"]), ("map", ["x = x"]), ("noise", []),
    ("xform", []), ("sort", ["--by", "x", "--reverse"]),
])
def test_tools_that_pass_strokes_keep_canonical_chunks(big, tool, args):
    import importlib
    p, data = big
    main = importlib.import_module(f"strokefmt_tools.{tool}").main
    result = invoke(main, args, input=data)
    assert result.exit_code == 0, result.stderr
    header, out = decode(result.stdout_bytes)
    if tool == "sort":
        out = out[::-1]
    elif tool == "cat" and args:
        out_binary = encode(header, out)
        assert out_binary == data  # text out, read back: the very bytes of the input
    assert out.tobytes() == p.strokes.tobytes() if tool != "sort" else set(out["x"]) == set(p.strokes["x"])
    # the output's binary form is canonical: re-encoding it changes nothing
    binary = result.stdout_bytes if "--text" not in args else encode(header, out)
    assert chunk_sizes(binary) == chunk_sizes(data)


def test_writes_of_any_size_give_the_same_bytes():
    p = make_painting(70_000, seed=2)
    whole = encode(p.header, p.strokes)
    from strokefmt.format.stream import StrokeWriter
    buf = io.BytesIO()
    with StrokeWriter(buf, p.header) as w:
        start = 0
        for n in (1, 7, 29_000, 1, 30_000, 3):
            w.write(p.strokes[start:start + n])
            start += n
        w.write(p.strokes[start:])
        assert w.count == len(p.strokes)
    assert buf.getvalue() == whole


# -- 3. palette ---------------------------------------------------------------------------------------------
# Covers: stroke colours sampled between palette areas (bilinear and area averages mixed new colours).
@pytest.mark.parametrize("extra", [[], ["--area-colour"]])
def test_palette_painting_uses_only_the_palette(extra):
    from strokefmt_tools.img2strokes import main
    result = invoke(main, ["--palette", "6", "--image-noise", "0.05", *extra])
    assert result.exit_code == 0, result.stderr
    _, s = decode(result.stdout_bytes)
    colours = np.unique(np.stack([s["r"], s["g"], s["b"]], axis=1), axis=0)
    assert 2 <= len(colours) <= 6


# -- 4. colours ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, rgba", [
    ("white", (1, 1, 1, 1)), ("RebeccaPurple", (0.4, 0.2, 0.6, 1)), ("transparent", (0, 0, 0, 0)),
    ("#ff00ff", (1, 0, 1, 1)), ("#f0f", (1, 0, 1, 1)), ("#ff00ff80", (1, 0, 1, 128 / 255)),
    ("#f0f8", (1, 0, 1, 136 / 255)), ("0.2,0.4,0.6", (0.2, 0.4, 0.6, 1)), ("1 1 1 0.5", (1, 1, 1, 0.5)),
    ("0.25", (0.25, 0.25, 0.25, 1)),
])
def test_colour_forms(text, rgba):
    from strokefmt.format.colour_names import parse_colour
    assert parse_colour(text) == pytest.approx(rgba)


@pytest.mark.parametrize("tool, option", [("grid", "--color"), ("img2strokes", "--background"),
                                          ("render", "--background"), ("recolor", "--background")])
@pytest.mark.parametrize("bad", ["255,128,0", "1.5,0,0", "nan,0,0", "#12345", "bluish", "1,2"])
def test_every_colour_option_refuses_what_is_not_a_colour(tool, option, bad, tmp_path):
    import importlib
    main = importlib.import_module(f"strokefmt_tools.{tool}").main
    args = {"grid": ["--canvas", "10x10", "--spacing", "5"], "img2strokes": [],
            "render": ["-o", str(tmp_path / "x.png")], "recolor": ["photo.png"]}[tool]
    result = invoke(main, [*args, option, bad])
    assert result.exit_code == 2
    assert option in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "x.png").exists()


def test_css_and_hex_colours_reach_the_header():
    from strokefmt_tools.grid import main
    result = invoke(main, ["--canvas", "10x10", "--spacing", "5", "--color", "#ff000080"])
    _, s = decode(result.stdout_bytes)
    assert (s["r"][0], s["g"][0], s["a"][0]) == (1.0, 0.0, np.float32(128 / 255))
    from strokefmt_tools.img2strokes import main as paint
    header, _ = decode(invoke(paint, ["--background", "white", "--count", "50"]).stdout_bytes)
    assert header.background == (1, 1, 1, 1)


# -- 6. the rate of a painted video -------------------------------------------------------------------------
# Covers: a sequence that carries its frame rate (video2strokes records meta fps) encoded at 25.
def test_video_plays_at_the_sequence_rate(tmp_path):
    import av

    from strokefmt_tools.render import main
    for i in range(3):
        p = make_painting(20, seed=i, width=64, height=48)
        p.header.meta["fps"] = 12
        (tmp_path / f"f-{i:04d}.strokes").write_bytes(encode(p.header, p.strokes))
    for args, rate in (([], 12), (["--fps", "30"], 30)):
        out = tmp_path / f"v{rate}.mp4"
        result = invoke(main, [str(tmp_path / "f-%04d.strokes"), "-o", str(out), *args])
        assert result.exit_code == 0, result.stderr
        with av.open(str(out)) as container:
            assert container.streams.video[0].average_rate == rate


# -- 7. prints carry their resolution -------------------------------------------------------------------------
@pytest.mark.parametrize("ext", ["tif", "png", "jpg"])
def test_prints_record_their_dpi(ext, tmp_path):
    import OpenImageIO as oiio

    from strokefmt_tools.render import main
    p = make_painting(30, width=300, height=200)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    mm = make_painting(30, width=100, height=70, units="mm")
    (tmp_path / "mm.strokes").write_bytes(encode(mm.header, mm.strokes))
    for painting, args, dpi in ((src, ["--paper", "A5", "--dpi", "150"], 150),
                                (tmp_path / "mm.strokes", ["--dpi", "300"], 300),
                                (tmp_path / "mm.strokes", ["--width", "1181"], 1181 / (100 / 25.4))):
        out = tmp_path / f"out.{ext}"
        assert invoke(main, [str(painting), "-o", str(out), *args]).exit_code == 0
        spec = oiio.ImageInput.open(str(out)).spec()
        assert spec.getattribute("XResolution") == pytest.approx(dpi, rel=2e-3)
        assert spec.getattribute("ResolutionUnit") in ("in", "inch")
    plain = tmp_path / f"plain.{ext}"
    assert invoke(main, [str(src), "-o", str(plain)]).exit_code == 0
    # a px canvas rendered with no --dpi claims no resolution (OIIO reports 72 dpi or nothing for PNG/JPEG)
    assert oiio.ImageInput.open(str(plain)).spec().getattribute("XResolution") in (None, 72.0, 1.0)


# -- 8. history -----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("tool, args", [
    ("field", ["--curves", "CURVES"]), ("noise", ["--position", "1"]), ("sort", ["--by", "size"]),
    ("select", ["size > 5"]), ("map", ["size = size * 2"]), ("xform", ["--scale", "2"]),
    ("flow", ["--iterations", "2"]), ("duplicate", []), ("recolor", ["PHOTO"]), ("lerp", ["SELF", "--t", "0.5"]),
])
def test_every_editor_appends_its_history(tool, args, tmp_path):
    import importlib

    from strokefmt.imaging.imageio import write_image
    main = importlib.import_module(f"strokefmt_tools.{tool}").main
    p = make_painting(40, extra=("thinness", "class"))
    p.header.history = ["made by a test"]
    src = tmp_path / "in.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    (tmp_path / "curves.txt").write_text("10,10 600,300\n")
    write_image(str(tmp_path / "photo.png"), np.ones((20, 30, 4), np.float32))
    subst = {"CURVES": str(tmp_path / "curves.txt"), "PHOTO": str(tmp_path / "photo.png"), "SELF": str(src)}
    argv = [subst.get(a, a) for a in args]
    if tool in ("recolor", "lerp"):
        argv = [*argv[:1], str(src), *argv[1:]]
    elif tool in ("select", "map"):
        argv = [*argv, str(src)]
    else:
        argv = [str(src), *argv]
    result = invoke(main, argv)
    assert result.exit_code == 0, result.stderr
    header, _ = decode(result.stdout_bytes)
    assert header.history[0] == "made by a test"
    assert header.history[-1].startswith(f"strokes-{tool}")


# -- 9. relaxation keeps what it is given -----------------------------------------------------------------------
# Covers: painting handed to strokes-relax came back as rects at alpha 0.5, one stroke short.
def test_relaxing_cones_keeps_cones_count_and_columns(tmp_path):
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate
    from strokefmt.ops.grid import grid
    target = np.zeros((48, 64, 3))
    target[:, 32:] = (0.9, 0.2, 0.1)
    start = grid(64, 48, 8, jitter=1, seed=1, shape="cone", ids=True)
    start.strokes["a"] = 0.8
    history = []
    out = approximate(target, RelaxOptions(iterations=300, seed=2), start=start, history=history)
    assert len(out) == len(start)
    assert (out.strokes["shape"] == start.strokes["shape"]).all()
    assert out.header.brush_names[int(out.strokes["shape"][0])] == "cone"
    assert (out.strokes["id"] == start.strokes["id"]).all() and (out.strokes["a"] == 0.8).all()
    assert history and history[-1] < history[0] and np.all(np.diff(history) < 0)
    moved = (out.strokes["x"] != start.strokes["x"]) | (out.strokes["r"] != start.strokes["r"])
    assert moved.sum() > 5


def test_count_is_honoured_under_a_short_time_budget(tmp_path):
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate
    rng = np.random.default_rng(0)
    target = np.kron(rng.random((4, 4, 3)), np.ones((16, 16, 1)))
    out = approximate(target, RelaxOptions(count=100, seconds=0.5, seed=0))
    assert len(out) == 100


# -- 11. scanned brushes --------------------------------------------------------------------------------------
# Covers: a grey brush image read with white as paint, so a scan (dark paint on white paper) painted its negative.
@pytest.mark.parametrize("ink, dark_on_white, paint_where_dark", [
    ("auto", True, True), ("auto", False, False), ("light", True, False), ("dark", False, True)])
def test_grey_brush_polarity(ink, dark_on_white, paint_where_dark, tmp_path):
    import OpenImageIO as oiio

    from strokefmt.render.textures import read_brush
    mark = np.zeros((20, 40), np.float32)
    mark[5:15, 5:35] = 1
    grey = 1 - mark if dark_on_white else mark
    path = str(tmp_path / "b.png")
    out = oiio.ImageOutput.create(path)
    out.open(path, oiio.ImageSpec(40, 20, 1, "uint8"))
    out.write_image(np.round(grey * 255).astype(np.uint8)[..., None])
    out.close()
    alpha = read_brush(path, ink=ink)
    inside, outside = alpha[10, 20], alpha[1, 1]
    assert (inside, outside) == ((1.0, 0.0) if paint_where_dark == dark_on_white else (0.0, 1.0))


def test_brush_table_ink_parameter_and_a_scan_in_a_render(tmp_path):
    import OpenImageIO as oiio

    from strokefmt.render.compose import render
    scan = np.ones((20, 40), np.uint8) * 255
    scan[6:14, 4:36] = 0  # dark paint on white paper
    path = str(tmp_path / "scan.png")
    out = oiio.ImageOutput.create(path)
    out.open(path, oiio.ImageSpec(40, 20, 1, "uint8"))
    out.write_image(scan[..., None])
    out.close()
    for ink, painted in (("auto", True), ("light", False)):
        header = Header(columns=default_columns(), width=40, height=40, background=(1, 1, 1, 1),
                        brushes=[Brush("texture:scan", {"path": "scan.png", "ink": ink})])
        s = np.zeros(1, header.dtype)
        s["x"], s["y"], s["size"], s["a"] = 20, 20, 36, 1  # black stroke along x
        img = render(Painting(header, s), 40, 40, brush_folders=[str(tmp_path)])
        centre, corner_of_mark = img[20, 20, 0], img[20 - 8, 3, 0]
        assert (centre < 0.2) == painted and corner_of_mark > 0.9


# -- 12. colour spaces --------------------------------------------------------------------------------------
def test_cat_converts_colour_spaces_so_lab_and_srgb_combine(tmp_path):
    from skimage.color import lab2rgb

    from strokefmt_tools.cat import main
    lab = make_painting(50, seed=3, colorspace="lab", background=(50, 0, 0, 1))
    lab.strokes["r"] = np.random.default_rng(1).uniform(20, 90, 50)
    lab.strokes["g"] = np.random.default_rng(2).uniform(-30, 30, 50)
    lab.strokes["b"] = np.random.default_rng(3).uniform(-30, 30, 50)
    rgb = make_painting(10, seed=4)
    (tmp_path / "lab.strokes").write_bytes(encode(lab.header, lab.strokes))
    (tmp_path / "rgb.strokes").write_bytes(encode(rgb.header, rgb.strokes))
    refused = invoke(main, [str(tmp_path / "lab.strokes"), str(tmp_path / "rgb.strokes")])
    assert refused.exit_code == 1 and "--colorspace" in refused.stderr
    result = invoke(main, ["--colorspace", "srgb", str(tmp_path / "lab.strokes"), str(tmp_path / "rgb.strokes")])
    assert result.exit_code == 0, result.stderr
    header, s = decode(result.stdout_bytes)
    assert header.colorspace == "srgb" and len(s) == 60
    expected = lab2rgb(np.stack([lab.strokes[c] for c in "rgb"], axis=1).astype(np.float64))
    got = np.stack([s[c][:50] for c in "rgb"], axis=1)
    assert np.abs(got - expected).max() < 2e-3  # scikit-image's D65 constants differ in the 4th digit
    assert s[50:].tobytes() == rgb.strokes.tobytes()
    assert header.background[:3] == pytest.approx(lab2rgb(np.array([[50.0, 0, 0]]))[0], abs=2e-3)
    back = decode(invoke(main, ["--colorspace", "lab", "-"], input=result.stdout_bytes).stdout_bytes)[1]
    from strokefmt.format.colorspace import lab_to_linear
    lab_in = np.stack([lab.strokes[c] for c in "rgb"], axis=1)
    in_gamut = ((lab_to_linear(lab_in) >= 0) & (lab_to_linear(lab_in) <= 1)).all(axis=1)
    assert in_gamut.sum() > 20  # out-of-gamut colours are clipped to sRGB on the way, as they must be
    assert np.abs(np.stack([back[c][:50] for c in "rgb"], axis=1) - lab_in)[in_gamut].max() < 0.01


# -- 13. what strokes-info shows; rotoscoping's background ------------------------------------------------------
def test_info_shortens_a_long_brush_table():
    from strokefmt_tools.info import main
    header = Header(columns=default_columns(), width=10, height=10,
                    brushes=[Brush(f"texture:b{i}", {"path": f"b{i}.png"}) for i in range(360)])
    result = invoke(main, [], input=encode(header, np.zeros(0, header.dtype)))
    line = next(x for x in result.stdout.splitlines() if x.startswith("brushes"))
    assert len(line) < 200 and "350 more (360 in all" in line
    assert len(json.loads(invoke(main, ["--json"], input=encode(header, np.zeros(0, header.dtype))).stdout)
               ["brushes"]) == 360


def test_recolor_takes_the_background_from_the_frame(tmp_path):
    from strokefmt.imaging.imageio import write_image
    from strokefmt_tools.recolor import main
    frame = np.zeros((10, 10, 4), np.float32)
    frame[..., 0], frame[..., 3] = 0.5, 1  # linear 0.5 red: sRGB 0.7354
    write_image(str(tmp_path / "f.png"), frame)
    p = make_painting(10)
    result = invoke(main, [str(tmp_path / "f.png"), "--background", "image"], input=encode(p.header, p.strokes))
    header, _ = decode(result.stdout_bytes)
    assert header.background == pytest.approx((188 / 255, 0, 0, 1), abs=1e-6)


# -- 14. spec and code agree -------------------------------------------------------------------------------------
def test_integral_header_numbers_are_written_as_integers():
    h = Header(columns=default_columns(), width=640.0, height=400.0, meta={"fps": 25.0, "big": 1e300})
    body = h.to_json_bytes()
    assert b'"width":640,"height":400' in body and b'"fps":25' in body and b'"big":1e+300' in body
    text = encode(h, np.zeros(0, h.dtype), text=True)
    assert b"#canvas 640 400 px" in text and b"#meta fps 25" in text


def test_f64_values_are_written_like_f32_ones():
    h = Header(columns=default_columns() + [("x_total", "f64")], width=10, height=10)
    s = np.zeros(3, h.dtype)
    s["x_total"] = [12345678.0, 0.1 + 0.2, -2.5e-300]
    lines = encode(h, s, text=True).decode().splitlines()
    assert [line.split()[-1] for line in lines[-4:-1]] == ["12345678", "0.30000000000000004", "-2.5e-300"]
    assert decode(encode(h, s, text=True))[1].tobytes() == s.tobytes()


def test_sequences_start_at_their_lowest_frame(tmp_path):
    from strokefmt.format.sequence import frame_files
    for i in (3, 4, 5):
        (tmp_path / f"f-{i:02d}.strokes").write_bytes(b"")
    assert [p[-12:] for p in frame_files(str(tmp_path / "f-%02d.strokes"))] == \
        ["f-03.strokes", "f-04.strokes", "f-05.strokes"]
