"""Hertzmann's painter and path strokes, each figure beside a baseline measured in the same run.

    python bench/hertzmann.py

- img2strokes --method hertzmann on a 1 Mpixel photo, each style, whole process; beside the default
  (Haeberli) painter of the same photo.
- Rendering the impressionist painting at the photo's size and at 8000 pixels wide; beside the Haeberli
  painting of the same photo at the same sizes.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
STYLES = ("impressionist", "expressionist", "colorist-wash", "pointillist")


def run(*cmd) -> float:
    t = time.perf_counter()
    subprocess.run([str(c) for c in cmd], check=True)
    return time.perf_counter() - t


def info(path) -> dict:
    out = subprocess.run([str(BIN / "strokes-info"), "--json", str(path)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def main():
    from skimage import data, io, transform
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        photo = tmp / "photo.png"
        io.imsave(photo, (transform.resize(data.chelsea() / 255, (750, 1333), anti_aliasing=True) * 255)
                  .astype(np.uint8))
        t_base = run(BIN / "img2strokes", photo, "-o", tmp / "haeberli.strokes")
        print(f"1 Mpixel photo (1333 x 750): img2strokes (Haeberli, default) {t_base:.1f} s, "
              f"{info(tmp / 'haeberli.strokes')['count']} strokes")
        for style in STYLES:
            out = tmp / f"{style}.strokes"
            t = run(BIN / "img2strokes", photo, "--method", "hertzmann", "--style", style, "-o", out)
            i = info(out)
            print(f"  --method hertzmann --style {style}: {t:.1f} s, {i['count']} strokes, {i['records']} records, "
                  f"RMSE by layer {i['meta']['rmse']}")
        for width in (1333, 8000):
            t_h = run(BIN / "strokes-render", tmp / "impressionist.strokes", "-o", tmp / "h.png", "--width", width)
            t_b = run(BIN / "strokes-render", tmp / "haeberli.strokes", "-o", tmp / "b.png", "--width", width)
            print(f"render at {width} px wide: the impressionist painting (path strokes) {t_h:.1f} s; "
                  f"the Haeberli painting (stamps) {t_b:.1f} s")


if __name__ == "__main__":
    main()
