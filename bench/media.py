"""The media beside oil (issue 35), each figure beside its baseline measured in the same run.

- **Lone strokes** (tests/test_media.py's, at --scale 4, 8 and 16): a wash's density in the outer 8 % of its width
  over its inner half's, its grain, and two washes' grain over one place; yellow glazed over blue; a pastel
  stroke's bare pixels at alpha 0.5 and 1; two passes of one ink over one.  Baseline: the same strokes flat.
- **Paintings** (Im2Oil's, Hertzmann's and Haeberli's painters on three photos of skimage): the whole
  ``strokes-render --scale 8`` process in each medium beside the same painting flat, and the texture (mean
  |L - its 5 x 5 box mean| over the mean L, of the sRGB values, over the middle sixteenth of the canvas where the
  flat render is smooth: the medium's own texture, not the painting's edges) at --scale 4 and 16 over that at 8.

    python bench/media.py [PHOTO...]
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
sys.path.insert(0, str(ROOT / "bench"))
from marks import BIN, LUMA, timed  # noqa: E402

PAINTINGS = {"astronaut": ("tong", ["--method", "tong", "--fineness", "4"]),
             "coffee": ("hertzmann", ["--method", "hertzmann"]),
             "chelsea": ("haeberli", [])}
MEDIA = ("watercolor", "ink", "pastel")


def lone_strokes() -> None:
    from test_media import (
        BLUE,
        INK,
        WATERCOLOR,
        chalk_cover,
        density,
        edge_over_middle,
        high_pass,
        lab_at_centre,
        strokes,
        texture,
    )

    from strokefmt.render import render
    print("| lone strokes | flat (baseline) | in the medium at 4x, 8x, 16x |")
    print("|---|---|---|")
    wash = strokes(dict(x=50, y=50, size=60, **BLUE))
    rows = {"watercolour: edge over middle": lambda m, s: edge_over_middle(render(wash, 100 * s, 100 * s, medium=m)),
            "watercolour: grain": lambda m, s: _grain(render(wash, 100 * s, 100 * s, medium=m), density, texture)}
    for label, measure in rows.items():
        print(f"| {label} | {measure(None, 8):.4f} | "
              + ", ".join(f"{measure(WATERCOLOR, s):.4f}" for s in (4, 8, 16)) + " |", flush=True)
    for alpha in (0.5, 1.0):
        got = []
        for s in (4, 8, 16):
            cover, footprint = chalk_cover(alpha, s)
            got.append(f"{100 * (cover[footprint] < 0.5).mean():.1f} %")
        print(f"| pastel at alpha {alpha:g}: pixels under half covered | 0.0 % | {', '.join(got)} |", flush=True)
    a = render(wash, 800, 800, medium=WATERCOLOR)
    b = render(strokes(dict(x=51, y=49, size=64, direction=5, r=0.7, g=0.4, b=0.2, a=0.8)), 800, 800,
               medium=WATERCOLOR)
    core = ndimage.binary_erosion((density(a) > 0.05) & (density(b) > 0.05), iterations=24)
    print(f"| two washes over one place: their grain's correlation at 8x | - | "
          f"{np.corrcoef(high_pass(a)[core], high_pass(b)[core])[0, 1]:.3f} |")
    glazes = strokes(dict(x=50, y=50, size=80, r=0, g=0x44 / 255, b=0xCC / 255, a=0.6),
                     dict(x=50, y=50, size=80, direction=90, r=1, g=0xDD / 255, b=0, a=0.6))
    lab = [lab_at_centre(render(glazes, 200, 200, medium=m)) for m in (None, WATERCOLOR)]
    print("| yellow over blue, alpha 0.6 each: L*, hue, chroma | "
          + " | ".join(f"{L:.1f}, {h:.0f} deg, {c:.1f}" for L, h, c in lab) + " |")
    ink = dict(x=50, y=50, size=60, r=0.3, g=0.3, b=0.55)
    ratio = [density(render(strokes(ink, {**ink, "direction": 90}), 400, 400, medium=m))[200, 200]
             / density(render(strokes(ink), 400, 400, medium=m))[200, 200] for m in (None, INK)]
    print(f"| two passes of one ink over one, optical density | {ratio[0]:.2f}x | {ratio[1]:.2f}x |")


def _grain(image, density, texture) -> float:
    return texture(image, density(image) > 0.1)


def relative_texture(path: Path, flat: Path) -> float:
    """The medium's texture inside the strokes: mean |L - its 5 x 5 box mean| of the render at ``path``, over its
    mean L, where the flat render at ``flat`` has none (under a level of 255 from its own box mean, eroded by 2
    px: the painting's own edges left out)."""
    from strokefmt.imaging.imageio import load_image
    lum = load_image(str(path), 10**10)[..., :3] @ LUMA
    plain = load_image(str(flat), 10**10)[..., :3] @ LUMA
    inside = ndimage.binary_erosion(np.abs(plain - ndimage.uniform_filter(plain, 5)) < 1 / 255, iterations=2)
    return float(np.abs(lum - ndimage.uniform_filter(lum, 5))[inside].mean() / lum[inside].mean())


def paintings(work: Path, only=()) -> None:
    from skimage import data, io
    print("\n| photo | painter | medium | 8x render | flat 8x (baseline) | medium / flat | peak GB | texture at 4x, "
          "16x over 8x |")
    print("|---|---|---|---|---|---|---|---|")
    for name, (painter, args) in PAINTINGS.items():
        if only and name not in only:
            continue
        photo = work / f"{name}.png"
        io.imsave(photo, getattr(data, name)()[..., :3])
        strokes = work / f"{name}.strokes"
        subprocess.run([str(c) for c in (BIN / "img2strokes", photo, *args, "-o", strokes)], check=True,
                       capture_output=True)
        out, plain = work / "out.png", work / "plain.png"
        h, w = getattr(data, name)().shape[:2]
        region = f"{w * 3 // 8},{h * 3 // 8},{w // 4},{h // 4}"
        t_flat, _ = timed([BIN / "strokes-render", strokes, "-o", out, "--scale", 8, "--medium", "none"])
        for medium in MEDIA:
            t, peak = timed([BIN / "strokes-render", strokes, "-o", out, "--scale", 8, "--medium", medium])
            texture = {}
            for scale in (4, 8, 16):  # over a window of a sixteenth of the canvas, in its middle
                for painted, kind in ((out, medium), (plain, "none")):
                    subprocess.run([str(c) for c in (BIN / "strokes-render", strokes, "-o", painted, "--scale",
                                                     scale, "--medium", kind, "--region", region)], check=True)
                texture[scale] = relative_texture(out, plain)
            other = [texture[4] / texture[8], texture[16] / texture[8]]
            print(f"| {name} | {painter} | {medium} | {t:.2f} s | {t_flat:.2f} s | {t / t_flat:.2f}x | {peak:.2f} | "
                  f"{other[0]:.2f}, {other[1]:.2f} |", flush=True)


def main() -> None:
    lone_strokes()
    with tempfile.TemporaryDirectory() as tmp:
        paintings(Path(tmp), only=sys.argv[1:])


if __name__ == "__main__":
    main()
