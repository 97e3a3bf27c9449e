"""Make docs/gallery/marks-*.jpg for docs/MEDIUM.md: the oil medium's marks as a user renders them.

- lone strokes (a rect at 30 degrees, an ellipse, a 9-record path) of size 60 (the path 24) on a 100 px canvas
  at ``--scale 8``, oil beside flat;
- Im2Oil's scanned brush mark (its brush/brush-0.png, CC0) beside ours, when IM2OIL_SRC names a checkout;
- a 4x crop of a Hertzmann painting of the portrait in oil, and a crop of The Starry Night (shared/data/paintings,
  public domain) enlarged as far, for a real painting's brushwork.

    IM2OIL_SRC=path/to/Im2Oil python docs/marks_gallery.py
"""

import os
import sys
import tempfile
from pathlib import Path

from gallery_tools import BIN, HERE, OUT, run
from PIL import Image
from skimage import data, io

sys.path.insert(0, str(HERE.parent / "tests"))
PAINTINGS = HERE.parent.parent / "shared" / "data" / "paintings"


def lone_strokes(work: Path) -> None:
    from test_medium_marks import lone, lone_path

    from strokefmt.format.files import write_whole
    strokes = {"rect": lone("rect", 30.0), "ellipse": lone("ellipse", 115.0), "path": lone_path()}
    for name, painting in strokes.items():
        path = work / f"{name}.strokes"
        write_whole(painting, str(path), as_text=False)
        for medium in ("oil", "none"):
            png = work / f"{name}-{medium}.png"
            run(BIN / "strokes-render", path, "-o", png, "--scale", "8", "--medium", medium)
            label = "oil" if medium == "oil" else "flat"
            Image.open(png).convert("RGB").crop((100, 150, 700, 650)).save(OUT / f"marks-{name}-{label}.jpg",
                                                                            quality=90)


def hertzmann_crop(work: Path) -> None:
    photo = work / "astronaut.png"
    io.imsave(photo, data.astronaut())
    strokes, png = work / "hertzmann.strokes", work / "hertzmann.png"
    run(BIN / "img2strokes", photo, "--method", "hertzmann", "-o", strokes)
    run(BIN / "strokes-render", strokes, "-o", png, "--scale", "4", "--medium", "oil")
    Image.open(png).convert("RGB").crop((700, 300, 1700, 1050)).save(OUT / "marks-hertzmann-oil.jpg", quality=88)
    starry = PAINTINGS / "starry_night.jpg"
    if starry.exists():  # 250 x 188 of its pixels enlarged 4x: as far as the 4x crop of a 512 px painting
        Image.open(starry).convert("RGB").crop((550, 250, 800, 438)).resize((1000, 750), Image.BICUBIC).save(
            OUT / "marks-starry-night.jpg", quality=88)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        lone_strokes(work)
        hertzmann_crop(work)
    source = os.environ.get("IM2OIL_SRC")
    if source:
        brush = Image.open(Path(source) / "brush" / "brush-0.png").convert("L")
        Image.eval(brush, lambda g: 255 - g).convert("RGB").save(OUT / "marks-im2oil-brush-0.jpg", quality=90)
    print("wrote", ", ".join(sorted(p.name for p in OUT.glob("marks-*.jpg"))))


if __name__ == "__main__":
    main()
