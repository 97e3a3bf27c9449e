"""video2strokes: painted video with strokes that live across frames."""

import os

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt import decode
from strokefmt_tools.video2strokes import main

W, H, STEP = 200, 150, (3, 1)  # the camera pans 3 px right and 1 px down a frame


def pan_frames(n=8):
    from skimage import data
    img = data.astronaut()
    return [img[60 + STEP[1] * k:60 + STEP[1] * k + H, 150 + STEP[0] * k:150 + STEP[0] * k + W] for k in range(n)]


@pytest.fixture(scope="module")
def pan_video(tmp_path_factory):
    from strokefmt.render.video import VideoWriter
    path = tmp_path_factory.mktemp("video") / "pan.mkv"
    with VideoWriter(str(path), W, H, 25) as writer:
        for frame in pan_frames():
            writer.write(frame)
    return path


def paint(video, out, *args):
    result = CliRunner().invoke(main, [str(video), "-o", str(out / "f-%03d.strokes"), *map(str, args)])
    assert result.exit_code == 0, result.stderr
    return [decode((out / f"f-{i:03d}.strokes").read_bytes()) for i in range(len(os.listdir(out)))]


def test_strokes_follow_the_flow_and_keep_their_ids(pan_video, tmp_path):
    frames = paint(pan_video, tmp_path)
    assert len(frames) == 8
    for (ha, a), (hb, b) in zip(frames, frames[1:]):
        common, ia, ib = np.intersect1d(a["id"], b["id"], return_indices=True)
        assert len(common) > 0.95 * len(a)  # few strokes die from one frame to the next
        dx, dy = b["x"][ib] - a["x"][ia], b["y"][ib] - a["y"][ia]
        assert np.median(dx) == pytest.approx(-STEP[0], abs=0.3) and np.median(dy) == pytest.approx(-STEP[1], abs=0.3)
        assert len(np.unique(b["id"])) == len(b)
    # every cell of the spacing holds a stroke in every frame: no holes open as the strokes move
    spacing = np.hypot(W, H) / 180
    for _, s in frames[1:]:
        cells = np.unique((s["y"] // spacing).astype(int) * 1000 + (s["x"] // spacing).astype(int))
        assert len(cells) == int(np.ceil(W / spacing)) * int(np.ceil(H / spacing))
    assert frames[3][0].meta["frame"] == 3 and frames[3][0].meta["source"] == str(pan_video)
    # each frame records the command once (the frames' headers were one object, each frame adding a line)
    assert [len(h.history) for h, _ in frames] == [1] * 8 and frames[7][0].history[0].startswith("video2strokes ")


def render(header, strokes):
    from strokefmt.format.painting import Painting
    from strokefmt.imaging.imageio import encode_pixels
    from strokefmt.render import render as render_painting
    return encode_pixels(render_painting(Painting(header, strokes), W, H), "linear", "uint8")[..., :3]


def test_coherent_strokes_do_not_flicker(pan_video, tmp_path):
    # the change between painted frames once the pan is undone, against painting every frame afresh
    from strokefmt.methods.haeberli.sample import SampleOptions
    from strokefmt.methods.haeberli.sample import paint as paint_image
    frames = paint(pan_video, tmp_path)
    images = [render(h, s) for h, s in frames]
    fresh = []
    for k, rgb in enumerate(pan_frames()):
        p = paint_image(rgb.astype(np.float32) / 255, SampleOptions(seed=k))
        fresh.append(render(p.header, p.strokes))

    def flicker(seq):
        dx, dy = STEP
        return np.mean([np.abs(b[:-dy or None, :-dx] - a[dy:, dx:]).mean() for a, b in zip(seq, seq[1:])])

    coherent, baseline = flicker(images), flicker(fresh)
    # measured here: 0.0038 coherent, 0.0111 painted afresh (mean absolute change, 0..1)
    assert coherent < 0.6 * baseline


def test_same_seed_same_bytes(pan_video, tmp_path):
    paint(pan_video, tmp_path, "--frames", 4, "--seed", 3)
    names = [f"f-{i:03d}.strokes" for i in range(4)]
    assert sorted(os.listdir(tmp_path)) == names
    first = [(tmp_path / name).read_bytes() for name in names]
    paint(pan_video, tmp_path, "--frames", 4, "--seed", 3)
    assert [(tmp_path / name).read_bytes() for name in names] == first
    paint(pan_video, tmp_path, "--frames", 4, "--seed", 4)
    assert (tmp_path / names[0]).read_bytes() != first[0]


def test_bad_input(tmp_path):
    bad = tmp_path / "bad.mp4"
    # fixed noise: os.urandom's was now and then taken by FFmpeg for a container with no video stream
    bad.write_bytes(np.random.default_rng(0).bytes(2000))
    result = CliRunner().invoke(main, [str(bad), "-o", str(tmp_path / "f-%d.strokes")])
    assert result.exit_code == 1
    assert result.stderr == f"video2strokes: error: {bad}: cannot decode video: Invalid data found when processing input\n"
    assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1
    result = CliRunner().invoke(main, [str(tmp_path / "none.mp4"), "-o", str(tmp_path / "f-%d.strokes")])
    assert result.exit_code == 1 and "none.mp4: no such file" in result.stderr
    result = CliRunner().invoke(main, [str(bad), "-o", str(tmp_path / "frames.strokes")])
    assert result.exit_code == 2 and "is not a pattern with one %d" in result.stderr
    assert sorted(os.listdir(tmp_path)) == ["bad.mp4"]


def test_the_flow_is_scikit_images_ilk_with_closed_form_solves():
    from scipy import ndimage
    from skimage import data
    from skimage.registration import optical_flow_ilk as reference_ilk

    from strokefmt.imaging.flow import optical_flow_ilk
    first = (data.camera()[::2, ::2] / 255.0).astype(np.float32)  # 256 x 256: a pyramid of four levels
    second = ndimage.shift(first, (1.5, -2.25), order=1, mode="nearest").astype(np.float32)
    ours = optical_flow_ilk(first, second, radius=7, warps=3)
    theirs = reference_ilk(first, second, radius=7, num_warp=3)
    assert ours.shape == theirs.shape == (2, 256, 256) and ours.dtype == np.float32
    assert np.abs(ours - theirs).max() < 1e-3
    inner = ours[:, 40:-40, 40:-40]
    # the content moved 1.5 rows down and 2.25 columns left: each reference pixel is found there
    assert np.median(inner[0]) == pytest.approx(1.5, abs=0.05) and np.median(inner[1]) == pytest.approx(-2.25, abs=0.05)


def test_painting_frames_ahead_gives_the_strokes_of_painting_them_one_by_one():
    # paint_video measures each frame and its flow on threads of its own; the strokes are those of paint()
    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.haeberli.options import SampleOptions
    from strokefmt.methods.haeberli.sample import paint, stroke_geometry
    from strokefmt.methods.litwinowicz.coherent import CoherentOptions, CoherentPainter

    def painter():
        first = SampleOptions(seed=3)
        return CoherentPainter(lambda img: paint(img, first), lambda w, h: stroke_geometry(w, h, first),
                               CoherentOptions(seed=3))

    y, x = np.mgrid[0:90, 0:160]
    frames = [np.stack([(128 + 100 * np.sin((x + 3 * k) / 9.0)) * np.ones_like(y),
                        (128 + 100 * np.cos(y / 7.0 + k / 5)) * np.ones_like(x),
                        np.full_like(x, 60 + 10 * k)], axis=2).astype(np.uint8) for k in range(6)]
    ahead = [p.strokes.tobytes() for p in painter().paint_video(iter(frames))]
    one_by_one = painter()
    assert ahead == [one_by_one.paint(f.astype(np.float32) / 255).strokes.tobytes() for f in frames]
    with pytest.raises(StrokeError, match="frame size changed from 160 x 90 to 160 x 80"):
        list(painter().paint_video(iter([frames[0], frames[1][:80]])))
