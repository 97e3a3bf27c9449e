"""Make docs/gallery/style-*.jpg and print the measures of docs/STYLES.md: the painters' styles (Kasao and
Miyata 4.4) and Guo's example-based painting on a portrait, a still life and a landscape, made by the tools the
way a user runs them, each beside its photo.

    python docs/styles_gallery.py
"""

import tempfile
import time
from pathlib import Path

import numpy as np
from gallery_tools import BIN, OUT, run, tile
from PIL import Image
from skimage import data, io, transform

from strokefmt.imaging.quality import dark_lightness, delta_e, hairline_fraction

PHOTOS = {"portrait": data.astronaut, "still-life": data.coffee, "landscape": data.rocket}
STARRY = Path(__file__).resolve().parents[2] / "shared" / "data" / "paintings" / "starry_night.jpg"
TILE = 512


def commands(photo: Path, strokes: Path, png: Path, work: Path) -> dict:
    """Each style's commands, as a user types them."""
    kasao = {p: [[BIN / "img2strokes", photo, "--method", "kasao", "--painter", p, "-o", strokes],
                 [BIN / "strokes-render", strokes, "-o", png]] for p in ("vangogh", "renoir", "dufy")}
    library = work / "starry"
    guo = [[BIN / "img2strokes", photo, "--method", "guo", "--example", STARRY, "--library", library,
            "--ground-out", work / "ground.png", "-o", strokes],
           [BIN / "strokes-render", strokes, "-o", png, "--brushes", library, "--ground", work / "ground.png"]]
    fused = [guo[0], guo[1] + ["--fuse", photo]]
    return {**kasao, "guo": guo, "guo-fused": fused}


def measure(photo_png: Path, painted_png: Path) -> tuple:
    photo = io.imread(photo_png)[..., :3] / 255.0
    painted = io.imread(painted_png)[..., :3] / 255.0
    dark = dark_lightness(photo, painted)
    return delta_e(photo, painted), dark[0], dark[1], hairline_fraction(painted)


def main():
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        run(BIN / "strokes-brushes", STARRY, "-o", work / "starry")
        for name, load in PHOTOS.items():
            img = load()[..., :3]
            h, w = img.shape[:2]
            small = transform.resize(img, (round(h * 512 / max(h, w)), round(w * 512 / max(h, w))),
                                     anti_aliasing=True)
            photo = work / f"{name}.png"
            io.imsave(photo, np.round(small * 255).astype(np.uint8))
            plain = work / f"{name}-plain.png"
            run(BIN / "img2strokes", photo, "-o", work / "plain.strokes")
            run(BIN / "strokes-render", work / "plain.strokes", "-o", plain)
            hair_plain = hairline_fraction(io.imread(plain)[..., :3] / 255.0)
            for style, steps in commands(photo, work / "p.strokes", work / f"{name}.out.png", work).items():
                started = time.perf_counter()
                for step in steps:
                    run(*step)
                seconds = time.perf_counter() - started
                rows.setdefault(style, []).append((name, *measure(photo, work / f"{name}.out.png"), hair_plain,
                                                   seconds))
                pair = np.concatenate([tile(photo, TILE), tile(work / f"{name}.out.png", TILE)], axis=1)
                Image.fromarray(pair).save(OUT / f"style-{style}-{name}.jpg", quality=90)
    for style, found in rows.items():
        print(f"\n{style}\n| photo | ΔE | dark L* photo / painting | hairlines (plain) | seconds |")
        for name, de, dark_photo, dark_painted, hair, hair_plain, seconds in found:
            print(f"| {name} | {de:.1f} | {dark_photo:.1f} / {dark_painted:.1f} | {hair:.4f} ({hair_plain:.4f}) | "
                  f"{seconds:.1f} |")


if __name__ == "__main__":
    main()
