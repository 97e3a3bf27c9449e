"""Make docs/gallery/export-*.jpg for docs/GALLERY.md: a painting's layers as strokes-render writes them to an
OpenRaster file, and its Lottie animation as lottie-web plays it in headless Chromium (frames 0, a third, two
thirds and the last), made by the tools the way a user runs them.

    STROKEFMT_LOTTIE_WEB=path/to/lottie_canvas.min.js python docs/export_gallery.py
"""

import io
import json
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from gallery_tools import BIN, OUT, run
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_lottie import play  # noqa: E402  (lottie-web in Chromium, as the tests play it)

TILE = 256


def strip(images) -> Image.Image:
    tiles = [Image.fromarray(np.asarray(im)).convert("RGB").resize((TILE, TILE)) for im in images]
    out = Image.new("RGB", (TILE * len(tiles), TILE))
    for k, t in enumerate(tiles):
        out.paste(t, (k * TILE, 0))
    return out


def main():
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        run(BIN / "img2strokes", "--method", "hertzmann", "-o", work / "p.strokes")
        run(BIN / "strokes-render", work / "p.strokes", "-o", work / "p.ora", "--width", "512")
        z = zipfile.ZipFile(work / "p.ora")
        layers = []
        for k in range(len([n for n in z.namelist() if n.startswith("data/")])):
            rgba = Image.open(io.BytesIO(z.read(f"data/layer{k}.png"))).convert("RGBA")
            checker = Image.new("RGBA", rgba.size, (200, 200, 200, 255))
            layers.append(Image.alpha_composite(checker, rgba))
        strip(layers).save(OUT / "export-layers.jpg", quality=88)
        run(BIN / "strokes-export", work / "p.strokes", "--to", "lottie", "-o", work / "p.json", "--seconds", "3",
            "--fps", "10", "--hold", "0")
        doc = json.loads((work / "p.json").read_text())
        frames = [np.round(play(doc, k) * 255).astype(np.uint8) for k in (0, 10, 20, doc["op"] - 1)]
        strip(frames).save(OUT / "export-lottie.jpg", quality=88)
    print("wrote export-layers.jpg, export-lottie.jpg")


if __name__ == "__main__":
    main()
