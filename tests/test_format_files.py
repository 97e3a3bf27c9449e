"""The files a stroke file leads to (strokefmt/format/brush_files.py, cache.py, sequence.py) and the colour
measures the tools sort and convert by (colorspace.py), in the library itself and against values worked by
hand: a brush path is untrusted (spec 12), so each refusal is checked by its exact code and message; frame
sequences by the names they give and the gaps they refuse."""

import os

import numpy as np
import pytest
from conftest import refusal as refused

from strokefmt.format.brush_files import confined_relative, resolve_brush
from strokefmt.format.cache import cache_root, libraries_folder
from strokefmt.format.colorspace import convert_colours, hue, luminance
from strokefmt.format.sequence import frame_files, output_names

NOT_RELATIVE = "brush b: path {!r} is not a relative path with / separators"
LEAVES = ("brush b: path {!r} leaves the brush folders (absolute or with ..); brush paths are relative to a "
          "--brushes folder or the stroke file's folder")


@pytest.mark.parametrize("path, message", [("", NOT_RELATIVE), (3, NOT_RELATIVE), ("a\0b.png", NOT_RELATIVE),
                                           ("a\\b.png", NOT_RELATIVE), ("/etc/passwd", LEAVES),
                                           ("../x.png", LEAVES), ("a/../../x.png", LEAVES)])
def test_a_brush_path_that_leaves_its_folder_is_refused(path, message):
    assert refused(confined_relative, path, "brush b") == ("security", message.format(path), None)


def test_a_brush_path_inside_is_kept_normalised():
    assert confined_relative("a/./b.png", "x") == os.path.join("a", "b.png")
    assert confined_relative("a..b/c.png", "x") == os.path.join("a..b", "c.png")  # '..' only as a whole part


def test_a_texture_brush_is_found_by_its_path_or_name_and_extension(tmp_path):
    first, second = tmp_path / "one", tmp_path / "two"
    (second / "sub").mkdir(parents=True)
    first.mkdir()
    (second / "sub" / "mark.png").write_bytes(b"png")
    for ext in (".png", ".tif", ".exr", ".jpg"):
        (first / f"by-name{ext[1:]}{ext}").write_bytes(b"x")
    assert resolve_brush("texture:mark", "sub/mark.png", [str(first), str(second)]) == str(second / "sub" / "mark.png")
    for ext in (".png", ".tif", ".exr", ".jpg"):
        name = f"by-name{ext[1:]}"
        assert resolve_brush(name, None, [str(first)]) == str(first / f"{name}{ext}")
    assert resolve_brush("nothing", None, [str(first), str(second)]) is None
    assert refused(resolve_brush, "texture:t", "../t.png", [str(first)])[1] == LEAVES.replace("brush b", "texture brush "
                                                                                             "'texture:t'").format("../t.png")
    assert refused(resolve_brush, "../up", None, [str(first)])[1] == LEAVES.replace("brush b", "texture brush "
                                                                                    "'../up'").format("../up.png")
    (second / "out").symlink_to(tmp_path)
    (tmp_path / "secret.png").write_bytes(b"x")
    code, message, _ = refused(resolve_brush, "texture:s", "out/secret.png", [str(second)])
    assert code == "security" and message == (f"texture brush 'texture:s': 'out/secret.png' leads out of the brush "
                                              f"folder {str(second)!r} (through a symbolic link)")


