"""strokes-relax beside Geometrize and primitive, measured in the same run (issue 17).

Baselines, on the same photos (skimage's, 256 px wide), 100 shapes, alpha 128/255:

- **Geometrize**, its own C++ library (github.com/Tw1ddle/geometrize-lib) built here by g++ with
  bench/geometrize_driver.cpp, when GEOMETRIZE_SRC names a checkout (the folder holding ``geometrize/``);
  its ImageRunner defaults: 50 candidates, 100 mutations, one hill climb a core.  Its time is the steps' own.
- **primitive's algorithm in our compiled code**: primitive's search (1000 random shapes, 16 climbs, age
  100: model.go's Step) without the relaxation, always run.

strokes-relax runs with its defaults but Geometrize's alpha (its own default is auto), and with --seconds at
fractions of Geometrize's time (or of primitive's when Geometrize is not built).  Every RMSE is of
strokes-render's output at 256 px (anti-aliased, blended as the painting says) against the 8-bit photo, on 0..1
sRGB; times are of the search, reading and writing left
out.  Last, 1000 shapes on a 1024 px photo.

    GEOMETRIZE_SRC=path/to/geometrize-lib python bench/relax.py [--quick]
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from strokefmt.imaging.imageio import encode_pixels  # noqa: E402
from strokefmt.methods.haeberli.relax import RelaxOptions, approximate  # noqa: E402
from strokefmt.render import render  # noqa: E402
from strokefmt.render.colour import painting_blend  # noqa: E402

PHOTOS = ("rocket", "astronaut", "coffee", "chelsea")
#: Our shape names and Geometrize's ShapeTypes bits (shapetypes.h).
SHAPES = {"rotated-rectangle": 2, "triangle": 4, "rotated-ellipse": 16}


def photo(name: str, width: int = 256) -> np.ndarray:
    from skimage import data, transform
    img = getattr(data, name)()[..., :3]
    h, w = img.shape[:2]
    small = transform.resize(img, (round(h * width / w), width), anti_aliasing=True)
    return np.round(small * 255).astype(np.uint8)


def rendered_rmse(painting, target8) -> float:
    h, w = target8.shape[:2]
    blend = painting_blend(painting.header)
    out = np.round(encode_pixels(render(painting, w, h, blend=blend), blend, "uint8")[..., :3] * 255) / 255.0
    return float(np.sqrt(((out - target8 / 255.0) ** 2).mean()))


def build_geometrize(work: Path):
    source = os.environ.get("GEOMETRIZE_SRC")
    if not source:
        return None
    root = Path(source)
    units = sorted(str(p) for p in (root / "geometrize").rglob("*.cpp"))
    driver = work / "geometrize_driver"
    subprocess.run(["g++", "-O3", "-std=c++17", "-pthread", "-I", str(root / "geometrize"),
                    str(Path(__file__).with_name("geometrize_driver.cpp")), *units, "-o", str(driver)], check=True)
    return driver


def geometrize(driver, target8, kind: str, work: Path):
    h, w = target8.shape[:2]
    raw, out = work / "in.rgba", work / "out.rgba"
    np.dstack([target8, np.full((h, w), 255, np.uint8)]).tofile(raw)
    seconds, added = subprocess.run([str(driver), str(raw), str(w), str(h), str(SHAPES[kind]), "100", "50", "100",
                                     "128", "9001", str(out)], check=True, capture_output=True, text=True).stdout.split()
    pixels = np.fromfile(out, np.uint8).reshape(h, w, 4)[..., :3] / 255.0
    return float(np.sqrt(((pixels - target8 / 255.0) ** 2).mean())), float(seconds)


def ours(target8, kind: str, **options):
    started = time.perf_counter()
    painting = approximate(target8 / 255.0, RelaxOptions(count=options.pop("count", 100), shapes=(kind,),
                                                         alpha=128 / 255, seed=1, **options))
    took = time.perf_counter() - started
    return rendered_rmse(painting, target8), took


def compare(name: str, kind: str, driver, work: Path) -> None:
    target8 = photo(name)
    flat = float(np.sqrt(((target8 / 255.0 - (target8 / 255.0).reshape(-1, 3).mean(0)) ** 2).mean()))
    base_rmse, base_time = ours(target8, kind, candidates=1000, climbs=16, age=100, iterations=0)
    line = f"{name:9s} {kind:17s} flat {flat:.4f} | primitive's search {base_rmse:.4f} in {base_time:5.2f} s"
    budget = base_time
    if driver is not None:
        geo_rmse, geo_time = geometrize(driver, target8, kind, work)
        line += f" | Geometrize {geo_rmse:.4f} in {geo_time:5.2f} s"
        budget, goal = geo_time, geo_rmse
    else:
        goal = base_rmse
    mine, mine_time = ours(target8, kind)
    line += f" | strokes-relax defaults {mine:.4f} in {mine_time:4.2f} s |"
    for share in (0.25, 0.5, 1.0, 3.0, 6.0):  # the anytime curve: more time must keep lowering the error
        rmse, _ = ours(target8, kind, seconds=share * budget)
        line += f" {share:g}x time: {rmse:.4f} ({(goal - rmse) / goal:+.0%})"
    print(line, flush=True)


def thousand() -> None:
    target8 = photo("astronaut", 1024)
    for work_size in (256, 512):
        rmse, took = ours(target8, "rotated-rectangle", count=1000, work_size=work_size)
        print(f"1000 rotated rectangles, 1024 px astronaut, working at {work_size} px: {took:.1f} s, "
              f"RMSE at 1024 px {rmse:.4f}", flush=True)


def main() -> None:
    quick = "--quick" in sys.argv
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        driver = build_geometrize(work)
        if driver is None:
            print("GEOMETRIZE_SRC not set: Geometrize is not built; primitive's search is the baseline")
        for kind in SHAPES:
            for name in PHOTOS[:2] if quick else PHOTOS:
                compare(name, kind, driver, work)
    thousand()


if __name__ == "__main__":
    main()
