"""Make docs/gallery/*.png and docs/GALLERY.md from the tools, the way a user runs them.

    python docs/make_gallery.py
"""

import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "gallery"
BIN = Path(sys.executable).parent

ITEMS = [
    ("sample", "img2strokes | strokes-render -o {out}",
     "Haeberli's sampling painter with its defaults: strokes along the edges of the blurred luminance, a fine pass "
     "where there is detail."),
    ("cones", "img2strokes | strokes-render -o {out} --brush cone",
     "The same painting as z-buffered cones: Dirichlet domains (Haeberli, Figure 4 centre)."),
    ("spice", "img2strokes --push 15,0.8 --saturate 1.5 --image-noise 0.03 --palette 10 --shape ellipse "
              "| strokes-render -o {out}",
     "Spice before painting: pushed edges, saturation, noise and a ten-colour palette, with ellipses."),
    ("textures", "img2strokes --spacing 6 | strokes-render -o {out} --brush texture:bristle",
     "Every stroke drawn with the built-in bristle texture brush (Haeberli, Figure 8)."),
    ("relax", "strokes-relax {photo256} --count 100 | strokes-render -o {out} --width 512",
     "100 rotated rectangles grown as primitive grows them, then relaxed (Haeberli, Figure 10); more shapes and "
     "the comparison with Geometrize in [RELAX.md](RELAX.md)."),
    ("segments", "img2strokes --method kasao --units unconnected | strokes-render -o {out} --brush curved",
     "The Algorithmic Painter's unconnected segments drawn as curved strokes (Kasao and Miyata, Equations 5-9)."),
    ("classes", "img2strokes --method kasao --units unconnected | strokes-render -o {out} --debug class",
     "Its classification by merging, coloured like the paper's Figure 6: black edges, white high-contrast areas, "
     "homogeneous areas by merging level."),
    ("figure7-adaptive", "img2strokes --method kasao --ta 80 --units figure10 | strokes-render -o {out}",
     "Figure 7 (d) and Figure 10 (a): merged segments with the adaptive condition c1 and c2, Ta = 80: large flat "
     "areas, the eyes lost as in the paper. An area that wraps around others (the wall around the head) is cut "
     "in pieces that fill their strokes (`--min-fill`, our addition), so it does not paint over them."),
    ("figure10-whole", "img2strokes --method kasao --ta 80 --units figure10 --min-fill 0 "
                       "| strokes-render -o {out}",
     "The same with every merged area drawn as one stroke, as the paper does: the wall's stroke, centred near "
     "the head, swallows it. This is why `--min-fill` is on by default."),
    ("figure7-c2-only", "img2strokes --method kasao --ta 80 --no-adaptive --units figure10 "
                        "| strokes-render -o {out}",
     "Figure 7 (a): the same with condition c2 alone: areas are fixed as soon as they are big enough."),
    ("figure10-ta150", "img2strokes --method kasao --ta 150 --units figure10 | strokes-render -o {out}",
     "Figure 10 (b): Ta = 150, the paper's best: the face is back, in large flat areas."),
    ("figure10-ta240", "img2strokes --method kasao --ta 240 --units figure10 | strokes-render -o {out}",
     "Figure 10 (c): Ta = 240: more, smaller merged areas, and the facial features."),
    ("connected", "img2strokes --method kasao --ta 150 --units figure11 | strokes-map 'bend = 1.6' "
                  "| strokes-render -o {out} --brush curved",
     "Connected segments for the homogeneous areas, fine ones for edges and contrast (Figure 11c), A_user = 1.6."),
]
STYLES = [
    ("vangogh", "Van Gogh (Kasao and Miyata 4.4.1): connected segments, their directions carried from the most "
                "conspicuous strokes, curled with A_user = 1.6, shaded by thinness."),
    ("renoir", "Renoir (4.4.2): connected segments duplicated along their secondary axis, round strokes for the "
               "first-level areas, colours faded toward white with stroke length."),
    ("dufy", "Dufy (4.4.3): single large strokes from merged segments (Ta = 160, no adaptive condition), deep "
             "centre lines with light surroundings."),
]


def write_astronaut(path: Path, size: int) -> None:
    """scikit-image's astronaut as a PNG of ``size`` pixels a side."""
    import numpy as np
    from skimage import data, transform

    from strokefmt.imaging.imageio import write_image
    img = transform.resize(data.astronaut() / 255, (size, size), anti_aliasing=True)
    write_image(str(path), np.dstack([img, np.ones((size, size))]).astype(np.float32), blend="srgb")


def main():
    sys.path.insert(0, str(HERE.parent))
    OUT.mkdir(exist_ok=True)
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    photo256 = OUT / ".astronaut256.png"
    write_astronaut(photo256, 256)
    lines = ["# Gallery", "",
             "Made by `python docs/make_gallery.py` from scikit-image's astronaut, with the commands shown.", ""]
    for name, cmd, caption in ITEMS:
        out = OUT / f"{name}.png"
        subprocess.run(["bash", "-o", "pipefail", "-c", cmd.format(out=out, photo256=photo256)], check=True, env=env)
        lines += [f"## {name}", "", caption, "", "```text", cmd.format(out=f"{name}.png", photo256="photo.png"), "```",
                  "", f"![{name}](gallery/{name}.png)", ""]
    # the styles of examples/Makefile, from the 512-pixel astronaut
    photo = OUT / ".astronaut.png"
    write_astronaut(photo, 512)
    work = OUT / ".styles"
    subprocess.run(["make", "-s", "-C", str(HERE.parent / "examples"), *(n for n, _ in STYLES), f"PHOTO={photo}",
                    f"OUT={work}"], check=True, env=env)
    for name, caption in STYLES:
        (work / f"{name}.png").replace(OUT / f"{name}.png")
        lines += [f"## {name}", "", caption, "", "```text",
                  f"make -C examples {name} PHOTO=photo.png OUT=out", "```", "", f"![{name}](gallery/{name}.png)", ""]
    subprocess.run(["rm", "-rf", str(work)], check=True)
    photo.unlink()
    photo256.unlink()
    from example_gallery import make as example_figures
    lines += example_figures(OUT, env)
    (HERE / "GALLERY.md").write_text("\n".join(lines))


if __name__ == "__main__":
    main()