def test_the_cache_folder(monkeypatch, tmp_path):
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path / "mine"))
    assert cache_root() == str(tmp_path / "mine") and libraries_folder() == str(tmp_path / "mine" / "libraries")
    monkeypatch.delenv("STROKEFMT_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_root() == str(tmp_path / "xdg" / "strokefmt")
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache_root() == str(tmp_path / "home" / ".cache" / "strokefmt")


def test_a_frame_sequence_in_order_and_its_gaps(tmp_path):
    pattern = str(tmp_path / "f-%03d.strokes")
    for i in (2, 3, 4, 10):
        (tmp_path / f"f-{i:03d}.strokes").write_bytes(b"")
    (tmp_path / "f-5.strokes").write_bytes(b"")  # not of the pattern: not a frame
    assert refused(frame_files, pattern) == ("io", "frame 5 of 2..10 is missing", str(tmp_path / "f-005.strokes"))
    (tmp_path / "f-010.strokes").unlink()
    assert frame_files(pattern) == [str(tmp_path / f"f-{i:03d}.strokes") for i in (2, 3, 4)]
    assert frame_files(pattern, 3) == [str(tmp_path / f"f-{i:03d}.strokes") for i in (3, 4)]
    assert refused(frame_files, pattern, 1) == ("io", "frame 1 is missing", str(tmp_path / "f-001.strokes"))
    empty = str(tmp_path / "g-%d.strokes")
    assert refused(frame_files, empty) == ("io", "no frame of this sequence exists", empty)


def test_output_names(tmp_path):
    pattern = str(tmp_path / "o-%02d.png")
    assert output_names(pattern, 3) == [str(tmp_path / f"o-{i:02d}.png") for i in range(3)]
    missing = str(tmp_path / "no" / "o-%d.png")
    assert refused(output_names, missing, 2) == ("io", "cannot write here: no such folder", str(tmp_path / "no" / "o-0.png"))


def test_luminance_hue_and_conversions_by_hand():
    # Haeberli's weights 0.3, 0.59, 0.11; lab's L* is its own luminance
    assert luminance([1, 0, 0.5], [0, 1, 0.5], [0, 0, 0.5]) == pytest.approx([0.3, 0.59, 0.5])
    assert luminance([40.0], [90.0], [-90.0], "lab") == pytest.approx([40.0])
    # HSV hue: red 0, yellow 60, green 120, cyan 180, blue 240, magenta 300; grey 0
    r, g, b = np.array([[1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [1, 0, 1], [0.5, 0.5, 0.5]]).T
    assert hue(r, g, b) == pytest.approx([0, 60, 120, 180, 240, 300, 0])
    assert hue([0.5, 0.2, 0.2, 0.3], [0.2, 0.5, 0.6, 0.2], [0.35, 0.2, 0.4, 0.6]) == pytest.approx([330, 120, 150, 255])
    assert hue([50, 50], [10, 0], [10, -10], "lab") == pytest.approx([45, 270])
    srgb = np.array([[0.5, 0.2, 1.0]])
    linear = convert_colours(srgb, "srgb", "linear-srgb")
    assert linear == pytest.approx(np.array([[0.21404114, 0.03310477, 1.0]]), abs=1e-7)
    assert convert_colours(linear, "linear-srgb", "srgb") == pytest.approx(srgb, abs=1e-9)
    assert convert_colours(np.array([[2.0, -1.0, 0.5]]), "linear-srgb", "srgb")[0, :2] == pytest.approx([1.0, 0.0])
    assert convert_colours(np.array([[1.0, 1.0, 1.0]]), "srgb", "lab") == pytest.approx(np.array([[100, 0, 0]]), abs=1e-4)
    # what the target cannot hold is clipped: lab's L* to 100, and light under 0 is none
    assert convert_colours(np.array([[4.0, 4.0, 4.0], [-1.0, -1.0, -1.0]]), "linear-srgb", "lab")[:, 0] == pytest.approx(
        [100.0, 0.0], abs=1e-6)
    assert convert_colours([0.5, 0.2, 1.0], "srgb", "srgb").tolist() == [[0.5, 0.2, 1.0]]
    assert refused(convert_colours, srgb, "srgb", "cmyk") == (
        "usage", "colour space 'cmyk': use one of srgb, linear-srgb, lab", None)


@pytest.mark.parametrize("text, rgba", [
    ("White", (1, 1, 1, 1)), ("transparent", (0, 0, 0, 0)), ("#f80", (1, 0x88 / 255, 0, 1)),
    ("#f808", (1, 0x88 / 255, 0, 0x88 / 255)), ("ff8000", (1, 0x80 / 255, 0, 1)),
    ("ff800040", (1, 0x80 / 255, 0, 0x40 / 255)), ("0,0.5,1", (0, 0.5, 1, 1)), ("0.25", (0.25, 0.25, 0.25, 1)),
    (" 0.2 0.4 0.6 0.5 ", (0.2, 0.4, 0.6, 0.5)),
])
def test_colours_as_people_write_them(text, rgba):
    from strokefmt.format.colour_names import parse_colour
    assert parse_colour(text) == pytest.approx(rgba)


NOT_A_COLOUR = "{!r} is not a colour: give a CSS name (white), #rrggbb[aa], or 3 or 4 numbers in 0..1 (0.2,0.4,0.6[,1])"


@pytest.mark.parametrize("text, message", [
    ("f80", NOT_A_COLOUR.format("f80")), ("ff8000a", NOT_A_COLOUR.format("ff8000a")),
    ("0.1,0.2", NOT_A_COLOUR.format("0.1,0.2")),
    ("0.5,255,0", "'0.5,255,0': 255 is outside 0..1 (colour numbers are fractions; for 8-bit values write #rrggbb)"),
    ("nan,0,0", "'nan,0,0': nan is outside 0..1 (colour numbers are fractions; for 8-bit values write #rrggbb)"),
])
def test_a_colour_that_is_none_says_what_is(text, message):
    from strokefmt.format.colour_names import parse_colour
    with pytest.raises(ValueError) as caught:
        parse_colour(text)
    assert str(caught.value) == message


def test_long_values_are_shown_short_and_history_has_no_control_characters():
    from strokefmt.format.jsontext import shown
    from strokefmt.format.schema import Header, default_columns
    assert shown("x" * 22) == "'" + "x" * 22 + "'"  # 24 characters, whole
    assert shown("x" * 23) == "'xxxxxxxxxxx... (25 characters)"
    assert shown(10 ** 30) == "100000000000... (31 characters)"
    h = Header(columns=default_columns(()), width=10, height=10)
    h.add_history("strokes-noise\t--seed 3\x1b[31m\x7f")
    assert h.history[-1] == "strokes-noise --seed 3 [31m "


def test_a_frame_writer_refuses_a_name_without_a_number_and_a_missing_folder(tmp_path):
    from conftest import make_painting

    from strokefmt.format.sequence import FrameWriter
    assert refused(FrameWriter, "same.strokes", None) == (
        "usage", "output 'same.strokes' is not a pattern with one %d (e.g. 'frame-%04d.png')", None)
    assert refused(FrameWriter, "a-%d-%d.strokes", 2) == (
        "usage", "output 'a-%d-%d.strokes' is not a pattern with one %d (e.g. 'frame-%04d.png')", None)
    writer = FrameWriter(str(tmp_path / "w-%02d.strokes"), text=True)
    assert writer.write(make_painting(2), frame=0) == str(tmp_path / "w-00.strokes")
    assert (tmp_path / "w-00.strokes").read_bytes().startswith(b"#strokes")
    lost = FrameWriter(str(tmp_path / "gone" / "f-%d.strokes"))
    assert refused(lost.next_name) == ("io", "cannot write here: no such folder", str(tmp_path / "gone" / "f-0.strokes"))
    counted = FrameWriter(str(tmp_path / "c-%d.strokes"), 2)
    assert [counted.next_name() for _ in range(3)] == [str(tmp_path / f"c-{i}.strokes") for i in range(3)]


def test_whole_and_streamed_outputs_in_either_encoding(tmp_path):
    from conftest import make_painting

    from strokefmt import StrokeReader, encode
    from strokefmt.format.files import stream_chunks, write_whole
    p = make_painting(30, seed=5)
    for text in (False, True):
        write_whole(p, str(tmp_path / "w"), text)
        assert (tmp_path / "w").read_bytes() == encode(p.header, p.strokes, text=text)
        (tmp_path / "in").write_bytes(encode(p.header, p.strokes))
        with open(tmp_path / "in", "rb") as f:
            stream_chunks(StrokeReader(f, "in"), p.header, lambda chunk: chunk, str(tmp_path / "s"), text)
        assert (tmp_path / "s").read_bytes() == encode(p.header, p.strokes, text=text)


def test_frame_patterns_with_a_literal_percent_no_suffix_and_a_gap_before_the_last(tmp_path):
    literal = str(tmp_path / "p%%-%02d.strokes")
    for i in (0, 1):
        (tmp_path / f"p%-{i:02d}.strokes").write_bytes(b"")
    assert frame_files(literal) == [str(tmp_path / f"p%-{i:02d}.strokes") for i in (0, 1)]
    bare = str(tmp_path / "q-%d")
    for i in (2, 3, 5):
        (tmp_path / f"q-{i}").write_bytes(b"")
    assert refused(frame_files, bare) == ("io", "frame 4 of 2..5 is missing", str(tmp_path / "q-4"))
    (tmp_path / "q-5").unlink()
    assert frame_files(bare) == [str(tmp_path / "q-2"), str(tmp_path / "q-3")]
    assert refused(frame_files, str(tmp_path / "r.strokes")) == (
        "usage", f"pattern {str(tmp_path / 'r.strokes')!r} is not a pattern with one %d (e.g. 'frame-%04d.png')", None)
    assert refused(output_names, "o.png", 2) == ("usage", "output 'o.png' is not a pattern with one %d (e.g. "
                                                          "'frame-%04d.png')", None)
    assert output_names(str(tmp_path / "one-%d.png"), 1) == [str(tmp_path / "one-0.png")]
