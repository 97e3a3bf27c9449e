"""The print's compressor (issue 24): zlib, zlib-ng and ISA-L at levels 1-3 on the rows of a rendered print,
and the whole 20000-pixel-wide TIFF beside OpenImageIO writing as many pixels uncompressed, in the same run.

zlib-ng and ISA-L are measured only when installed (`pip install zlib-ng isal`); neither is a dependency
(strokefmt/imaging/deflate.py says why not ISA-L).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import zlib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render import BIN, print_painting, process  # noqa: E402


def print_rows(painting_path, width: int, rows: int = 3000) -> bytes:
    """8-bit RGB rows of the print, from its middle."""
    from strokefmt.format.painting import read_painting
    from strokefmt.imaging.srgb8 import encode_srgb8
    from strokefmt.render import output_size
    from strokefmt.render.compose import render_bands
    p = read_painting(str(painting_path))
    w, h = output_size(p.header, width=width)
    out = []
    y0 = (h - rows) // 2
    render_bands(p, w, h, lambda y, band: out.append(encode_srgb8(band, 3).tobytes()),
                 band_rows=max(1, 4_000_000 // w), window=(0, y0, w, rows))
    return b"".join(out)


def codecs():
    yield "zlib", zlib, (1, 2, 3, 6)
    try:
        from zlib_ng import zlib_ng
        yield "zlib-ng", zlib_ng, (1, 2, 3)
    except ImportError:
        print("zlib-ng: not installed, not measured")
    try:
        from isal import isal_zlib
        yield "isal", isal_zlib, (0, 1, 2, 3)
    except ImportError:
        print("isal: not installed, not measured (dropped: its streams are not reproducible)")


def compressors(raw: bytes) -> None:
    for name, module, levels in codecs():
        for level in levels:
            t = time.perf_counter()
            packed = module.compress(raw, level)
            dt = time.perf_counter() - t
            assert zlib.decompress(packed) == raw
            print(f"{name:8s} level {level}: {len(raw) / dt / 1e6:6.0f} MB/s on one core, "
                  f"{len(packed) / len(raw) * 100:.2f} % of the pixels' bytes")


def oiio_uncompressed(path: Path, w: int, h: int) -> float:
    import OpenImageIO as oiio
    band = np.random.default_rng(0).integers(0, 255, (max(1, 4_000_000 // w), w, 3), np.uint8)
    t = time.perf_counter()
    o = oiio.ImageOutput.create(str(path))
    o.open(str(path), oiio.ImageSpec(w, h, 3, "uint8"))
    for y in range(0, h, len(band)):
        n = min(len(band), h - y)
        o.write_scanlines(y, y + n, 0, band[:n])
    o.close()
    return time.perf_counter() - t


def main() -> None:
    from strokefmt.format.painting import read_painting
    from strokefmt.render import output_size
    with tempfile.TemporaryDirectory() as tmp:
        src = print_painting(tmp)
        raw = print_rows(src, 20000)
        print(f"{len(raw) / 1e6:.0f} MB of the print's rows (8-bit RGB)")
        compressors(raw)
        w, h = output_size(read_painting(str(src)).header, width=20000)
        base = oiio_uncompressed(Path(tmp) / "base.tif", w, h)
        os.unlink(Path(tmp) / "base.tif")
        for level in (1, 3):
            t, rss = process(BIN / "strokes-render", src, "-o", Path(tmp) / "p.tif", "--width", 20000,
                             "--png-level", level)
            size = os.path.getsize(Path(tmp) / "p.tif") / 1e6
            print(f"print {w} x {h} TIFF, --png-level {level}: {t:.1f} s, peak {rss:.0f} MB, {size:.0f} MB; "
                  f"OpenImageIO writing as many pixels uncompressed: {base:.1f} s ({t / base:.2f}x)")


if __name__ == "__main__":
    main()
