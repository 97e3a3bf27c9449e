"""The makefiles of examples/ run on small inputs, and re-run only what changed."""

import os
import subprocess
import time

import numpy as np
from conftest import ROOT

from strokefmt.imaging.imageio import read_image, write_image


def frame(path, shift):
    h, w = 48, 64
    yy, xx = np.mgrid[0:h, 0:w]
    img = np.zeros((h, w, 4), np.float32)
    img[..., 0] = ((xx + shift) % 64) / 64
    img[..., 1] = yy / h
    img[..., 2] = ((xx - 32 - shift) ** 2 + (yy - 24) ** 2 < 200)
    img[..., 3] = 1
    write_image(str(path), img, blend="srgb")


def test_rotoscope_makefile(tmp_path, env):
    frames, out = tmp_path / "frames", tmp_path / "out"
    frames.mkdir()
    frame(frames / "f001.png", 0)
    frame(frames / "f002.png", 8)
    cmd = ["make", "-s", "-C", str(ROOT / "examples" / "rotoscope"), f"FRAMES={frames}", f"OUT={out}", "-j2"]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    a, b = read_image(str(out / "f001.png")), read_image(str(out / "f002.png"))
    assert a.shape == (48, 64, 4) and not np.array_equal(a, b)
    # the painted frame follows its frame: the disc (blue) moved right with it
    assert a[24, 28:36, 2].mean() > a[24, 40:48, 2].mean()
    assert b[24, 36:44, 2].mean() > b[24, 24:32, 2].mean()
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    time.sleep(0.05)
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before
    # a changed frame repaints only itself
    time.sleep(0.05)
    frame(frames / "f002.png", 16)
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    after = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    assert after["f001.png"] == before["f001.png"] and after["f002.png"] != before["f002.png"]
    assert not [p for p in os.listdir(out) if p.startswith(".")]


def test_styles_makefile(tmp_path, env):
    from skimage import data, transform
    photo = tmp_path / "photo.png"
    img = transform.resize(data.astronaut() / 255.0, (160, 160), anti_aliasing=True).astype(np.float32)
    write_image(str(photo), np.dstack([img, np.ones((160, 160), np.float32)]), blend="srgb")
    out = tmp_path / "out"
    cmd = ["make", "-s", "-C", str(ROOT / "examples"), "vangogh", "renoir", "dufy", f"PHOTO={photo}", f"OUT={out}"]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    images = {name: read_image(str(out / f"{name}.png")) for name in ("vangogh", "renoir", "dufy")}
    for name, image in images.items():
        assert image.shape == (160, 160, 4), name
    assert not np.array_equal(images["vangogh"], images["renoir"])
    assert not np.array_equal(images["renoir"], images["dufy"])
    # each still reads as the photo: closer to it than to a flat grey
    for name, image in images.items():
        err = np.sqrt(((image[..., :3] - img) ** 2).mean())
        flat = np.sqrt(((img.mean(axis=(0, 1)) - img) ** 2).mean())
        assert err < flat, name
