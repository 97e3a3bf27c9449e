"""The example-based painting figures of docs/GALLERY.md (Guo et al., Figures 2-7 in spirit).

Run by docs/make_gallery.py; the commands shown in the gallery are the tools' own.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
STARRY = HERE.parent.parent / "shared" / "data" / "paintings" / "starry_night.jpg"


def _save(path, rgb):
    from strokefmt.imaging.imageio import write_image
    rgb = np.asarray(rgb, np.float32)
    write_image(str(path), np.dstack([rgb, np.ones(rgb.shape[:2], np.float32)]), blend="srgb")


def _read(path):
    from strokefmt.imaging.imageio import read_image
    return read_image(str(path))[..., :3]


def _pseudo(labels, seed=0):
    return np.random.default_rng(seed).random((int(labels.max()) + 1, 3))[labels]


def _field_image(angles, cell, shape, background):
    """A direction grid drawn as short lines over ``background``, by the suite's own renderer."""
    from strokefmt.format.painting import Painting
    from strokefmt.imaging.imageio import encode_pixels
    from strokefmt.render import render
    rows, cols = angles.shape
    p = Painting.empty(shape[1], shape[0], n=rows * cols)
    s = p.strokes
    gy, gx = np.mgrid[0:rows, 0:cols]
    s["x"], s["y"] = (gx.ravel() + 0.5) * cell, (gy.ravel() + 0.5) * cell
    s["r"], s["g"], s["b"], s["a"] = 1.0, 0.15, 0.1, 1.0
    s["size"] = cell * 0.9
    s["direction"] = angles.ravel()
    s["shape"] = p.header.brush_index("line")
    over = encode_pixels(render(p, shape[1], shape[0], background=(0, 0, 0, 0), blend="srgb"), "srgb", "float")
    a = over[..., 3:4]
    return background * (1 - a) + over[..., :3]


