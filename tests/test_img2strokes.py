"""img2strokes: the sampling painter, spice, and bad input."""

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt import decode
from strokefmt.imaging import spice
from strokefmt.imaging.imageio import encode_pixels
from strokefmt.methods.haeberli.sample import SampleOptions, paint
from strokefmt.render import render
from strokefmt_tools.img2strokes import main


def write_image(path, pixels, sample="uint8"):
    import OpenImageIO as oiio
    h, w, c = pixels.shape
    out = oiio.ImageOutput.create(str(path))
    out.open(str(path), oiio.ImageSpec(w, h, c, sample))
    scale = {"uint8": 255, "uint16": 65535}.get(sample)
    out.write_image(np.round(pixels * scale).astype(np.uint8 if sample == "uint8" else np.uint16)
                    if scale else pixels.astype(np.float32))
    out.close()


@pytest.mark.parametrize("name, psnr_floor, ssim_floor", [
    ("astronaut", 22.0, 0.68), ("chelsea", 27.7, 0.71), ("coffee", 23.3, 0.62),
])
def test_default_painting_still_reads_as_the_photo(name, psnr_floor, ssim_floor):
    # measured here: astronaut 23.11 dB / 0.726, chelsea 28.74 / 0.756, coffee 24.32 / 0.665
    from skimage import data
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity
    img = getattr(data, name)().astype(np.float32) / 255
    p = paint(img)
    rgb = encode_pixels(render(p, img.shape[1], img.shape[0]), "linear", "uint8")[..., :3]
    assert peak_signal_noise_ratio(img, rgb, data_range=1) > psnr_floor
    assert structural_similarity(img, rgb, channel_axis=2, data_range=1) > ssim_floor
    # and it is a painting, not the photo: far fewer strokes than pixels, and strokes long enough to see
    assert len(p) < img.shape[0] * img.shape[1] / 3
    assert p.strokes["size"].mean() > 6


def test_strokes_run_along_a_straight_edge():
    img = np.zeros((120, 160, 3), np.float32)
    yy, xx = np.mgrid[0:120, 0:160]
    # an edge through the centre at 30 degrees (counter-clockwise as displayed)
    img[(xx - 80) * np.sin(np.radians(30)) + (yy - 60) * np.cos(np.radians(30)) > 0] = 1
    p = paint(img, SampleOptions(spacing=4, detail=0, seed=1))
    s = p.strokes
    dist = np.abs((s["x"] - 80) * np.sin(np.radians(30)) + (s["y"] - 60) * np.cos(np.radians(30)))
    near = dist < 6
    assert near.sum() > 20
    err = np.abs((s["direction"][near] - 30 + 90) % 180 - 90)
    assert np.median(err) < 3 and err.max() < 12


def test_constant_direction_and_count():
    img = np.random.default_rng(0).random((100, 100, 3)).astype(np.float32)
    p = paint(img, SampleOptions(count=400, detail=0, direction="constant", angle=45))
    assert 350 <= len(p) <= 450 and (p.strokes["direction"] == 45).all()


def test_detail_is_placed_by_focus():
    img = np.full((100, 200, 3), 0.5, np.float32)
    focus = np.zeros((100, 200), np.float32)
    focus[:, 150:] = 1
    p = paint(img, SampleOptions(spacing=5, detail=1, seed=2), focus=focus)
    small = p.strokes["size"] < p.strokes["size"].max()
    assert small.sum() > 50 and (p.strokes["x"][small] > 145).all()


