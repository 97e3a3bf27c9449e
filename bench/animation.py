"""Speed of the animation tools (issue 7), each beside a baseline measured in the same run.

    python bench/animation.py                 # 10 s of 1080p video at 25 fps
    BENCH_FRAMES=50 python bench/animation.py # shorter
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BIN = Path(sys.executable).parent
FRAMES = int(os.environ.get("BENCH_FRAMES", "250"))


def clock(func, *args, **kwargs):
    t = time.perf_counter()
    result = func(*args, **kwargs)
    return time.perf_counter() - t, result


def run(*cmd):
    t = time.perf_counter()
    subprocess.run([str(c) for c in cmd], check=True)
    return time.perf_counter() - t


def matching():
    from scipy.optimize import linear_sum_assignment
    from scipy.spatial import cKDTree
    from scipy.spatial.distance import cdist

    sys.path.insert(0, str(ROOT / "tests"))
    from conftest import make_painting

    from strokefmt.format.painting import Painting
    from strokefmt.ops.match import features, match

    print("## Matching two paintings (strokes-lerp)")
    for n in (100_000, 1_000_000):
        a = make_painting(n, seed=1, width=4000, height=3000)
        rng = np.random.default_rng(3)
        perm = rng.permutation(n)
        s = a.strokes[perm].copy()
        s["x"] += rng.uniform(-0.5, 0.5, n)
        b = Painting(a.header, s)
        t, m = clock(match, a, b)
        right = (perm[m.ib] == m.ia).mean()
        fa, fb = features(a), features(b)
        t_tree, _ = clock(lambda: cKDTree(fb).query(fa))
        print(f"- {n} strokes a side, bucketed assignment: {t:.2f} s, {100 * right:.1f} % of the moved strokes "
              f"found again; baseline, a KD-tree nearest neighbour for each stroke (no one-to-one matching): "
              f"{t_tree:.2f} s")
    fa, fb = features(a)[:2000], features(b)[:2000]
    t_exact, _ = clock(lambda: linear_sum_assignment(cdist(fa, fb)))
    print(f"- the exact assignment (scipy linear_sum_assignment) of 2000 a side, the most done exactly: "
          f"{t_exact:.2f} s")


def make_video(path, frames, w=1920, h=1080):
    """A camera panning over scikit-image's astronaut (upscaled), 25 fps."""
    from skimage import data, transform

    from strokefmt.render.video import VideoWriter
    big = (transform.resize(data.astronaut() / 255, (h + 200, w + 2 * frames + 8), order=1) * 255).astype(np.uint8)
    with VideoWriter(str(path), w, h, 25) as writer:
        for k in range(frames):
            dy = int(round(60 + 40 * np.sin(k / 40)))
            writer.write(big[dy:dy + h, 2 * k:2 * k + w])


def video(tmp):
    import av
    from skimage.registration import optical_flow_ilk

    from strokefmt.methods.litwinowicz.coherent import _scaled

    print(f"## A painted video: {FRAMES} frames of 1080p ({FRAMES / 25:.0f} s at 25 fps)")
    src = tmp / "clip.mp4"
    t_make = clock(make_video, src, FRAMES)[0]
    # baseline: decoding and encoding the same frames with nothing in between (a transcode through PyAV)
    def transcode():
        from strokefmt.render.video import VideoWriter, read_frames
        frames = read_frames(str(src))
        next(frames)
        with VideoWriter(str(tmp / "copy.mp4"), 1920, 1080, 25) as writer:
            for f in frames:
                writer.write(f)
    t_transcode = clock(transcode)[0]
    t_paint = run(BIN / "video2strokes", src, "-o", tmp / "f-%04d.strokes")
    t_render = run(BIN / "strokes-render", tmp / "f-%04d.strokes", "-o", tmp / "painted.mp4")
    # the flow call alone, on one pair of frames at the flow scale
    with av.open(str(src)) as c:
        pair = [f.to_ndarray(format="gray").astype(np.float32) / 255 for _, f in zip(range(2), c.decode(video=0))]
    small = [_scaled(p, 400) for p in pair]
    t_flow = clock(optical_flow_ilk, small[0], small[1], radius=7, num_warp=3)[0]
    from strokefmt.imaging.flow import optical_flow_ilk as ours
    ours(small[0], small[1], radius=7, warps=3)  # warm
    t_ours = clock(ours, small[0], small[1], radius=7, warps=3)[0]
    n = len([p for p in os.listdir(tmp) if p.endswith(".strokes")])
    print(f"- (making the test clip: {t_make:.1f} s)")
    print(f"- video2strokes: {t_paint:.1f} s ({t_paint / n:.2f} s a frame); its flow (closed-form 2x2 solves) "
          f"{t_ours:.3f} s a frame, scikit-image's optical_flow_ilk at 400 px {t_flow:.3f} s")
    print(f"- strokes-render to MP4: {t_render:.1f} s ({t_render / n:.2f} s a frame)")
    print(f"- whole painted video: {t_paint + t_render:.1f} s; baseline, a plain decode + H.264 encode of the "
          f"same clip: {t_transcode:.1f} s")
    return tmp / "f-%04d.strokes", n


def farm(tmp, pattern, n):
    print("## The render farm: the same frames, local and on a LocalCluster of 2 workers")
    k = min(n, 50)
    sub = tmp / "sub"
    sub.mkdir()
    for i in range(k):
        os.link(str(pattern) % i, sub / f"g-{i:04d}.strokes")
    t_local = run(BIN / "strokes-render", sub / "g-%04d.strokes", "-o", tmp / "local.mp4")
    t_farm = run(BIN / "strokes-render", sub / "g-%04d.strokes", "-o", tmp / "farm.mp4", "--workers", 2)
    same = (tmp / "local.mp4").read_bytes() == (tmp / "farm.mp4").read_bytes()
    print(f"- {k} frames of 1080p: local {t_local:.1f} s, farm {t_farm:.1f} s (overhead {t_farm - t_local:+.1f} s, "
          f"{t_farm / t_local:.2f}x, cluster start-up included); same bytes: {same}")


def main():
    matching()
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        pattern, n = video(tmp)
        farm(tmp, pattern, n)


if __name__ == "__main__":
    main()
