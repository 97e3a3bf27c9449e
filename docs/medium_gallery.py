"""Make docs/gallery/medium-*.jpg for docs/MEDIUM.md: the oil medium at print size, made by the tools the way a
user runs them.  Each picture is a 1000 x 750 crop of an 8x render (one photo pixel is 8 x 8 of it), with
Im2Oil's own 8x result of the same photo beside ours when IM2OIL_OUTPUT names its output folder (the one
bench/tong.py's Im2Oil run leaves: PHOTO-p-4/Final_Result.png in it).

    IM2OIL_OUTPUT=path/to/Im2Oil/output python docs/medium_gallery.py
"""

import os
import tempfile
from pathlib import Path

import numpy as np
from gallery_tools import BIN, OUT, run
from PIL import Image
from skimage import data, io

#: The photos and the 8x crop shown (left, top in 8x pixels).
CROPS = {"astronaut": (1600, 600), "coffee": (1800, 900), "rocket": (1900, 700)}
SIZE = (1000, 750)


def crop(path: Path, at) -> Image.Image:
    img = Image.open(path).convert("RGB")
    return img.crop((at[0], at[1], at[0] + SIZE[0], at[1] + SIZE[1]))


def main():
    im2oil = os.environ.get("IM2OIL_OUTPUT")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name, at in CROPS.items():
            photo = work / f"{name}.png"
            io.imsave(photo, getattr(data, name)()[..., :3])
            tong, plain = work / "tong.strokes", work / "plain.strokes"
            run(BIN / "img2strokes", photo, "--method", "tong", "--fineness", "4", "-o", tong)
            run(BIN / "img2strokes", photo, "-o", plain)
            renders = {"tong-oil": (tong, []), "tong-flat": (tong, ["--medium", "none"]),
                       "haeberli-oil": (plain, ["--medium", "oil"]), "haeberli-flat": (plain, [])}
            for label, (strokes, options) in renders.items():
                png = work / f"{label}.png"
                run(BIN / "strokes-render", strokes, "-o", png, "--scale", "8", *options)
                crop(png, at).save(OUT / f"medium-{name}-{label}.jpg", quality=88)
            if im2oil:
                result = Path(im2oil) / f"{name}-p-4" / "Final_Result.png"
                crop(result, at).save(OUT / f"medium-{name}-im2oil.jpg", quality=88)
            small = Image.open(photo).convert("RGB")
            box = (at[0] // 8, at[1] // 8, (at[0] + SIZE[0]) // 8, (at[1] + SIZE[1]) // 8)
            small.crop(box).resize(SIZE, Image.NEAREST).save(OUT / f"medium-{name}-photo.jpg", quality=88)
    print("wrote", ", ".join(sorted(p.name for p in OUT.glob("medium-*.jpg"))))


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
