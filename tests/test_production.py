"""examples/Makefile: a folder of photos in several styles, prints and animations, with make."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
BIN = str(Path(sys.executable).parent) + os.sep


def make(*args, check=True):
    result = subprocess.run(["make", "-C", str(EXAMPLES), f"BIN={BIN}", *args], capture_output=True, text=True)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def write_photo(path, img, h=72):
    from skimage import transform

    from strokefmt.imaging.imageio import write_image
    small = transform.resize(img / 255, (h, int(h * img.shape[1] / img.shape[0])), anti_aliasing=True)
    write_image(str(path), np.dstack([small, np.ones(small.shape[:2])]).astype(np.float32), blend="srgb")


def image_size(path):
    import OpenImageIO as oiio
    spec = oiio.ImageInput.open(str(path)).spec()
    return spec.width, spec.height


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    from skimage import data
    d = tmp_path_factory.mktemp("studio")
    (d / "photos").mkdir()
    write_photo(d / "photos" / "astronaut.png", data.astronaut())
    write_photo(d / "photos" / "coffee.png", data.coffee())
    return d


def test_batch_then_only_what_changed(studio):
    photos, out = studio / "photos", studio / "out"
    make("-j2", "batch", f"PHOTOS={photos}", f"OUT={out}")
    expected = sorted(f"{n}-{s}.{e}" for n in ("astronaut", "coffee") for s in ("sample", "ellipses", "segments")
                      for e in ("png", "strokes"))
    assert sorted(os.listdir(out)) == expected
    assert image_size(out / "coffee-segments.png") == image_size(photos / "coffee.png") == (108, 72)
    assert make("-q", "batch", f"PHOTOS={photos}", f"OUT={out}", check=False).returncode == 0  # up to date
    later = time.time() + 5
    os.utime(photos / "coffee.png", (later, later))
    commands = make("-n", "batch", f"PHOTOS={photos}", f"OUT={out}").stdout
    assert "coffee.png" in commands and "astronaut" not in commands
    assert commands.count("img2strokes") == 3 and commands.count("strokes-render") == 3


def test_a_failed_step_leaves_no_target(studio, tmp_path):
    photos = tmp_path / "photos"
    photos.mkdir()
    (photos / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\n not really")
    out = tmp_path / "out"
    result = make("-k", "batch", f"PHOTOS={photos}", f"OUT={out}", check=False)
    assert result.returncode != 0 and "broken.png" in result.stderr
    assert os.listdir(out) == []  # no target, no temporary file


def test_print_and_animation(studio):
    out = studio / "anim"
    a, b = studio / "a.strokes", studio / "b.strokes"
    for path, args in ((a, []), (b, ["--shape", "ellipse", "--seed", "2"])):
        subprocess.run([BIN + "img2strokes", str(studio / "photos" / "astronaut.png"), "-o", str(path), *args],
                       check=True)
    make("print", f"PAINTING={a}", "DPI=50")
    assert image_size(studio / "a-A2.tif") == (827, 827)  # A2 at 50 dpi is 827 x 1169; the canvas is square
    make("animation", f"A={a}", f"B={b}", f"OUT={out}", "FRAMES=5", "FPS=10")
    import av
    with av.open(str(out / "animation.mp4")) as c:
        assert sum(1 for _ in c.decode(video=0)) == 5
    assert make("-q", "animation", f"A={a}", f"B={b}", f"OUT={out}", check=False).returncode == 0
