"""Make docs/gallery/relax-*.jpg and the pictures of docs/RELAX.md: strokes-relax's shapes beside each photo,
made by the tools the way a user runs them, with the RMSE and the time each painting took.

    python docs/relax_gallery.py             # the shapes
    python docs/relax_gallery.py --brushes   # flat beside --brush bristle
"""

import json
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
from gallery_tools import BIN, OUT, run, tile
from PIL import Image
from skimage import data, io, transform

RUNS = {"rotated rectangles": ["--shape", "rotated-rectangle"], "triangles": ["--shape", "triangle"],
        "rotated ellipses": ["--shape", "rotated-ellipse"], "all shapes": ["--shape", "all"]}
PHOTOS = {"portrait": data.astronaut, "still-life": data.coffee, "landscape": data.rocket}
TILE = 300


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, load in PHOTOS.items():
            img = load()[..., :3]
            small = transform.resize(img, (round(img.shape[0] * 256 / img.shape[1]), 256), anti_aliasing=True)
            photo = tmp / f"{name}.png"
            io.imsave(photo, np.round(small * 255).astype(np.uint8))
            tiles = [tile(photo, TILE)]
            for label, args in RUNS.items():
                strokes, png = tmp / f"{name}.strokes", tmp / f"{name}.png.png"
                t = time.perf_counter()
                run(BIN / "strokes-relax", photo, "--count", "200", *args, "-o", strokes)
                seconds = time.perf_counter() - t
                run(BIN / "strokes-render", strokes, "-o", png, "--width", TILE * 2)
                info = json.loads(subprocess.run([BIN / "strokes-info", "--json", strokes], check=True,
                                                 capture_output=True, text=True).stdout)
                rows.append((name, label, info["meta"]["rmse"], seconds))
                tiles.append(tile(png, TILE))
            Image.fromarray(np.concatenate(tiles, axis=1)).save(OUT / f"relax-{name}.jpg", quality=90)
    for name, label, rmse, seconds in rows:
        print(f"| {name} | {label} | {rmse:.4f} | {seconds:.2f} s |")


def brushes():
    """docs/gallery/relax-brush-*.jpg: each photo, 150 rotated rectangles, and the same run with the built-in
    bristle brush (--brush bristle), at 1x and a quarter of it at 4x; the PSNR of each against the photo."""
    from skimage.metrics import peak_signal_noise_ratio

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, load in PHOTOS.items():
            img = load()[..., :3]
            small = np.round(transform.resize(img, (round(img.shape[0] * 256 / img.shape[1]), 256),
                                              anti_aliasing=True) * 255).astype(np.uint8)
            photo = tmp / f"{name}.png"
            io.imsave(photo, small)
            tiles, crops = [tile(photo, 256)], []
            for label, args in (("flat", []), ("bristle", ["--brush", "bristle"])):
                # not named after the brush: the stroke file's folder is searched for bristle.png first
                strokes, png, big = tmp / f"{label}.strokes", tmp / f"out-{label}.png", tmp / f"out-{label}-4x.png"
                run(BIN / "strokes-relax", photo, "--count", "150", "--seconds", "15", "--seed", "1", *args, "-o", strokes)
                run(BIN / "strokes-render", strokes, "-o", png)
                run(BIN / "strokes-render", strokes, "-o", big, "--scale", "4")
                drawn = np.asarray(Image.open(png).convert("RGB"))
                print(f"| {name} | {label} | {peak_signal_noise_ratio(small, drawn):.2f} |")
                tiles.append(drawn)
                crops.append(np.asarray(Image.open(big).convert("RGB"))[256:768, 256:768])
            Image.fromarray(np.concatenate(tiles, axis=1)).save(OUT / f"relax-brush-{name}.jpg", quality=90)
            Image.fromarray(np.concatenate(crops, axis=1)).save(OUT / f"relax-brush-{name}-4x.jpg", quality=90)


if __name__ == "__main__":
    import sys
    brushes() if "--brushes" in sys.argv else main()
