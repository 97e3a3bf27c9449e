"""strokes-render --laid-down: a painting laid down stroke by stroke, to a video or to an image pattern."""

import os

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting
from test_paths import path_painting
from test_video import decode_video, read_png

from strokefmt import Painting, encode
from strokefmt.render.process import LaidDown, stroke_counts
from strokefmt_tools.render import main as render_main


def run(*args):
    return CliRunner().invoke(render_main, [str(a) for a in args])


def layered(n=400, seed=3):
    p = make_painting(n, seed=seed, width=160, height=120, extra=("layer",))
    p.header.background = (0.9, 0.85, 0.8, 1.0)
    return p


def save(tmp_path, painting, name="p.strokes"):
    path = tmp_path / name
    path.write_bytes(encode(painting.header, painting.strokes))
    return path


CASES = {  # painting, render options
    "stamps in layers": (layered, ()),
    "path strokes": (lambda: path_painting(width=160, height=120), ()),
    "a partition": (layered, ("--brush", "cone")),
    "oil": (layered, ("--medium", "oil")),
    "path strokes in oil": (lambda: path_painting(width=160, height=120), ("--medium", "oil")),
    "watercolour": (layered, ("--medium", "watercolor")),
    "path strokes in ink": (lambda: path_painting(width=160, height=120), ("--medium", "ink")),
    "pastel": (layered, ("--medium", "pastel")),
}


@pytest.mark.parametrize("case", CASES)
def test_the_last_frame_is_the_still_render(tmp_path, case):
    make, options = CASES[case]
    src = save(tmp_path, make())
    assert run(src, "-o", tmp_path / "still.png", "--width", 320, *options).exit_code == 0
    result = run(src, "-o", tmp_path / "f-%02d.png", "--laid-down", 1, "--fps", 6, "--width", 320, *options)
    assert result.exit_code == 0, result.stderr
    assert sorted(os.listdir(tmp_path)) == ["f-00.png", "f-01.png", "f-02.png", "f-03.png", "f-04.png", "f-05.png",
                                            "p.strokes", "still.png"]
    assert (tmp_path / "f-05.png").read_bytes() == (tmp_path / "still.png").read_bytes()
    assert (tmp_path / "f-00.png").read_bytes() != (tmp_path / "still.png").read_bytes()


def test_each_frame_is_the_still_render_of_the_strokes_down_by_then(tmp_path):
    p = layered()
    src = save(tmp_path, p)
    result = run(src, "-o", tmp_path / "f-%d.png", "--laid-down", 1, "--fps", 6, "--lay-by", "strokes")
    assert result.exit_code == 0, result.stderr
    # 400 strokes over 6 frames: a stroke is down once the time reaches its middle
    counts = [67, 133, 200, 267, 333, 400]
    painters_order = np.argsort(p.strokes["layer"], kind="stable")
    for i, count in enumerate(counts):
        down = Painting(p.header, p.strokes[np.sort(painters_order[:count])])
        assert run(save(tmp_path, down, "down.strokes"), "-o", tmp_path / "down.png").exit_code == 0
        assert (tmp_path / f"f-{i}.png").read_bytes() == (tmp_path / "down.png").read_bytes(), i


def test_every_stroke_is_drawn_once_over_the_frames(monkeypatch):
    import strokefmt.render.compose as compose
    drawn = []
    real = compose.draw_run

    def counting(canvas, ps, partition, stamps, *args, **kw):
        drawn.extend(ps.index[stamps].tolist())
        return real(canvas, ps, partition, stamps, *args, **kw)

    monkeypatch.setattr(compose, "draw_run", counting)
    from strokefmt.render.options import RenderOptions
    p = layered()
    painter = LaidDown(p, 320, 240, RenderOptions())
    for count in stroke_counts(painter.weights("area"), 50):
        painter.advance(int(count))
    assert sorted(drawn) == list(range(400))  # each once: a frame adds to the last, it does not repaint


def test_a_partition_goes_down_cell_by_cell_over_the_bare_canvas(tmp_path):
    p = layered(300)
    p.strokes["layer"] = 0
    src = save(tmp_path, p)
    result = run(src, "-o", tmp_path / "f-%d.png", "--laid-down", 1, "--fps", 5, "--brush", "cone",
                 "--lay-by", "strokes")
    assert result.exit_code == 0, result.stderr
    last = read_png(tmp_path / "f-4.png").astype(int)
    wash = np.round(np.array([0.9, 0.85, 0.8]) * 255)
    shown = []
    for i in range(4):
        frame = read_png(tmp_path / f"f-{i}.png").astype(int)
        final = (frame == last).all(axis=-1)
        bare = (np.abs(frame - wash) <= 0).all(axis=-1)
        assert (final | bare).all(), i  # a cell is there whole or not at all
        shown.append(final.mean())
    assert 0.1 < shown[0] < shown[1] < shown[2] < shown[3] < 0.95, shown


