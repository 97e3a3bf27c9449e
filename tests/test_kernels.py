"""The compiled kernels (strokefmt/kernels): built by the install, the numpy rasterizer's pixels, the formula's
bytes, the same result on any number of threads, and lengths checked before a kernel reads a buffer."""

import io
import struct
import zlib

import numpy as np
import pytest
from conftest import make_painting
from PIL import Image

from strokefmt.imaging import srgb8
from strokefmt.imaging.deflate import PIECE
from strokefmt.imaging.png8 import PngWriter
from strokefmt.imaging.tiff8 import TiffWriter
from strokefmt.kernels import _native
from strokefmt.render import render
from strokefmt.render.compose import resolve_backend
from strokefmt.render.video import rgb_to_yuv420p, rgb_to_yuv420p_numpy

STAMPS = ["circle", "ellipse", "rect", "line", "points", "polygon", "curve"]


def test_the_install_built_the_kernels_and_auto_uses_them():
    # gcc and the Python headers are on every machine the project supports: a missing build is a bug
    assert resolve_backend("auto") == "compiled"
    assert _native.stamps.__doc__.startswith("stamps(")


@pytest.mark.parametrize("brush", STAMPS)
def test_every_stamp_brush_gives_the_numpy_rasterizers_pixels(brush):
    # thin and thick, straight and bent, at every angle: the row spans must never cut a covered pixel
    p = make_painting(600, seed=5, width=300, height=200, extra=("thinness", "bend"))
    s = p.strokes
    s["shape"] = p.header.brush_index(brush, add=True)
    s["thinness"] = np.linspace(0, 0.99, len(s))
    s["bend"] = np.linspace(-2, 2, len(s))
    s["size"] = np.linspace(0.5, 60, len(s))
    compiled = render(p, 300, 200, backend="compiled")
    reference = render(p, 300, 200, backend="numpy")
    assert np.abs(compiled - reference).max() < 1e-5


@pytest.mark.parametrize("brush", ["rect", "cone", "curved", "legacy"])
def test_the_result_does_not_depend_on_the_number_of_threads(brush, monkeypatch):
    p = make_painting(3000, seed=2, width=400, height=300, extra=("bend",))
    p.strokes["shape"] = p.header.brush_index(brush, add=True)
    many = render(p, 400, 300)
    monkeypatch.setenv("STROKEFMT_THREADS", "1")
    one = render(p, 400, 300)
    assert one.tobytes() == many.tobytes()


def test_a_buffer_shorter_than_its_sizes_is_refused_before_the_kernel_runs():
    canvas = np.zeros((10, 10, 4), np.float32)
    params = np.zeros((3, 16))
    with pytest.raises(ValueError, match="params"):
        _native.stamps(canvas, 10, 10, params, 4, np.zeros(0), 0, np.zeros(0), 0, 2)
    with pytest.raises(ValueError, match="canvas"):
        _native.stamps(canvas, 11, 10, params, 3, np.zeros(0), 0, np.zeros(0), 0, 2)
    with pytest.raises(ValueError, match="order or starts"):
        _native.nearest(np.zeros(1), np.zeros(1), np.zeros(1, np.int32), 1, np.array([5]), np.array([0, 1]),
                        1, 1, 8.0, np.zeros((1, 13)), 1, 2)


def test_the_compiled_encoder_gives_the_formulas_bytes_in_every_straddling_bucket():
    table = srgb8._levels_table()
    buckets = np.flatnonzero(table == srgb8._AMBIGUOUS).astype(np.uint32)
    assert len(buckets) == 255  # one a level boundary
    low = np.arange(1 << srgb8.SHIFT, dtype=np.uint32)
    values = ((buckets[:, None] << srgb8.SHIFT) | low[None, :]).ravel().view(np.float32)
    values = values[values <= 1]
    pixels = np.ones((len(values), 1, 4), np.float32)
    pixels[:, 0, :3] = values[:, None]
    # over a million samples: the table is used, and its straddling buckets computed
    assert len(values) * 3 >= srgb8.TABLE_SAMPLES
    out = srgb8.encode_srgb8(pixels, 3)
    assert (out[:, 0, 0] == srgb8.exact_levels(values)).all()


@pytest.mark.parametrize("shape", [(40, 30), (1200, 700)])  # below and above the table's threshold
def test_the_compiled_encoder_equals_the_numpy_one(shape, monkeypatch):
    if shape[0] * shape[1] * 3 < srgb8.TABLE_SAMPLES:
        monkeypatch.setattr(srgb8, "_table", None)  # the formula path: no table made yet (once made, it serves all)
    rng = np.random.default_rng(7)
    px = rng.random(shape + (4,), dtype=np.float32)
    px[..., 3] = np.where(rng.random(shape) < 0.3, rng.random(shape), 1)
    px[..., :3] *= px[..., 3:]
    px[0, 0] = [np.nan, 2, -1, 0.5]
    px[0, 1] = [0.3, 0.3, 0.3, 0]
    for channels in (3, 4):
        assert srgb8.encode_srgb8(px, channels).tobytes() == srgb8.encode_srgb8(px, channels, compiled=False).tobytes()


