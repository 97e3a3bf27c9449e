"""Sequences, videos and the render farm of strokes-render."""

import os

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import encode
from strokefmt_tools.render import main as render_main


@pytest.fixture(scope="module")
def frames(tmp_path_factory):
    """Six frames of an animation between two paintings (strokes-lerp), as files f-000 .. f-005."""
    from strokefmt_tools.lerp import main as lerp_main
    d = tmp_path_factory.mktemp("frames")
    a, b = make_painting(300, seed=1, width=160, height=120), make_painting(250, seed=2, width=160, height=120)
    for name, p in (("a", a), ("b", b)):
        p.header.background = (0.9, 0.85, 0.8, 1.0)
        (d / f"{name}.strokes").write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(lerp_main, [str(d / "a.strokes"), str(d / "b.strokes"), "--frames", "6",
                                            "-o", str(d / "f-%03d.strokes")])
    assert result.exit_code == 0, result.stderr
    return d


def run(*args):
    return CliRunner().invoke(render_main, [str(a) for a in args])


def decode_video(path):
    import av
    with av.open(str(path)) as c:
        s = c.streams.video[0]
        rate = float(s.average_rate)
        return rate, [f.to_ndarray(format="rgb24") for f in c.decode(s)]


def read_png(path):
    import OpenImageIO as oiio
    return oiio.ImageBuf(str(path)).get_pixels(oiio.UINT8)[..., :3]


def test_sequence_to_images_equals_single_renders(frames, tmp_path):
    result = run(frames / "f-%03d.strokes", "-o", tmp_path / "p-%02d.png")
    assert result.exit_code == 0, result.stderr
    assert sorted(os.listdir(tmp_path)) == [f"p-{i:02d}.png" for i in range(6)]
    for i in (0, 3, 5):
        assert run(frames / f"f-{i:03d}.strokes", "-o", tmp_path / "one.png").exit_code == 0
        assert (tmp_path / "one.png").read_bytes() == (tmp_path / f"p-{i:02d}.png").read_bytes()


@pytest.mark.parametrize("ext, tolerance", [("mp4", 7.0), ("webm", 8.0), ("gif", 24.0)])
def test_sequence_to_video(frames, tmp_path, ext, tolerance):
    out = tmp_path / f"anim.{ext}"
    result = run(frames / "f-%03d.strokes", "-o", out, "--fps", 12, "--width", 320)
    assert result.exit_code == 0, result.stderr
    rate, video = decode_video(out)
    assert len(video) == 6 and video[0].shape == (240, 320, 3)
    if ext != "gif":
        assert rate == 12
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / "p-%d.png", "--width", 320).exit_code == 0
    for i in (0, 5):
        # measured here on these random strokes: mean errors of 4.9-5.0 levels (H.264), 4.3-6.3 (VP9), 18 (GIF)
        error = np.abs(video[i].astype(float) - read_png(tmp_path / f"p-{i}.png")).mean()
        assert error < tolerance
    # the same strokes give the same bytes
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / f"again.{ext}", "--fps", 12, "--width", 320).exit_code == 0
    assert (tmp_path / f"again.{ext}").read_bytes() == out.read_bytes()


def test_odd_size_video(frames, tmp_path):
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / "odd.mp4", "--width", 81).exit_code == 0
    _, video = decode_video(tmp_path / "odd.mp4")
    assert video[0].shape == (62, 82, 3)  # 81 x 61 padded to even by repeating the last row and column
    # the decoded frame is the still render of its painting, edges included, not shifted by the padding
    assert run(frames / "f-000.strokes", "-o", tmp_path / "still.png", "--width", 81).exit_code == 0
    from strokefmt.imaging.imageio import load_image
    still = np.round(load_image(str(tmp_path / "still.png"), 10**6)[..., :3] * 255) @ [0.299, 0.587, 0.114]
    frame = video[0].astype(np.float64) @ [0.299, 0.587, 0.114]  # luma: the chroma is at half size in H.264
    error = np.abs(frame[:61, :81] - still)
    assert error.mean() < 4  # CRF 18 on 81 x 61 pixels of small strokes: measured 2.5
    assert error[[0, -1]].mean() < 4 and error[:, [0, -1]].mean() < 4  # the edges too: measured 2.2
    for dy, dx in ((1, 0), (0, 1)):  # the picture a pixel off (measured 13) is told apart
        assert np.abs(frame[dy:dy + 61, dx:dx + 81] - still).mean() > 3 * error.mean()
    assert np.abs(frame[61] - frame[60]).mean() < 4 and np.abs(frame[:, 81] - frame[:, 80]).mean() < 4


def test_sequence_errors(frames, tmp_path):
    import shutil
    seq = tmp_path / "seq"
    shutil.copytree(frames, seq)
    os.unlink(seq / "f-002.strokes")
    result = run(seq / "f-%03d.strokes", "-o", tmp_path / "a.mp4")
    assert result.exit_code == 1
    assert result.stderr.strip().endswith("f-002.strokes: frame 2 of 0..5 is missing")
    result = run(tmp_path / "none-%03d.strokes", "-o", tmp_path / "a.mp4")
    assert result.exit_code == 1 and "no frame of this sequence exists" in result.stderr
    result = run(frames / "f-%03d.strokes", "-o", tmp_path / "a.png")
    assert result.exit_code == 2 and "renders to a video (.mp4 .webm .mkv .mov .gif) or to an image pattern" \
        in result.stderr
    result = run(frames / "f-%03d.strokes", "-o", tmp_path / "a.mp4", "--workers", 2, "--scheduler", "x:1")
    assert result.exit_code == 2 and "not both" in result.stderr
    # a corrupt frame stops the render and leaves no video, and no temporary file, behind
    (seq / "f-002.strokes").write_bytes((frames / "f-002.strokes").read_bytes()[:-9])
    out = tmp_path / "out"
    out.mkdir()
    result = run(seq / "f-%03d.strokes", "-o", out / "anim.mp4")
    assert result.exit_code == 1 and "f-002.strokes" in result.stderr and "Traceback" not in result.stderr
    assert os.listdir(out) == []