def make(out: Path, env) -> list[str]:
    from skimage import data

    from strokefmt.imaging.imageio import load_image
    from strokefmt.methods.guo import brushes, direction, segment
    from strokefmt.methods.guo.library_files import read_library

    if not STARRY.exists():
        return []
    lines = ["## Example-based painting (Guo et al. 2006)", "",
             "scikit-image's rocket painted after The Starry Night: its brushes, its directions and its ground.", ""]
    tmp = Path(tempfile.mkdtemp(dir=out))
    photo = data.rocket() / 255.0
    photo_path = tmp / "rocket.png"
    _save(photo_path, photo)
    lib = tmp / "starry"
    run = lambda cmd: subprocess.run(["bash", "-o", "pipefail", "-c", cmd], check=True, env=env, cwd=tmp)  # noqa
    run(f"strokes-brushes {STARRY} -o starry --variants 2")

    # Figure 3: mean-shift clusters, then the merged regions
    regions, clusters, _ = segment.segment(photo)
    _save(out / "example-segmentation.png", np.concatenate([photo, _pseudo(clusters), _pseudo(regions, 1)], axis=1))
    lines += ["### Segmentation (Figure 3)", "", f"Mean shift gives {clusters.max() + 1} clusters (middle); small "
              f"ones join their most similar neighbour and similar neighbours merge, leaving {regions.max() + 1} "
              "regions (right).", "", "![segmentation](gallery/example-segmentation.png)", ""]

    # Figure 2: the library, a row per class
    library = read_library(str(lib))
    rows = []
    for c in library.classes:
        tiles = []
        for i in library.of_class(c["id"])[:36:3]:
            img = library.brushes[i].image
            tile = np.full((30, 70, 3), 0.5)
            h, w = min(img.shape[0], 30), min(img.shape[1], 70)
            a = img[:h, :w, 3:4]
            tile[:h, :w] = img[:h, :w, :3] * a + tile[:h, :w] * (1 - a)
            tiles.append(tile)
        while len(tiles) < 12:
            tiles.append(np.full((30, 70, 3), 0.5))
        rows.append(np.concatenate(tiles, axis=1))
    _save(out / "example-brushes.png", np.concatenate(rows, axis=0))
    lines += ["### The brush library (Figure 2)", "", f"{len(library.brushes)} brushes in {len(library.classes)} "
              "classes (a row each: the regions of the painting they came from), found and cut out automatically; "
              "each row shows every third brush, with its deformed variants.", "", "```text",
              "strokes-brushes starry_night.jpg -o starry/ --variants 2", "```", "",
              "![brushes](gallery/example-brushes.png)", ""]

    # Figure 5: the compass field on a rectangle of the painting, and one synthesized from it
    starry = load_image(str(STARRY), 10 ** 8)[..., :3]
    from skimage import color
    rect = (560, 40, 192, 192)
    angles, _ = direction.compass(color.rgb2lab(starry), rect, 16)
    crop = starry[rect[1]:rect[1] + 192, rect[0]:rect[0] + 192]
    synth = direction.synthesize(angles, 12, 24, seed=2)
    left = _field_image(angles, 16, (192, 192), crop)
    right = _field_image(synth, 16, (192, 384), np.full((192, 384, 3), 0.95))
    _save(out / "example-fields.png", np.concatenate([left, right], axis=1))
    lines += ["### Direction fields (Figure 5)", "", "Left: the compass operator's directions on a rectangle of the "
              "swirling sky; right: a field synthesized from them by neighbourhood matching.", "",
              "![fields](gallery/example-fields.png)", ""]

    # Figure 6: shape and colour variation of one brush
    rng = np.random.default_rng(5)
    base = library.brushes[0].image
    cells = []
    for r in range(3):
        row = []
        for k in range(5):
            img = brushes.deform(base, rng) if k else base
            tint = np.clip(1 - np.abs(rng.normal(0, 0.12 * r, 3)), 0, 1)
            tile = np.full((40, 90, 3), 0.5)
            h, w = min(img.shape[0], 40), min(img.shape[1], 90)
            a = img[:h, :w, 3:4]
            tile[:h, :w] = img[:h, :w, :3] * tint * a + tile[:h, :w] * (1 - a)
            row.append(tile)
        cells.append(np.concatenate(row, axis=1))
    _save(out / "example-variants.png", np.concatenate(cells, axis=0))
    lines += ["### Shape and colour variation (Figure 6)", "", "One brush deformed by a random control mesh "
              "(across) and tinted more strongly (down).", "", "![variants](gallery/example-variants.png)", ""]

    # Figures 4 and 7: the ground, the painting, the fusion
    run(f"img2strokes rocket.png --method guo --example {STARRY} --library starry --ground-out ground.png "
        "-o rocket.strokes")
    run("strokes-render rocket.strokes -o painted.png --brushes starry --ground ground.png")
    run("strokes-render rocket.strokes -o fused.png --brushes starry --ground ground.png --fuse rocket.png")
    ground, painted, fused = (_read(tmp / f) for f in ("ground.png", "painted.png", "fused.png"))
    _save(out / "example-ground.png", ground)
    _save(out / "example-painting.png", np.concatenate([painted, fused], axis=1))
    lines += ["### Grounding (Figure 4)", "", "Each region primed with a texture grown from the flattest patch of "
              "its class in the painting.", "", "![ground](gallery/example-ground.png)", "",
              "### The painting (Figure 7)", "", "Three layers of Starry Night brushes over the ground (left), and "
              "fused with the photo's luminance and colour in YCbCr (right).", "", "```text",
              "img2strokes rocket.png --method guo --example starry_night.jpg --library starry/ "
              "--ground-out ground.png -o rocket.strokes",
              "strokes-render rocket.strokes -o fused.png --brushes starry/ --ground ground.png --fuse rocket.png",
              "```", "", "![painting](gallery/example-painting.png)", ""]
    # Figure 9 in spirit: the directions drawn by hand as key curves (here a file of polylines)
    (tmp / "curves.txt").write_text(
        "# sky: long arcs sweeping over the rocket\n"
        "0,120 160,60 320,40 480,60 640,120\n"
        "0,220 200,170 440,170 640,220\n"
        "# the ground: flat\n"
        "0,400 640,395\n")
    run("img2strokes rocket.png --method guo --library starry --curves curves.txt --ground-out ground2.png "
        "-o curved.strokes")
    run("strokes-render curved.strokes -o curved.png --brushes starry --ground ground2.png --fuse rocket.png")
    _save(out / "example-curves.png", _read(tmp / "curved.png"))
    lines += ["### Key curves (Figure 9)", "", "The same photo with the brush directions given by three key curves "
              "(two arcs over the sky, a flat line for the ground), interpolated by radial basis functions.", "",
              "```text", "img2strokes rocket.png --method guo --library starry/ --curves curves.txt "
              "--ground-out ground.png -o curved.strokes", "```", "", "![curves](gallery/example-curves.png)", ""]
    # Figure 8 in spirit: another painting, another photo, layers of their own
    shipwreck = STARRY.parent / "shipwreck.jpg"
    if shipwreck.exists():
        coffee = tmp / "coffee.png"
        _save(coffee, data.coffee() / 255.0)
        run(f"strokes-brushes {shipwreck} -o ship --variants 1")
        run(f"img2strokes coffee.png --method guo --example {shipwreck} --library ship --ground-out g3.png "
            "--layer 'spacing=14,field=example' --layer 'spacing=8,field=edges,colour=0.1' -o coffee.strokes")
        run("strokes-render coffee.strokes -o coffee-painted.png --brushes ship --ground g3.png --fuse coffee.png")
        _save(out / "example-shipwreck.png", np.concatenate([_read(shipwreck_small(tmp, shipwreck)),
                                                             _read(tmp / "coffee-painted.png")], axis=1))
        lines += ["### Another example (Figure 8)", "", "Brushes, ground and directions from Turner's shipwreck "
                  "(left, scaled), on scikit-image's coffee, in two layers of their own: the example's "
                  "synthesized field, then finer strokes along the photo's edges.", "", "```text",
                  "strokes-brushes shipwreck.jpg -o ship/ --variants 1",
                  "img2strokes coffee.png --method guo --example shipwreck.jpg --library ship/ "
                  "--ground-out g.png --layer 'spacing=14,field=example' --layer 'spacing=8,field=edges,colour=0.1' "
                  "| strokes-render -o p.png --brushes ship/ --ground g.png --fuse coffee.png", "```", "",
                  "![shipwreck](gallery/example-shipwreck.png)", ""]
    subprocess.run(["rm", "-rf", str(tmp)], check=True)
    return lines


def shipwreck_small(tmp, path):
    """The example scaled to the coffee photo's height (400 pixels)."""
    from skimage import transform

    from strokefmt.imaging.imageio import load_image
    img = load_image(str(path), 10 ** 8)[..., :3]
    small = transform.resize(img, (400, round(img.shape[1] * 400 / img.shape[0])), anti_aliasing=True)
    _save(tmp / "ship-small.png", small)
    return tmp / "ship-small.png"
