"""The painted video on clips of several kinds (issue 37, item 3): 10 s of 1080p at 25 fps, a pan over a busy
photo, a zoom into another, a camera that shakes over a texture; video2strokes then strokes-render to MP4, each
beside a plain decode + H.264 encode of the same clip in the same run (goal: the two steps in 60 s a clip).

    python bench/video_clips.py              # all three, 250 frames each
    BENCH_FRAMES=50 python bench/video_clips.py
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
W, H = 1920, 1080


def _photo(name: str, h: int, w: int) -> np.ndarray:
    from skimage import color, data, transform
    image = getattr(data, name)()
    if image.ndim == 2:
        image = color.gray2rgb(image)
    return (transform.resize(image[..., :3] / 255, (h, w), order=1) * 255).astype(np.uint8)


def pan(k: int, frames: int, state={}):
    """Across scikit-image's coffee, left to right and a little down."""
    if "pan" not in state:
        state["pan"] = _photo("coffee", H + 120, W + 3 * frames + 8)
    big = state["pan"]
    dy = int(round(60 * k / max(frames - 1, 1)))
    return big[dy:dy + H, 3 * k:3 * k + W]


def zoom(k: int, frames: int, state={}):
    """Into scikit-image's chelsea, to twice the size at the end."""
    from skimage import transform
    if "zoom" not in state:
        state["zoom"] = _photo("chelsea", 2 * H, 2 * W)
    big = state["zoom"]
    scale = 1 + k / max(frames - 1, 1)
    ch, cw = int(2 * H / scale), int(2 * W / scale)
    y0, x0 = (2 * H - ch) // 2, (2 * W - cw) // 2
    return (transform.resize(big[y0:y0 + ch, x0:x0 + cw] / 255, (H, W), order=1) * 255).astype(np.uint8)


def shake(k: int, frames: int, state={}):
    """A hand-held camera over a busy texture (scikit-image's gravel, grey): jitter of up to 12 pixels."""
    if "shake" not in state:
        state["shake"] = _photo("gravel", H + 40, W + 40)
        state["rng"] = np.random.default_rng(7)
    dy, dx = state["rng"].integers(0, 25, 2)
    return state["shake"][dy:dy + H, dx:dx + W]


def make_clip(path: Path, frame) -> None:
    from strokefmt.render.video import VideoWriter
    with VideoWriter(str(path), W, H, 25) as writer:
        for k in range(FRAMES):
            writer.write(np.ascontiguousarray(frame(k, FRAMES)))


def transcode(src: Path, out: Path) -> float:
    from strokefmt.render.video import VideoWriter, read_frames
    t = time.perf_counter()
    frames = read_frames(str(src))
    next(frames)
    with VideoWriter(str(out), W, H, 25) as writer:
        for f in frames:
            writer.write(f)
    return time.perf_counter() - t


def run(*cmd) -> float:
    t = time.perf_counter()
    subprocess.run([str(c) for c in cmd], check=True)
    return time.perf_counter() - t


def main() -> None:
    print(f"clip | video2strokes | strokes-render to MP4 | both | strokes a frame | baseline: decode + encode "
          f"({FRAMES} frames of {W} x {H})")
    for frame in (pan, zoom, shake):
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            src = tmp / "clip.mp4"
            make_clip(src, frame)
            base = transcode(src, tmp / "copy.mp4")
            paint = run(BIN / "video2strokes", src, "-o", tmp / "f-%04d.strokes")
            render = run(BIN / "strokes-render", tmp / "f-%04d.strokes", "-o", tmp / "painted.mp4")
            info = subprocess.run([str(BIN / "strokes-info"), str(tmp / "f-0100.strokes")], capture_output=True,
                                  text=True).stdout.split("\n", 1)[0]
            count = info.split(", ")[1].split(" ")[0] if ", " in info else "?"
            print(f"{frame.__name__} | {paint:.1f} s | {render:.1f} s | {paint + render:.1f} s | {count} | {base:.1f} s",
                  flush=True)


if __name__ == "__main__":
    main()
