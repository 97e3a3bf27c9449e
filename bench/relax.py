"""strokes-relax against primitive's approach, measured in the same run.

The baseline is primitive's algorithm (fogleman/primitive: shapes added one
at a time, each the best of random candidates hill-climbed, its colour in
closed form from the covered pixels), run here with the same rasterizer at
primitive's working size of 256 pixels, to 100 rotated rectangles; its time
is the budget of strokes-relax (growth at a coarser working size, then
Haeberli's relaxation of all the strokes).  RMSE is measured on the
strokes-render output at 256 pixels against the target, in sRGB, 0..1.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from strokefmt.imaging.imageio import encode_pixels  # noqa: E402
from strokefmt.methods.haeberli.relax import RelaxOptions, approximate  # noqa: E402
from strokefmt.render import render  # noqa: E402


def rmse(painting, target):
    h, w = target.shape[:2]
    out = encode_pixels(render(painting, w, h), "linear", "uint8")[..., :3]
    return float(np.sqrt(((out - target) ** 2).mean()))


def main():
    from skimage import data, transform
    for name in ("astronaut", "chelsea"):
        img = getattr(data, name)().astype(np.float32) / 255
        target = transform.resize(img, (256, round(256 * img.shape[1] / img.shape[0])), anti_aliasing=True)
        target = target[:, :256] if target.shape[1] >= 256 else target
        t = time.perf_counter()
        base = approximate(target, RelaxOptions(count=100, work_size=256, iterations=0, seed=1))
        budget = time.perf_counter() - t
        curve = ", ".join(f"{k}: {rmse(type(base)(base.header, base.strokes[:k]), target):.4f}" for k in (10, 25, 50))
        print(f"{name}: primitive's approach, 100 rects: RMSE {rmse(base, target):.4f} in {budget:.1f} s "
              f"(after {curve} strokes)")
        t = time.perf_counter()
        ours = approximate(target, RelaxOptions(count=100, work_size=96, seconds=budget, growth_share=0.5, seed=1))
        print(f"{name}: strokes-relax, 100 rects in the same time: RMSE {rmse(ours, target):.4f} in "
              f"{time.perf_counter() - t:.1f} s")


if __name__ == "__main__":
    main()
