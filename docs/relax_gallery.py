"""Make docs/gallery/relax-*.jpg and the pictures of docs/RELAX.md: strokes-relax's shapes beside each photo,
made by the tools the way a user runs them, with the RMSE and the time each painting took.

    python docs/relax_gallery.py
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
        "rotated ellipses": ["--shape", "rotated-ellipse"], "all shapes, alpha auto": ["--shape", "all", "--alpha",
                                                                                     "auto"]}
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


if __name__ == "__main__":
    main()