def test_farm_gives_the_bytes_of_a_local_render(frames, tmp_path):
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / "local.mp4", "--width", 320).exit_code == 0
    result = run(frames / "f-%03d.strokes", "-o", tmp_path / "farm.mp4", "--width", 320, "--workers", 2)
    assert result.exit_code == 0, result.stderr
    assert (tmp_path / "farm.mp4").read_bytes() == (tmp_path / "local.mp4").read_bytes()
    # one image in bands on the farm
    assert run(frames / "a.strokes", "-o", tmp_path / "local.png", "--width", 900).exit_code == 0
    result = run(frames / "a.strokes", "-o", tmp_path / "farm.png", "--width", 900, "--workers", 2)
    assert result.exit_code == 0, result.stderr
    assert (tmp_path / "farm.png").read_bytes() == (tmp_path / "local.png").read_bytes()


def test_unreachable_scheduler(frames, tmp_path):
    import socket
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    result = run(frames / "a.strokes", "-o", tmp_path / "x.png", "--scheduler", f"tcp://127.0.0.1:{port}")
    assert result.exit_code == 1
    assert f"cannot reach the dask scheduler at tcp://127.0.0.1:{port}" in result.stderr
    assert not (tmp_path / "x.png").exists()


def flaky(marker, fail_times):
    """Fails the first ``fail_times`` calls (counted in the file ``marker``), then returns the count."""
    count = int(open(marker).read()) + 1 if os.path.exists(marker) else 1
    with open(marker, "w") as f:
        f.write(str(count))
    if count <= fail_times:
        raise RuntimeError(f"attempt {count} failed")
    return count


def test_farm_retries_then_names_the_failed_frame(tmp_path):
    import sys

    import cloudpickle

    from strokefmt.format.errors import StrokeError
    from strokefmt.render.farm import Farm
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    with Farm(workers=2, retries=2) as farm:
        ok = str(tmp_path / "ok"), 2  # fails twice, the third try succeeds
        bad = str(tmp_path / "bad"), 99
        assert list(farm.map_ordered(flaky, [ok], ["frame-0.strokes"])) == [3]
        with pytest.raises(StrokeError) as err:
            list(farm.map_ordered(flaky, [(str(tmp_path / "fine"), 0), bad], ["frame-0.strokes", "frame-1.strokes"]))
    assert str(err.value).startswith("frame-1.strokes: failed on the farm after 2 retries: attempt 3 failed")


def test_a_frame_like_the_one_before_is_not_drawn_again(frames, tmp_path, monkeypatch):
    import strokefmt.render.farm as farm
    held = tmp_path / "held"
    held.mkdir()
    names = ["f-000", "f-000", "f-000", "f-003", "f-003", "f-005"]  # a hold of three frames, then of two
    for i, name in enumerate(names):
        os.link(frames / f"{name}.strokes", held / f"h-{i}.strokes")
    calls = []
    drawn = farm.render_window
    monkeypatch.setattr(farm, "render_window", lambda *a: calls.append(1) or drawn(*a))
    result = run(held / "h-%d.strokes", "-o", tmp_path / "held.mp4", "--width", 320)
    assert result.exit_code == 0, result.stderr
    assert len(calls) == 3
    _, video = decode_video(tmp_path / "held.mp4")
    assert len(video) == 6
    # the same video, byte for byte, as drawing every frame
    import strokefmt.render.job_frames as job_frames
    monkeypatch.setattr(job_frames, "_unchanged", lambda *a: False)
    assert run(held / "h-%d.strokes", "-o", tmp_path / "drawn.mp4", "--width", 320).exit_code == 0
    assert len(calls) == 3 + 6
    assert (tmp_path / "drawn.mp4").read_bytes() == (tmp_path / "held.mp4").read_bytes()


def test_frames_drawn_side_by_side_give_the_bytes_of_drawing_them_one_at_a_time(frames, tmp_path, monkeypatch):
    import strokefmt.kernels as kernels
    import strokefmt.render.job_frames as job_frames
    monkeypatch.setattr(kernels.os, "sched_getaffinity", lambda pid: {0, 1, 2})  # three cores: three frames at once
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / "side.mp4", "--width", 320).exit_code == 0
    monkeypatch.setattr(job_frames, "MAX_FRAMES_AT_ONCE", 1)
    assert run(frames / "f-%03d.strokes", "-o", tmp_path / "one.mp4", "--width", 320).exit_code == 0
    assert (tmp_path / "side.mp4").read_bytes() == (tmp_path / "one.mp4").read_bytes()


def test_a_threads_share_caps_its_kernels_only_within_the_block(monkeypatch):
    import threading

    from strokefmt.kernels import thread_share, threads
    monkeypatch.setattr("strokefmt.kernels.os.sched_getaffinity", lambda pid: set(range(8)))
    seen = {}
    with thread_share(3):
        seen["inside"] = threads()
        other = threading.Thread(target=lambda: seen.setdefault("other thread", threads()))
        other.start()
        other.join()
        with thread_share(20):
            seen["more than the cores"] = threads()
    seen["after"] = threads()
    assert seen == {"inside": 3, "other thread": 8, "more than the cores": 8, "after": 8}
