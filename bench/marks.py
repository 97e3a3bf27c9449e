"""The marks of the oil medium (issue 34), each figure beside its baseline measured in the same run.

- **Lone strokes** (a rect and an ellipse of size 60 on a 100 px canvas, three directions) at ``--scale`` 4, 8
  and 16: perimeter over the convex hull's, solidity (area over the hull's), and the texture inside (mean
  |L - its 5 x 5 box mean| over the mark eroded by 6 px, over their mean L).  Baseline: the same stroke flat.
- **A lone path stroke** (9 circle records 8.75 px apart, size 24, ``--scale 8``): the part of its flat
  footprint (eroded by 4 px) that shows the wash, and how far its luminance along the centre line strays from
  its 9-pixel running mean.
- **Specks and cost** on paintings that cover their canvas (Im2Oil's, Haeberli's and Hertzmann's painters on
  three photos of skimage): the part of the 8x pixels that show the wash (a magenta wash, so that no paint is
  taken for it), and the whole ``strokes-render --scale 8`` process in oil beside the same painting flat.
- ``--print``: the ``make demo`` painting 20,000 px wide, in oil and flat (minutes).

    python bench/marks.py [--print]
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy import ndimage

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
BIN = Path(sys.executable).parent
LUMA = np.array([0.2126, 0.7152, 0.0722])
PAINTERS = {"tong": ["--method", "tong", "--fineness", "4"], "haeberli": [],
            "hertzmann": ["--method", "hertzmann"]}
PHOTOS = ("astronaut", "coffee", "chelsea")


def timed(command) -> tuple[float, float]:
    """(seconds, peak GB) of a whole process, by GNU time."""
    result = subprocess.run(["/usr/bin/time", "-f", "%e %M", *map(str, command)], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{command[:3]} failed: {result.stderr[-800:]}")
    seconds, kb = result.stderr.strip().splitlines()[-1].split()
    return float(seconds), int(kb) / 1e6


def lone_strokes() -> None:
    from test_medium_marks import lone, outline_and_texture

    from strokefmt.render import render
    from strokefmt.render.medium import MEDIA
    print("| stroke | render | perimeter / hull's at 8x | solidity at 8x | texture at 4x, 8x, 16x |")
    print("|---|---|---|---|---|")
    for shape, direction in (("rect", 0.0), ("rect", 30.0), ("ellipse", 115.0)):
        for label, medium in (("flat (baseline)", None), ("oil", MEDIA["oil"])):
            got = {s: outline_and_texture(render(lone(shape, direction), 100 * s, 100 * s, medium=medium))
                   for s in (4, 8, 16)}
            print(f"| {shape} at {direction:g} deg | {label} | {got[8][0]:.3f} | {got[8][1]:.3f} | "
                  + ", ".join(f"{got[s][2]:.4f}" for s in (4, 8, 16)) + " |", flush=True)


def lone_path() -> None:
    from test_medium_marks import lone_path as path
    from test_medium_marks import srgb

    from strokefmt.render import render
    from strokefmt.render.medium import MEDIA
    p = path()
    flat = srgb(render(p, 800, 800))
    footprint = ndimage.binary_erosion(np.abs(flat[..., :3] - 1).max(axis=-1) > 0.5, iterations=4)
    for label, image in (("flat (baseline)", flat), ("oil", srgb(render(p, 800, 800, medium=MEDIA["oil"])))):
        wash = (np.abs(image[..., :3] - 1).max(axis=-1) < 0.1) & footprint
        lum = image[..., :3] @ LUMA
        ys, xs = np.nonzero(footprint)
        line = lum[int(round(ys.mean())), xs.min() + 40:xs.max() - 40]
        stray = np.abs(line - ndimage.uniform_filter1d(line, 9)) / line.mean()
        print(f"lone path, {label}: wash in its eroded footprint {100 * wash.sum() / footprint.sum():.2f} %, "
              f"centre line strays {100 * stray.mean():.2f} % on average, {100 * stray.max():.2f} % at most",
              flush=True)


def specks_and_cost(work: Path) -> None:
    from skimage import data, io

    from strokefmt.imaging.imageio import load_image
    print("\n| photo | painter | wash at 8x, oil | oil render | flat render (baseline) | oil / flat | peak GB, oil |")
    print("|---|---|---|---|---|---|---|")
    for name in PHOTOS:
        image = work / f"{name}.png"
        io.imsave(image, getattr(data, name)()[..., :3])
        for painter, args in PAINTERS.items():
            strokes = work / f"{name}-{painter}.strokes"
            subprocess.run([str(c) for c in (BIN / "img2strokes", image, *args, "-o", strokes)], check=True,
                           capture_output=True)
            oil, flat = work / "oil.png", work / "flat.png"
            t_oil, m_oil = timed([BIN / "strokes-render", strokes, "-o", oil, "--scale", 8, "--medium", "oil"])
            t_flat, _ = timed([BIN / "strokes-render", strokes, "-o", flat, "--scale", 8, "--medium", "none"])
            washed = work / "washed.png"
            subprocess.run([str(c) for c in (BIN / "strokes-render", strokes, "-o", washed, "--scale", 8, "--medium",
                                             "oil", "--background", "#ff00ff")], check=True)
            pixels = load_image(str(washed), 10**9)[..., :3]
            wash = (np.abs(pixels - np.array([1.0, 0.0, 1.0])).max(axis=-1) < 0.08).mean()
            print(f"| {name} | {painter} | {100 * wash:.3f} % | {t_oil:.2f} s | {t_flat:.2f} s | "
                  f"{t_oil / t_flat:.2f}x | {m_oil:.2f} |", flush=True)


def print_size(work: Path) -> None:
    strokes = work / "demo.strokes"
    subprocess.run([str(BIN / "img2strokes"), "-o", str(strokes)], check=True, capture_output=True)
    out = work / "print.png"
    t_flat, m_flat = timed([BIN / "strokes-render", strokes, "-o", out, "--width", 20000, "--medium", "none"])
    t_oil, m_oil = timed([BIN / "strokes-render", strokes, "-o", out, "--width", 20000, "--medium", "oil"])
    print(f"\nmake demo's painting 20,000 px wide: oil {t_oil:.1f} s ({m_oil:.2f} GB), flat {t_flat:.1f} s "
          f"({m_flat:.2f} GB): {t_oil / t_flat:.2f}x")


def main() -> None:
    lone_strokes()
    print()
    lone_path()
    with tempfile.TemporaryDirectory() as tmp:
        specks_and_cost(Path(tmp))
        if "--print" in sys.argv:
            print_size(Path(tmp))


if __name__ == "__main__":
    main()
