"""Make docs/gallery/hertzmann-*.jpg and docs/HERTZMANN.md: Hertzmann's four styles beside each photo, made by
the tools the way a user runs them, with each layer's RMSE and the time each painting took.

    python docs/hertzmann_gallery.py
"""

import json
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
from gallery_tools import BIN, HERE, OUT, run, tile
from PIL import Image
from skimage import data, io

STYLES = ("impressionist", "expressionist", "colorist-wash", "pointillist")
PHOTOS = {"portrait": data.astronaut, "still-life": data.coffee, "landscape": data.rocket}
TILE = 360


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, load in PHOTOS.items():
            photo = tmp / f"{name}.png"
            io.imsave(photo, load())
            tiles = [tile(photo, TILE)]
            for style in STYLES:
                strokes, png = tmp / f"{name}-{style}.strokes", tmp / f"{name}-{style}.png"
                t = time.perf_counter()
                run(BIN / "img2strokes", photo, "--method", "hertzmann", "--style", style, "-o", strokes)
                seconds = time.perf_counter() - t
                run(BIN / "strokes-render", strokes, "-o", png)
                info = json.loads(subprocess.run([BIN / "strokes-info", "--json", strokes], check=True,
                                                 capture_output=True, text=True).stdout)
                rows.append((name, style, info["count"], info["records"], info["meta"]["rmse"], seconds))
                tiles.append(tile(png, TILE))
            Image.fromarray(np.concatenate(tiles, axis=1)).save(OUT / f"hertzmann-{name}.jpg", quality=88)
    write_page(rows)


def write_page(rows):
    lines = ["# Hertzmann's painter: the four styles", "",
             "`img2strokes --method hertzmann --style STYLE` (Hertzmann, \"Painterly Rendering with Curved Brush "
             "Strokes of Multiple Sizes\", SIGGRAPH 1998), made by `python docs/hertzmann_gallery.py`.  Each row: "
             "the photo, then impressionist, expressionist, colorist wash, pointillist, with the paper's "
             "parameters (section 4).  The strokes are path strokes (format 1.2): re-render them at any size "
             "(`strokes-render painting.strokes -o poster.png --width 8000`).", ""]
    for name in PHOTOS:
        lines += [f"## {name}", "", f"![{name}](gallery/hertzmann-{name}.jpg)", ""]
    lines += ["## Layers, strokes and time", "",
              "RMSE of the canvas to the photo (RGB in 0..1) after each layer, largest brush first; time is the "
              "whole img2strokes process on this machine (2 cores).", "",
              "| photo | style | strokes | records | RMSE by layer | seconds |", "|---|---|---|---|---|---|"]
    for name, style, count, records, rmse, seconds in rows:
        lines.append(f"| {name} | {style} | {count} | {records} | {' > '.join(f'{e:.3f}' for e in rmse)} | "
                     f"{seconds:.1f} |")
    lines += ["", "What differs from the paper: the canvas starts as the photo's mean colour (the paper's is a "
              "colour infinitely far from all, so the first layer covers everything; ours also paints every "
              "cell of the first layer); the gradient is normalized before the curvature filter; strokes end "
              "where their next point would leave the canvas; jitter is uniform within +-j/2.  Jittered styles "
              "(expressionist, pointillist) need not lower the error with every layer: a jittered stroke can "
              "move the canvas away from the photo.", ""]
    (HERE / "HERTZMANN.md").write_text("\n".join(lines))


if __name__ == "__main__":
    main()
