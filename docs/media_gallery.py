"""Make docs/gallery/media-*.jpg for docs/MEDIA.md: one painting of each photo re-rendered in every medium, by the
tools the way a user runs them.  Each row is a photo (a portrait, a still life, an outdoor scene) painted by a
different method; each picture a 600 x 450 crop of a ``--scale 8`` render (one photo pixel is 8 x 8 of it) and
the whole painting at 1x.  With IP_DIR naming an Image Painter checkout and IP_PYTHON its venv's python, its
own watercolour and chalk renders of its painting of the astronaut (out/bench-ip-cache, made by
bench/image_painter.py) are made beside ours of the same JSON (cached in out/media-ip-cache).

    python docs/media_gallery.py
    IP_DIR=path/to/ip IP_PYTHON=path/to/venv/bin/python python docs/media_gallery.py
"""

import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
from gallery_tools import BIN, OUT, run
from PIL import Image
from skimage import data, io

ROOT = Path(__file__).resolve().parents[1]
#: The photos, the painter of each and its options, and the 8x crop shown (left, top in 8x pixels).
PAINTINGS = {"astronaut": (["--method", "tong", "--fineness", "9"], (1500, 500)),
             "coffee": (["--method", "hertzmann"], (1700, 900)),
             "rocket": ([], (1500, 1300))}
#: The media shown, by the name in the pictures' file names (oil: docs/medium_gallery.py; "glazes": the same
#: washes as pure glazes, which a painting made for opaque paint stacks to black).
MEDIA = {"none": "none", "watercolor": "watercolor", "ink": "ink", "pastel": "pastel",
         "glazes": "watercolor,hide=0,glaze=1", "pigment": "oil,mix=pigment"}
SIZE = (600, 450)


def crop(path: Path, at) -> Image.Image:
    return Image.open(path).convert("RGB").crop((at[0], at[1], at[0] + SIZE[0], at[1] + SIZE[1]))


def photo_rows(work: Path) -> None:
    for name, (options, at) in PAINTINGS.items():
        photo = work / f"{name}.png"
        io.imsave(photo, getattr(data, name)()[..., :3])
        strokes = work / f"{name}.strokes"
        run(BIN / "img2strokes", photo, *options, "--seed", "1", "-o", strokes)
        for label, medium in MEDIA.items():
            small = work / f"{name}-{label}-1x.png"
            run(BIN / "strokes-render", strokes, "-o", small, "--medium", medium)
            Image.open(small).convert("RGB").save(OUT / f"media-{name}-{label}-1x.jpg", quality=88)
            if label in ("glazes", "pigment"):
                continue  # (at 1x only)
            big = work / f"{name}-{label}.png"
            run(BIN / "strokes-render", strokes, "-o", big, "--scale", "8", "--medium", medium)
            crop(big, at).save(OUT / f"media-{name}-{label}.jpg", quality=88)


def image_painter_row(work: Path) -> None:
    """Image Painter's astronaut painting (its JSON), as its renderer and ours draw it in each medium."""
    source = ROOT / "out" / "bench-ip-cache" / "astronaut-100-oilbrush2.json"
    if not source.exists():
        print("no", source.relative_to(ROOT), "(bench/image_painter.py makes it): Image Painter's row left out")
        return
    cache = ROOT / "out" / "media-ip-cache"
    cache.mkdir(parents=True, exist_ok=True)
    for brush in ("watercolor1", "chalk"):
        theirs = cache / f"astronaut-{brush}.png"
        if not theirs.exists() and os.environ.get("IP_DIR"):
            subprocess.run([os.environ["IP_PYTHON"], "ip.py", str(source), str(theirs), f"--b={brush}", "-o"],
                           cwd=os.environ["IP_DIR"], check=True)
        if theirs.exists():
            Image.open(theirs).convert("RGB").save(OUT / f"media-ip-theirs-{brush}.jpg", quality=88)
    if os.environ.get("IP_DIR"):  # its own brush image, and washes that hide most of what they cover
        textured, png = work / "ip-textured.strokes", work / "ip-textured.png"
        run(BIN / "strokes-import", source, "--ip-brush", "watercolor1", "-o", textured)
        run(BIN / "strokes-render", textured, "-o", png, "--medium", "watercolor,hide=0.9", "--brushes",
            Path(os.environ["IP_DIR"]) / "brush")
        Image.open(png).convert("RGB").save(OUT / "media-ip-ours-watercolor1.jpg", quality=88)
    strokes = work / "ip.strokes"
    run(BIN / "strokes-import", source, "--ip-brush", "none", "-o", strokes)  # its boxes as ellipses
    for medium in ("watercolor", "pastel"):
        png = work / f"ip-{medium}.png"
        run(BIN / "strokes-render", strokes, "-o", png, "--medium", medium)
        Image.open(png).convert("RGB").save(OUT / f"media-ip-ours-{medium}.jpg", quality=88)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        photo_rows(Path(tmp))
        image_painter_row(Path(tmp))
    print("wrote", ", ".join(sorted(p.name for p in OUT.glob("media-*.jpg"))))


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