def test_spice():
    rng = np.random.default_rng(0)
    flat = np.full((40, 40, 3), 0.3, np.float32)
    assert np.allclose(spice.push_edges(flat, 9, 0.8), flat, atol=1e-6)
    step = np.zeros((40, 40, 3), np.float32)
    step[:, 20:] = 0.6
    pushed = spice.push_edges(step, 9, 0.8)
    assert pushed[20, 18, 0] == 0 and pushed[20, 21, 0] > 0.6  # the light side gets lighter at the edge
    grey = np.repeat(rng.random((30, 30, 1)), 3, axis=2).astype(np.float32)
    assert np.allclose(spice.saturate(grey, 1.8), grey, atol=1e-6)
    colour = np.array([[[0.6, 0.4, 0.3]]], np.float32)
    more = spice.saturate(colour, 1.5)
    assert np.ptp(more) > np.ptp(colour)
    assert spice.luminance(more)[0, 0] == pytest.approx(spice.luminance(colour)[0, 0], abs=1e-6)
    img = rng.random((50, 50, 3)).astype(np.float32)
    q = spice.quantize(spice.add_noise(img, 0.05, rng), 8, rng)
    assert len(np.unique(q.reshape(-1, 3), axis=0)) <= 8


def test_cli_default_sample_and_seeds():
    a = CliRunner().invoke(main, ["--seed", "3"])
    assert a.exit_code == 0, a.stderr
    h, r = decode(a.stdout_bytes)
    assert (h.width, h.height) == (512, 512) and len(r) > 5000
    assert h.meta["source"] == "skimage.data.astronaut"
    assert a.stdout_bytes == CliRunner().invoke(main, ["--seed", "3"]).stdout_bytes
    assert a.stdout_bytes != CliRunner().invoke(main, ["--seed", "4"]).stdout_bytes


def test_cli_reads_16_bit_float_grey_and_alpha(tmp_path):
    rng = np.random.default_rng(1)
    for name, pixels, sample in (("a16.png", rng.random((30, 40, 3)), "uint16"),
                                 ("g.png", rng.random((30, 40, 1)), "uint8"),
                                 ("f.exr", rng.random((30, 40, 3)) * 0.9, "float"),
                                 ("rgba.png", np.dstack([rng.random((30, 40, 3)), np.ones((30, 40, 1))]), "uint8")):
        path = tmp_path / name
        write_image(path, pixels, sample)
        result = CliRunner().invoke(main, [str(path), "--spacing", "3"])
        assert result.exit_code == 0, (name, result.stderr)
        h, r = decode(result.stdout_bytes)
        assert (h.width, h.height) == (40, 30) and len(r) > 50


@pytest.mark.parametrize("name, colour, sample, step", [("a16.png", (0.25, 0.5, 0.75), "uint16", 1 / 65535),
                                                         ("g16.png", (0.4,), "uint16", 1 / 65535),
                                                         ("g.png", (0.4,), "uint8", 1 / 255),
                                                         ("rgba.png", (0.25, 0.5, 0.75, 1.0), "uint8", 1 / 255)])
def test_each_sample_type_gives_the_image_s_own_colours(tmp_path, name, colour, sample, step):
    # a flat image in each layout: every stroke its colour, to the file's own quantum (a 16-bit file read on an
    # 8-bit scale, or grey read into red alone, would be far off); grey is the same on all three channels
    path = tmp_path / name
    write_image(path, np.ones((30, 40, len(colour))) * colour, sample)
    result = CliRunner().invoke(main, [str(path), "--spacing", "3"])
    assert result.exit_code == 0, result.stderr
    _, r = decode(result.stdout_bytes)
    want = colour * 3 if len(colour) == 1 else colour[:3]
    for channel, value in zip("rgb", want):
        assert np.abs(r[channel] - np.round(value / step) * step).max() < 1e-6, channel


