"""img2strokes on a 12-megapixel photo: time and peak memory, beside the image's
own size and the cost of the imports alone (measured in the same run)."""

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

WRAPPER = ("import os, subprocess, sys; p = subprocess.Popen(sys.argv[1:]); _, st, ru = os.wait4(p.pid, 0); "
           "print(ru.ru_maxrss, os.waitstatus_to_exitcode(st), file=sys.stderr)")


SLIC_ALONE = ("import sys, numpy as np; from skimage.io import imread; from skimage.segmentation import slic; "
              "img = imread(sys.argv[1])[..., :3] / 255.0; "
              "slic(img, n_segments=4000, compactness=5, sigma=0.5, convert2lab=True, start_label=0, "
              "enforce_connectivity=True, channel_axis=-1)")


def measure(cmd):
    t = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", WRAPPER, *cmd], capture_output=True, text=True)
    dt = time.perf_counter() - t
    rss, status = out.stderr.split()[-2:]
    assert status == "0", out.stderr
    return dt, int(rss) / 1024


def main():
    from skimage import data, transform

    from strokefmt.imaging.imageio import write_image
    with tempfile.TemporaryDirectory() as tmp:
        photo = Path(tmp) / "photo12.png"
        img = transform.resize(data.astronaut().astype(np.float32) / 255, (3000, 4000), order=1)
        write_image(str(photo), np.dstack([img, np.ones(img.shape[:2])]).astype(np.float32), blend="srgb")
        t, rss = measure([str(BIN / "img2strokes"), str(photo), "-o", str(Path(tmp) / "p.strokes")])
        tk, rssk = measure([str(BIN / "img2strokes"), str(photo), "--method", "kasao", "-o", str(Path(tmp) / "k.strokes")])
        ts, rsss = measure([sys.executable, "-c", SLIC_ALONE, str(photo)])
        t0, rss0 = measure([sys.executable, "-c", "import numpy, scipy.ndimage, OpenImageIO, skimage, click"])
        mb8, mbf = 3000 * 4000 * 3 / 2 ** 20, 3000 * 4000 * 4 * 4 / 2 ** 20
        print(f"img2strokes on 4000x3000 (12 Mpixel): {t:.2f} s, peak RSS {rss:.0f} MB; imports alone "
              f"{t0:.2f} s / {rss0:.0f} MB; the image is {mb8:.0f} MB as 8-bit RGB, {mbf:.0f} MB as float RGBA "
              f"(peak beyond imports = {(rss - rss0) / mbf:.1f}x the float image)")
        print(f"img2strokes --method kasao: {tk:.2f} s, peak RSS {rssk:.0f} MB; scikit-image's slic alone on the "
              f"same photo (reading it, its Lab and its segments, as our Kasao called it until 2026-12): "
              f"{ts:.2f} s, {rsss:.0f} MB")


if __name__ == "__main__":
    main()
