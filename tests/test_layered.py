"""Layered files (strokefmt/render/layered.py): OpenRaster and PSD, read back by a reader we did not write
(psd-tools) and by the OpenRaster rules, each layer a value of the layer column, stacked to the flat render."""

import io
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting
from PIL import Image

from strokefmt.format.stream import encode
from strokefmt.imaging.imageio import read_image
from strokefmt_tools.render import main


def painting_in_layers():
    """Three layers of translucent stamps and one of cones, on a 160 x 120 canvas."""
    p = make_painting(300, seed=5, width=160, height=120, extra=("layer",))
    p.strokes["layer"] = np.arange(300) % 3
    p.strokes["size"] = np.maximum(p.strokes["size"], 5)
    return p


def render_to(tmp_path, painting, name, *args):
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(painting.header, painting.strokes))
    result = CliRunner().invoke(main, [str(src), "-o", str(tmp_path / name), *args])
    assert result.exit_code == 0, result.stderr
    return tmp_path / name


def flat_srgb(tmp_path, painting):
    return read_image(str(render_to(tmp_path, painting, "flat.png", "--blend", "srgb")))[..., :3]


def test_a_psd_has_a_layer_a_value_and_psd_tools_stacks_it_to_the_flat_render(tmp_path):
    from psd_tools import PSDImage

    p = painting_in_layers()
    psd = PSDImage.open(render_to(tmp_path, p, "p.psd"))
    assert (psd.width, psd.height) == (160, 120)
    assert [layer.name for layer in psd] == ["background", "layer 0", "layer 1", "layer 2"]
    stacked = np.asarray(psd.composite(force=True))[..., :3] / 255.0
    flat = flat_srgb(tmp_path, p)
    # measured: mean 0.0004, the 8-bit rounding of each layer
    assert np.abs(stacked - flat).mean() < 0.002 and np.abs(stacked - flat).max() < 0.02
    second = np.asarray(psd[2].topil())  # layer 1 alone: transparent where it has no stroke
    assert (second[..., 3] == 0).mean() > 0.05 and (second[..., 3] > 120).mean() > 0.05


def test_an_openraster_file_follows_the_format_and_stacks_to_the_flat_render(tmp_path):
    p = painting_in_layers()
    data = render_to(tmp_path, p, "p.ora").read_bytes()
    z = zipfile.ZipFile(io.BytesIO(data))
    first = z.infolist()[0]
    assert first.filename == "mimetype" and first.compress_type == zipfile.ZIP_STORED
    assert data[30:38] == b"mimetype" and z.read("mimetype") == b"image/openraster"
    stack = ET.fromstring(z.read("stack.xml"))
    assert (stack.get("w"), stack.get("h")) == ("160", "120")
    layers = stack.find("stack").findall("layer")
    assert [layer.get("name") for layer in layers] == ["layer 2", "layer 1", "layer 0", "background"]  # top first
    out = np.zeros((120, 160, 3))
    for layer in reversed(layers):  # "over", bottom up, as svg:src-over says
        rgba = np.asarray(Image.open(io.BytesIO(z.read(layer.get("src")))).convert("RGBA")) / 255.0
        out = rgba[..., :3] * rgba[..., 3:] + out * (1 - rgba[..., 3:])
    flat = flat_srgb(tmp_path, p)
    assert np.abs(out - flat).mean() < 0.002 and np.abs(out - flat).max() < 0.02
    merged = np.asarray(Image.open(io.BytesIO(z.read("mergedimage.png"))).convert("RGB")) / 255.0
    assert np.abs(merged - flat).max() < 0.02
    assert max(Image.open(io.BytesIO(z.read("Thumbnails/thumbnail.png"))).size) <= 256
    assert render_to(tmp_path, p, "q.ora").read_bytes() == data  # the same painting, the same bytes


@pytest.mark.parametrize("args, message", [(["--region", "0,0,10,10"], "not layered files"),
                                           (["--fuse", "x.png"], "not layered files"),
                                           (["--medium", "oil"], "not drawn into layered files")])
def test_layered_files_refuse_what_only_flat_images_do(tmp_path, args, message):
    p = painting_in_layers()
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    (tmp_path / "x.png").write_bytes(b"")
    result = CliRunner().invoke(main, [str(src), "-o", str(tmp_path / "o.psd"), *args])
    assert result.exit_code == 2 and message in result.stderr and not (tmp_path / "o.psd").exists()


def test_gimp_opens_the_psd_and_flattens_it_to_the_flat_render(tmp_path):
    """Debian's GIMP (2.10, batch mode) loads the PSD, flattens its layers and saves a PNG: the flat render.
    (GIMP 2.10 as Debian ships it has no OpenRaster loader, a Python plug-in there; GIMP 3 reads it in C.)"""
    import os
    import subprocess

    gimp = os.environ.get("STROKEFMT_GIMP", "/usr/bin/gimp-console")
    p = painting_in_layers()
    psd = render_to(tmp_path, p, "p.psd")
    out = tmp_path / "gimp.png"
    script = (f'(let* ((image (car (gimp-file-load RUN-NONINTERACTIVE "{psd}" "{psd}")))'
              f' (drawable (car (gimp-image-flatten image))))'
              f' (file-png-save RUN-NONINTERACTIVE image drawable "{out}" "{out}" 0 9 0 0 0 0 0) (gimp-quit 0))')
    subprocess.run([gimp, "-i", "-d", "-f", "-b", script], capture_output=True, timeout=120, check=True,
                   env={**os.environ, "HOME": str(tmp_path)})
    flattened = np.asarray(Image.open(out).convert("RGB")) / 255.0
    flat = flat_srgb(tmp_path, p)
    assert np.abs(flattened - flat).mean() < 0.003 and np.abs(flattened - flat).max() < 0.03


def test_pyora_composites_the_openraster_layers_to_the_flat_render(tmp_path):
    """pyora (a reader we did not write) stacks the layers of stack.xml itself (not mergedimage.png)."""
    from pyora import Project

    p = painting_in_layers()
    project = Project.load(str(render_to(tmp_path, p, "p.ora")))
    assert [layer.name for layer in project.children] == ["layer 2", "layer 1", "layer 0", "background"]
    stacked = np.asarray(project.get_image_data(use_original=False).convert("RGB")) / 255.0
    flat = flat_srgb(tmp_path, p)
    assert np.abs(stacked - flat).mean() < 0.003 and np.abs(stacked - flat).max() < 0.03