def test_cli_bad_images(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    result = CliRunner().invoke(main, [str(bad)])
    assert result.exit_code == 1
    assert result.stderr.startswith(f"img2strokes: error: {bad}: cannot read image") and \
        result.stderr.count("\n") == 1
    result = CliRunner().invoke(main, [str(tmp_path / "none.png")])
    assert result.exit_code == 1 and result.stderr == f"img2strokes: error: {tmp_path / 'none.png'}: no such file\n"
    tiny = tmp_path / "tiny.png"
    write_image(tiny, np.zeros((1, 1, 3)))
    result = CliRunner().invoke(main, [str(tiny)])
    assert result.exit_code == 2 and "cannot be painted (need at least 2x2 pixels)" in result.stderr
    clear = tmp_path / "clear.png"
    write_image(clear, np.zeros((10, 10, 4)))
    result = CliRunner().invoke(main, [str(clear)])
    assert result.exit_code == 2 and "fully transparent" in result.stderr
    big = tmp_path / "big.png"
    write_image(big, np.zeros((100, 100, 3)))
    result = CliRunner().invoke(main, [str(big), "--max-pixels", "5000"])
    assert result.exit_code == 2 and "more than the limit of 5000" in result.stderr




@pytest.mark.parametrize("painter", ["vangogh", "renoir", "dufy"])
def test_painter_styles(tmp_path, painter):
    """--method kasao --painter NAME: a painting that records its painter, the same bytes for the same seed."""
    from skimage import data, transform

    from strokefmt import decode
    from strokefmt.imaging.imageio import write_image
    photo = tmp_path / "p.png"
    img = transform.resize(data.astronaut() / 255.0, (96, 96), anti_aliasing=True).astype(np.float32)
    write_image(str(photo), np.dstack([img, np.ones((96, 96), np.float32)]), blend="srgb")
    args = [str(photo), "--method", "kasao", "--painter", painter, "--seed", "3"]
    a, b = CliRunner().invoke(main, args), CliRunner().invoke(main, args)
    assert a.exit_code == 0, a.stderr
    assert a.stdout_bytes == b.stdout_bytes
    header, strokes = decode(a.stdout_bytes)
    assert header.meta["painter"] == painter and len(strokes) > 50 and (header.width, header.height) == (96, 96)


def test_painter_needs_the_kasao_method():
    result = CliRunner().invoke(main, ["--painter", "dufy"])
    assert result.exit_code == 2 and "--painter dufy paints with --method kasao" in result.stderr


@pytest.mark.parametrize("name, alpha", [("linear.exr", None), ("opaque.exr", 1.0), ("linear.tif", None)])
def test_a_float_photo_is_linear_light_and_gives_the_colours_it_shows(tmp_path, name, alpha):
    # a float file holds (premultiplied) linear light, as strokes-render's EXR does: sRGB 0.25, 0.5, 0.75 is
    # stored as about 0.051, 0.214, 0.523; read as sRGB values the strokes would be far too dark
    from strokefmt.format.colorspace import srgb_to_linear
    shown = np.array([0.25, 0.5, 0.75])
    stored = srgb_to_linear(shown, np.float64) * (alpha or 1)
    pixels = np.ones((30, 40, 3 if alpha is None else 4)) * (list(stored) + ([] if alpha is None else [alpha]))
    write_image(tmp_path / name, pixels, "float")
    result = CliRunner().invoke(main, [str(tmp_path / name), "--spacing", "3"])
    assert result.exit_code == 0, result.stderr
    _, r = decode(result.stdout_bytes)
    for channel, value in zip("rgb", shown):
        assert np.abs(r[channel] - value).max() < 1e-5, channel


def test_a_float_photo_with_alpha_is_premultiplied(tmp_path):
    from strokefmt.format.colorspace import srgb_to_linear
    from strokefmt.imaging.imageio import load_photo
    shown = np.array([0.25, 0.5, 0.75])
    write_image(tmp_path / "half.exr", np.ones((4, 5, 4)) * [*(srgb_to_linear(shown, np.float64) * 0.5), 0.5], "float")
    photo = load_photo(str(tmp_path / "half.exr"), 10**6)
    assert np.abs(photo[..., :3] - shown).max() < 1e-5 and np.abs(photo[..., 3] - 0.5).max() < 1e-7


def test_a_float_depth_map_is_read_as_data(tmp_path):
    # a depth map in a float file is distances, not light: not sRGB-encoded (a flat map paints as no map at all)
    from strokefmt.imaging.imageio import load_photo
    write_image(tmp_path / "depth.exr", np.full((30, 40, 1), 0.2), "float")
    assert np.abs(load_photo(str(tmp_path / "depth.exr"), 10**6, colour=False) - 0.2).max() < 1e-7
    assert np.abs(load_photo(str(tmp_path / "depth.exr"), 10**6) - 0.2).max() > 0.2  # (as a photo: 0.48)
