"""Process videos (issue 36): ``strokes-render PAINTING -o v.mp4 --laid-down 10`` (250 frames at 25 fps, 1080
px high) beside its baseline in the same run, one still render of the painting plus the encoding of 250 frames.

The baseline's encoding is timed on the process video's own frames (drawn beforehand, untimed, and held in
memory), so both sides encode the same pictures; the still render is the whole ``strokes-render`` process.
Paintings of about 10,000 strokes from three photos of skimage: Haeberli's stamps, Hertzmann's path strokes, Kasao
and Miyata's partition (``--brush curved``), and the Haeberli painting in oil.  Also: the last frame against the
still render (RMSE in 8-bit levels, after H.264 at CRF 18).

    python bench/process_video.py [--quick]      # --quick: one photo
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BIN = Path(sys.executable).parent
PHOTOS = ("astronaut", "coffee", "chelsea")
PAINTERS = {  # label: img2strokes options, strokes-render options
    "haeberli": (["--count", "10000"], []),
    "hertzmann": (["--method", "hertzmann"], []),
    "kasao, curved partition": (["--method", "kasao"], ["--brush", "curved"]),
    "haeberli in oil": (["--count", "10000"], ["--medium", "oil"]),
}
SECONDS, FPS, BOX = 10, 25, "1920x1080"


def timed(command) -> float:
    start = time.perf_counter()
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{command[:3]} failed: {result.stderr[-800:]}")
    return time.perf_counter() - start


def encoding_seconds(painting_path: Path, render_options, out: Path) -> float:
    """Seconds to encode the process video's own 250 frames, drawn beforehand and held as 8-bit frames."""
    from strokefmt import decode
    from strokefmt.format.painting import Painting
    from strokefmt.render.job import RenderJob
    from strokefmt.render.job_inputs import read_for
    from strokefmt.render.process import LaidDown, stroke_counts
    from strokefmt.render.sizing import output_size
    from strokefmt.render.video import VideoWriter, frame_rgb8

    job = RenderJob(str(out), fit=tuple(int(v) for v in BOX.split("x")),
                    brush=render_options[1] if render_options[:1] == ["--brush"] else None,
                    medium=render_options[1] if render_options[:1] == ["--medium"] else None)
    painting = read_for(job, str(painting_path), lambda path: Painting(*decode(Path(path).read_bytes())))
    w, h = output_size(painting.header, **job.size())
    options = job.options([], None)
    painter = LaidDown(painting, w, h, options)
    frames = []
    for count in stroke_counts(painter.weights("area"), SECONDS * FPS):
        painter.advance(int(count))
        frames.append(frame_rgb8(painter.frame(), options.blend))
    del painter
    start = time.perf_counter()
    with VideoWriter(str(out), w, h, FPS) as writer:
        for frame in frames:
            writer.write(frame)
    return time.perf_counter() - start


def last_frame_rmse(video: Path, still: Path) -> float:
    import av

    from strokefmt.imaging.imageio import load_image
    with av.open(str(video)) as container:
        for frame in container.decode(container.streams.video[0]):
            last = frame.to_ndarray(format="rgb24")
    image = np.round(load_image(str(still), 10**8)[..., :3] * 255)
    h, w = image.shape[:2]
    return float(np.sqrt(((last[:h, :w].astype(float) - image) ** 2).mean()))


def main() -> None:
    import skimage.data
    import skimage.io

    photos = PHOTOS[:1] if "--quick" in sys.argv else PHOTOS
    print(f"Process video: {SECONDS} s at {FPS} fps ({SECONDS * FPS} frames), fit in {BOX}; "
          "baseline = still render + encoding the same 250 frames, in this run.\n")
    print("| photo | painting | strokes | still s | encode s | baseline s | --laid-down s | ratio | last frame "
          "RMSE (levels) |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name in photos:
            photo = tmp / f"{name}.png"
            skimage.io.imsave(photo, getattr(skimage.data, name)()[..., :3], check_contrast=False)
            for label, (paint_options, render_options) in PAINTERS.items():
                src = tmp / f"{name}-{label.split()[0]}.strokes"
                if not src.exists():
                    subprocess.run([BIN / "img2strokes", photo, "-o", src, *paint_options], check=True)
                strokes = subprocess.run([BIN / "strokes-info", src], capture_output=True, text=True).stdout
                count = strokes.split(" binary, ")[1].split(" strokes")[0]
                still = tmp / "still.png"
                still_s = timed([BIN / "strokes-render", src, "-o", still, "--fit", BOX, *render_options])
                encode_s = encoding_seconds(src, render_options, tmp / "baseline.mp4")
                video = tmp / "process.mp4"
                ours = timed([BIN / "strokes-render", src, "-o", video, "--laid-down", SECONDS, "--fps", FPS,
                              "--fit", BOX, *render_options])
                base = still_s + encode_s
                print(f"| {name} | {label} | {count} | {still_s:.2f} | {encode_s:.2f} | {base:.2f} | {ours:.2f} | "
                      f"{ours / base:.2f} | {last_frame_rmse(video, still):.2f} |", flush=True)


if __name__ == "__main__":
    main()