def test_stroke_counts_share_the_time_as_asked():
    ones = np.ones(4)
    assert stroke_counts(ones, 2).tolist() == [2, 4]
    assert stroke_counts(ones, 2, "in").tolist() == [1, 4]  # a quarter of the work in the first half
    assert stroke_counts(ones, 2, "out").tolist() == [3, 4]
    assert stroke_counts(ones, 4, "in-out").tolist() == [1, 2, 3, 4]
    assert stroke_counts(np.array([6.0, 1, 1]), 2).tolist() == [1, 3]  # the big stroke is half the time
    assert stroke_counts(ones, 1).tolist() == [4]
    from strokefmt.render.options import RenderOptions
    p = layered(10)
    p.strokes["layer"] = [0] + [1] * 9
    painter = LaidDown(p, 160, 120, RenderOptions())
    assert painter.weights("layers").tolist() == pytest.approx([1.0] + [1 / 9] * 9)
    assert stroke_counts(painter.weights("layers"), 2).tolist() == [1, 10]  # layer 0 is the first half
    assert stroke_counts(painter.weights("strokes"), 2).tolist() == [5, 10]


def test_a_process_video_holds_the_end_and_its_last_frame_is_the_still(tmp_path):
    src = save(tmp_path, layered())
    out = tmp_path / "making-of.mp4"
    result = run(src, "-o", out, "--laid-down", 1.2, "--fps", 10, "--hold", 0.5, "--width", 320)
    assert result.exit_code == 0, result.stderr
    rate, video = decode_video(out)
    assert rate == 10 and len(video) == 12 + 5 and video[0].shape == (240, 320, 3)
    assert run(src, "-o", tmp_path / "still.png", "--width", 320).exit_code == 0
    still = read_png(tmp_path / "still.png").astype(float)
    error = {i: np.abs(video[i] - still).mean() for i in (0, 10, 11, 16)}
    # measured on these small random strokes: 5.4 levels at the end (H.264 at CRF 18, as tests/test_video.py),
    # 14 a frame before it (its last 33 strokes not yet down), 55 at the first frame
    assert error[11] < 7 and error[16] < 7 and error[10] > 2 * error[11] and error[0] > 40, error
    assert run(src, "-o", tmp_path / "again.mp4", "--laid-down", 1.2, "--fps", 10, "--hold", 0.5,
               "--width", 320).exit_code == 0
    assert (tmp_path / "again.mp4").read_bytes() == out.read_bytes()


def test_the_farm_gives_the_frames_of_a_local_run(tmp_path):
    src = save(tmp_path, layered())
    (tmp_path / "here").mkdir()
    (tmp_path / "farm").mkdir()
    args = ("--laid-down", 1, "--fps", 8, "--width", 320, "--medium", "oil")
    assert run(src, "-o", tmp_path / "here" / "f-%d.png", *args).exit_code == 0
    result = run(src, "-o", tmp_path / "farm" / "f-%d.png", *args, "--workers", 2)
    assert result.exit_code == 0, result.stderr
    for i in range(8):
        assert (tmp_path / "farm" / f"f-{i}.png").read_bytes() == (tmp_path / "here" / f"f-{i}.png").read_bytes()


def test_process_video_errors(tmp_path):
    src = save(tmp_path, layered(20))
    result = run(src, "-o", tmp_path / "a.png", "--laid-down", 2)
    assert result.exit_code == 2
    assert result.stderr.endswith("--laid-down writes a video (.mp4 .webm .mkv .mov .gif) or an image pattern with "
                                  f"one %d, not '{tmp_path / 'a.png'}'\n")
    result = run(tmp_path / "f-%03d.strokes", "-o", tmp_path / "a.mp4", "--laid-down", 2)
    assert result.exit_code == 2 and "give one stroke file, not a frame pattern" in result.stderr
    result = run(src, "-o", tmp_path / "a.mp4", "--laid-down", 2, "--region", "0,0,10,10")
    assert result.exit_code == 2 and "a region is for one image, not a process video" in result.stderr
    result = run(src, "-o", tmp_path / "a.mp4", "--laid-down", 0)
    assert result.exit_code == 2 and "--laid-down" in result.stderr
    assert sorted(os.listdir(tmp_path)) == ["p.strokes"]


@pytest.mark.parametrize("case", CASES)
def test_a_video_frame_encodes_again_only_the_tiles_that_changed_and_is_the_whole_frames_encoding(case):
    from strokefmt.render.medium import parse_option
    from strokefmt.render.options import RenderOptions
    from strokefmt.render.video import frame_rgb8
    make, options = CASES[case]
    given = dict(zip(options[::2], options[1::2]))
    render_options = RenderOptions(brush=given.get("--brush"), medium=parse_option(given.get("--medium", "none")))
    painting = make()
    if case in ("stamps in layers", "oil"):  # left to right, so that a frame changes some columns of tiles only
        painting.strokes["layer"] = 0
        painting.strokes = painting.strokes[np.argsort(painting.strokes["x"])]
    painter = LaidDown(painting, 320, 240, render_options)
    changed = []
    for count in stroke_counts(painter.weights("area"), 12):
        painter.advance(int(count))
        changed.append(painter.dirty.mean())
        assert np.array_equal(painter.rgb8("linear"), frame_rgb8(painter.frame(), "linear")), count
    if case in ("stamps in layers", "oil"):
        # the tiles of a few strokes, not the whole frame each time (measured at most 0.38; every row changed
        # in every frame when the rows that changed were lit and encoded again, not their tiles)
        assert max(changed[1:]) < 0.5, changed
