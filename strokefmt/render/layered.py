"""A painting as layered files that artists finish by hand: OpenRaster (MyPaint, Krita, GIMP) and Photoshop's PSD
(Photoshop, GIMP, Krita, Affinity, Photopea).

One layer for each value of the painting's ``layer`` column, lowest first, over a layer of the background
wash; each is the strokes of that layer alone, rendered over transparency.  The layers are blended as those
programs composite: "over", on sRGB-encoded values, full opacity, so stacked they give the flat render with
``--blend srgb`` (a painting made to be blended in linear light differs from its flat render at the
anti-aliased rims and translucent strokes, where the two blendings differ).  Partition brushes fill their
layer; a paint medium is a light on all the layers together and is not drawn into them.

Every layer is held in memory as 8-bit RGBA while the file is written (4 bytes a pixel a layer).
"""

from __future__ import annotations

import io

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting

#: Largest layered file, in bytes of 8-bit RGBA layers held at once.
MAX_LAYERED_BYTES = 4_000_000_000
#: OpenRaster's thumbnail fits in this square.
THUMBNAIL = 256


def layer_values(strokes) -> np.ndarray:
    """The distinct values of the ``layer`` column in drawing order (one layer of 0 without the column)."""
    if "layer" not in strokes.dtype.names:
        return np.zeros(1, np.int64)
    return np.unique(strokes["layer"])


def layer_images(painting: Painting, width: int, height: int, options) -> list:
    """``[(name, rgba8)]``, bottom first: the background wash, then each layer's strokes alone over
    transparency, blended on sRGB values (straight alpha, 8 bits)."""
    from strokefmt.imaging.imageio import _quantize, encode_pixels
    from strokefmt.render.colour import background_colour
    from strokefmt.render.compose import render

    values = layer_values(painting.strokes)
    if (len(values) + 1) * width * height * 4 > MAX_LAYERED_BYTES:
        raise StrokeError("usage", f"{len(values)} layers of {width} x {height} need more than "
                                   f"{MAX_LAYERED_BYTES // 10**9} GB: render a smaller size, or select layers "
                                   "(strokes-select 'layer == N')")
    flat = options.with_(blend="srgb", medium=None, ground=None)
    wash = np.broadcast_to(background_colour(painting.header, options.background, blend="srgb"), (height, width, 4))
    images = [("background", _quantize(encode_pixels(np.ascontiguousarray(wash), "srgb", "uint8"), "uint8"))]
    strokes = painting.strokes
    for value in values:
        alone = strokes if "layer" not in strokes.dtype.names else strokes[strokes["layer"] == value]
        pixels = render(Painting(painting.header, alone), width, height, flat.with_(background=(0, 0, 0, 0)),
                        max_pixels=width * height)
        images.append((f"layer {int(value)}", _quantize(encode_pixels(pixels, "srgb", "uint8"), "uint8")))
    return images


def composite(images: list) -> np.ndarray:
    """The layers stacked, "over" on straight 8-bit sRGB (what the programs that open them show), as floats."""
    out = np.zeros(images[0][1].shape, np.float64)
    for _, rgba in images:
        src = rgba / 255.0
        a = src[..., 3:4]
        keep = out[..., 3:4] * (1 - a)
        alpha = a + keep
        out[..., :3] = np.where(alpha > 0, (src[..., :3] * a + out[..., :3] * keep) / np.maximum(alpha, 1e-12), 0)
        out[..., 3:4] = alpha
    return out


def _png(rgba: np.ndarray) -> bytes:
    from PIL import Image
    buffer = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgba), "RGBA").save(buffer, "PNG", compress_level=6)
    return buffer.getvalue()


def ora_bytes(images: list, width: int, height: int) -> bytes:
    """An OpenRaster document: ``mimetype`` first and stored, ``stack.xml`` (the top layer first), a PNG a
    layer, ``mergedimage.png`` and ``Thumbnails/thumbnail.png``."""
    import zipfile
    from xml.sax.saxutils import quoteattr  # (here: it brings urllib and http.client, 25 ms, to every render)

    from PIL import Image
    merged = np.round(composite(images) * 255).astype(np.uint8)
    thumb = Image.fromarray(merged, "RGBA")
    thumb.thumbnail((THUMBNAIL, THUMBNAIL))
    entries = "".join(f'  <layer name={quoteattr(name)} src="data/layer{k}.png" x="0" y="0" opacity="1.000" '
                      f'visibility="visible" composite-op="svg:src-over"/>\n'
                      for k, (name, _) in reversed(list(enumerate(images))))
    stack = (f"<?xml version='1.0' encoding='UTF-8'?>\n<image version=\"0.0.5\" w=\"{width}\" h=\"{height}\">\n"
             f" <stack>\n{entries} </stack>\n</image>\n")
    files = [("mimetype", b"image/openraster", zipfile.ZIP_STORED),
             ("stack.xml", stack.encode("utf-8"), zipfile.ZIP_DEFLATED),
             *((f"data/layer{k}.png", _png(rgba), zipfile.ZIP_STORED) for k, (_, rgba) in enumerate(images)),
             ("mergedimage.png", _png(merged), zipfile.ZIP_STORED)]
    thumb_buffer = io.BytesIO()
    thumb.save(thumb_buffer, "PNG")
    files.append(("Thumbnails/thumbnail.png", thumb_buffer.getvalue(), zipfile.ZIP_STORED))
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as z:
        for name, data, method in files:  # a fixed date on every entry: the same painting, the same bytes
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = method
            z.writestr(info, data)
    return buffer.getvalue()


def psd_bytes(images: list, width: int, height: int) -> bytes:
    """A Photoshop document (psd-tools): an RGBA document, one pixel layer an image, bottom first, their alpha
    the layers' transparency."""
    from PIL import Image
    from psd_tools import PSDImage
    from psd_tools.api.layers import PixelLayer

    psd = PSDImage.new("RGBA", (width, height))
    for name, rgba in images:
        psd.append(PixelLayer.frompil(Image.fromarray(np.ascontiguousarray(rgba), "RGBA"), psd, name))
    buffer = io.BytesIO()
    psd.save(buffer)
    return buffer.getvalue()


WRITERS = {".ora": ora_bytes, ".psd": psd_bytes}


def is_layered(path: str) -> bool:
    """Whether ``path`` names a layered file (.ora, .psd)."""
    return path.lower().endswith(tuple(WRITERS))


def layered_bytes(path: str, painting: Painting, width: int, height: int, options) -> bytes:
    """The layered file ``path`` names (by its extension), of ``painting`` at ``width`` x ``height``."""
    writer = WRITERS[path.lower()[-4:]]
    return writer(layer_images(painting, width, height, options), width, height)
