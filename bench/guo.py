"""Guo's pipeline as a user runs it (issue 24): the library from Starry Night, the 1000 x 1000 photo painted
with its ground, rendered with --fuse; whole processes, seconds a megapixel, each run with a cache folder of
its own (the steps share what they segment, as a user's do; nothing is left from an earlier run).  The
baseline in the same run is scikit-learn's MeanShift on the painter's seeds, imported and fitted in a process
of its own, which the pipeline ran twice (painter and fusion) before its mean shift was compiled
(bench/example.py has the stages).  This machine's timings wander, so the pipeline runs BENCH_REPEAT times
(3) beside its baseline, and the medians are given too.

    python bench/guo.py
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render import BIN, process  # noqa: E402

PAINTING = Path(__file__).resolve().parents[2] / "shared" / "data" / "paintings" / "starry_night.jpg"
SKLEARN = """
import time; t = time.perf_counter()
import numpy as np
from skimage import color, data, transform
from sklearn.cluster import MeanShift
small = color.rgb2lab(transform.resize(data.astronaut() / 255, (96, 96), anti_aliasing=True))
yy, xx = np.mgrid[0:96, 0:96]
f = np.column_stack([small.reshape(-1, 3) / 8.0, xx.ravel() / 12.0, yy.ravel() / 12.0])
MeanShift(bandwidth=1.0, seeds=np.unique(np.round(f / 2.0) * 2.0, axis=0)).fit(f)
"""


def pipeline(tmp: Path) -> dict:
    """The seconds of each step, in a fresh cache folder."""
    os.environ["STROKEFMT_CACHE"] = str(tmp / "cache")
    steps = {
        "library": [BIN / "strokes-brushes", PAINTING, "-o", tmp / "lib"],
        "paint": [BIN / "img2strokes", tmp / "photo.png", "--method", "guo", "--example", PAINTING, "--library",
                  tmp / "lib", "--ground-out", tmp / "ground.png", "-o", tmp / "p.strokes"],
        "render --fuse": [BIN / "strokes-render", tmp / "p.strokes", "-o", tmp / "p.png", "--brushes", tmp / "lib",
                          "--ground", tmp / "ground.png", "--fuse", tmp / "photo.png"],
    }
    times = {}
    for name, cmd in steps.items():
        times[name], rss = process(*cmd)
        print(f"  - {name}: {times[name]:.1f} s, peak {rss:.0f} MB")
    return times


def main() -> None:
    runs, bases = [], []
    for k in range(int(os.environ.get("BENCH_REPEAT", "3"))):
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            subprocess.run([sys.executable, "-c", "from skimage import data, io, transform; "
                            f"io.imsave('{tmp / 'photo.png'}', (transform.resize(data.astronaut(), (1000, 1000), "
                            "anti_aliasing=True) * 255).astype('uint8'))"], check=True)
            print(f"- run {k + 1}:")
            runs.append(pipeline(tmp))
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", SKLEARN], check=True)
        bases.append(time.perf_counter() - t)
        total = sum(runs[-1].values())
        print(f"  Guo's pipeline, 1 megapixel: {total:.1f} s/MP (goal 8), of which paint + render (each photo after "
              f"the first, the library made) {total - runs[-1]['library']:.1f} s; scikit-learn's MeanShift alone, "
              f"import and fit in a process: {bases[-1]:.1f} s")
    totals = [sum(r.values()) for r in runs]
    print(f"Median of {len(runs)}: {statistics.median(totals):.1f} s/MP; paint + render "
          f"{statistics.median([t - r['library'] for t, r in zip(totals, runs)]):.1f} s; the baseline "
          f"{statistics.median(bases):.1f} s")


if __name__ == "__main__":
    main()