def test_video_frames_over_black_and_their_yuv_follow_the_numpy_reference():
    rng = np.random.default_rng(3)
    px = rng.random((64, 96, 4), dtype=np.float32)
    px[..., 3] = np.where(rng.random((64, 96)) < 0.5, rng.random((64, 96)), 1)
    px[..., :3] *= px[..., 3:]
    rgb = srgb8.encode_over_black(px, linear=True)
    alpha = np.clip(px[..., 3:], 0, 1)
    straight = np.clip(np.where(px[..., 3:] > 0, px[..., :3] / np.maximum(px[..., 3:], 1e-12), 0), 0, 1)
    expected = np.round(np.clip(srgb8.linear_to_srgb(straight), 0, 1) * alpha * np.float32(255)).astype(np.uint8)
    assert np.abs(rgb.astype(int) - expected).max() <= 1
    assert (rgb == expected).mean() > 0.999
    frame = rng.integers(0, 256, (360, 640, 3), dtype=np.uint8)
    diff = np.abs(rgb_to_yuv420p(frame).astype(int) - rgb_to_yuv420p_numpy(frame))
    assert diff.max() <= 1 and (diff == 0).mean() > 0.9999


def written(writer_class, image, cuts, level=3, **options):
    f = io.BytesIO()
    h, w, c = image.shape
    writer = writer_class(f, w, h, c, level=level, threads=2, **options)
    for start, end in zip([0, *cuts], [*cuts, h]):
        writer.write_rows(image[start:end])
    writer.close()
    return f.getvalue()


def painted_image(h, w, channels, seed=0):
    """Flat areas and noise, as a painting has: compressible, but not to nothing."""
    rng = np.random.default_rng(seed)
    base = np.repeat(np.repeat(rng.integers(0, 256, (h // 16 + 1, w // 16 + 1, channels)), 16, 0), 16, 1)
    noise = rng.integers(0, 6, (h, w, channels))
    return ((base[:h, :w] + noise) % 256).astype(np.uint8)


@pytest.mark.parametrize("channels", [3, 4])
def test_png_pieces_decode_to_the_image_and_do_not_depend_on_the_bands(channels):
    image = painted_image(700, 1200, channels)
    assert image.size > 2 * PIECE  # several deflate pieces, primed by the ones before
    whole = written(PngWriter, image, [], dpi=300)
    assert written(PngWriter, image, [1, 2, 333, 699], dpi=300) == whole
    decoded = Image.open(io.BytesIO(whole))
    assert decoded.info["dpi"] == pytest.approx((300, 300), abs=0.01)
    assert np.array_equal(np.asarray(decoded), image)
    assert zlib.decompress(b"".join(_chunks(whole, b"IDAT")))[0] == 2  # the "up" filter


@pytest.mark.parametrize("writer", [PngWriter, TiffWriter])
def test_every_level_decodes_to_the_image(writer):
    image = painted_image(700, 1200, 3, seed=2)  # past two deflate pieces
    files = {level: written(writer, image, [350], level=level) for level in (0, 1, 2, 3, 6, 9)}
    for level, data in files.items():
        assert np.array_equal(np.asarray(Image.open(io.BytesIO(data))), image), level
    assert len(files[0]) > image.size > len(files[3]) and len(files[9]) <= len(files[6])


def _chunks(data, kind):
    at = 8
    while at < len(data):
        length, = struct.unpack(">I", data[at:at + 4])
        if data[at + 4:at + 8] == kind:
            yield data[at + 8:at + 8 + length]
        at += 12 + length


@pytest.mark.parametrize("channels", [3, 4])
def test_tiff_strips_decode_to_the_image_with_its_resolution(channels):
    image = painted_image(500, 1300, channels, seed=1)
    data = written(TiffWriter, image, [7, 250], dpi=254)
    assert written(TiffWriter, image, [499], dpi=254) == data
    decoded = Image.open(io.BytesIO(data))
    assert decoded.info["compression"] == "tiff_adobe_deflate"
    assert decoded.info["dpi"] == pytest.approx((254, 254))
    assert np.array_equal(np.asarray(decoded), image)
    assert decoded.tag_v2[278] * decoded.width * channels <= PIECE  # one strip a megabyte at most


def test_a_writer_refuses_to_end_before_its_last_row():
    writer = PngWriter(io.BytesIO(), 10, 10, 3, level=3, threads=1)
    writer.write_rows(np.zeros((4, 10, 3), np.uint8))
    with pytest.raises(ValueError, match="4 of 10 rows"):
        writer.close()
    writer.abandon()
