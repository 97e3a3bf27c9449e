"""Speed and memory of strokes-render, each beside a baseline measured in the same run.

    python bench/render.py              # all but the gigapixel print
    BENCH_GIGAPIXEL=1 python bench/render.py
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BIN = Path(sys.executable).parent

from strokefmt import encode  # noqa: E402
from strokefmt.ops.grid import grid  # noqa: E402
from strokefmt.render import render  # noqa: E402


def rect_painting(n, w, h, seed=0):
    from strokefmt.format.painting import Painting
    p = Painting.empty(w, h, n=n)
    rng = np.random.default_rng(seed)
    s = p.strokes
    s["x"], s["y"] = rng.uniform(0, w, n), rng.uniform(0, h, n)
    for c in "rgb":
        s[c] = rng.random(n)
    s["a"] = rng.uniform(0.5, 1, n)
    s["size"] = rng.uniform(4, 24, n)
    s["direction"] = rng.uniform(0, 360, n)
    s["shape"] = p.header.brush_index("rect")
    return p


def bare_skia(p, w, h):
    """The baseline: a plain skia-python loop drawing the same rectangles."""
    import skia
    s = p.strokes
    info = skia.ImageInfo.Make(w, h, skia.kRGBA_F32_ColorType, skia.kPremul_AlphaType)
    surface = skia.Surface.MakeRaster(info)
    canvas = surface.getCanvas()
    paint = skia.Paint(AntiAlias=True)
    xs, ys, half = s["x"].tolist(), s["y"].tolist(), (s["size"] / 2).tolist()
    d = (-s["direction"]).tolist()
    cols = np.stack([s["r"], s["g"], s["b"], s["a"]], 1).tolist()
    t = time.perf_counter()
    for i in range(len(xs)):
        paint.setColor4f(skia.Color4f(*cols[i]))
        canvas.save()
        canvas.translate(xs[i], ys[i])
        canvas.rotate(d[i])
        canvas.drawRect(skia.Rect.MakeLTRB(-half[i], -half[i] / 3, half[i], half[i] / 3), paint)
        canvas.restore()
    surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_F32_ColorType)
    return time.perf_counter() - t


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def covering(n, w, h, brush):
    spacing = np.sqrt(w * h / n)
    p = grid(w, h, spacing, jitter=1, seed=1)
    rng = np.random.default_rng(0)
    k = len(p.strokes)
    p.strokes["size"] = 2.2 * spacing
    p.strokes["direction"] = rng.uniform(0, 180, k)
    p.strokes["r"] = rng.random(k)
    p.strokes["shape"] = p.header.brush_index(brush)
    return p


def main():
    p = rect_painting(100_000, 1920, 1080)
    render(rect_painting(10, 64, 64), 64, 64)  # warm up imports
    t_ours = min(timed(lambda: render(p, 1920, 1080)) for _ in range(2))
    t_skia = min(timed(lambda: render(p, 1920, 1080, backend="skia")) for _ in range(2))
    t_bare = min(bare_skia(p, 1920, 1080) for _ in range(2))
    print(f"stamps: 100k rotated rects at 1920x1080: compiled backend {t_ours:.2f} s "
          f"({t_ours / 1e5 * 1e6:.1f} us/stroke), skia backend {t_skia:.2f} s; bare skia-python loop: {t_bare:.2f} s "
          f"({t_bare / 1e5 * 1e6:.1f} us/stroke); ratios {t_ours / t_bare:.2f}x and {t_skia / t_bare:.2f}x")
    t_numpy = timed(lambda: render(rect_painting(10_000, 1920, 1080), 1920, 1080, backend="numpy"))
    print(f"  numpy backend, 10k of them: {t_numpy:.2f} s ({t_numpy / 1e4 * 1e6:.0f} us/stroke)")
    big = rect_painting(1_000_000, 3840, 2160)
    print(f"stamps: 1M rotated rects at 3840x2160: {timed(lambda: render(big, 3840, 2160)):.2f} s")
    for brush in ("cone", "legacy", "curved"):
        q = covering(50_000, 1920, 1080, brush)
        render(q, 100, 60)  # warm up
        t = min(timed(lambda: render(q, 1920, 1080)) for _ in range(2))
        t8 = timed(lambda: render(q, 8000, 4500))
        print(f"{brush}: 50k strokes at 1920x1080: {t:.2f} s; at 8000x4500: {t8:.2f} s")
    encoding(render(p, 1920, 1080))
    whole_process()
    prints()
    if os.environ.get("BENCH_GIGAPIXEL"):
        gigapixel()


def encoding(pixels):
    """8-bit encoding of a 1080p render (un-premultiply, sRGB, round) and its PNG write, each beside its
    baseline in this run: the formula with a power a sample, and zlib level 6 (OpenImageIO's default)."""
    import tempfile

    from strokefmt.imaging.imageio import ImageWriter, _quantize, encode_pixels
    from strokefmt.imaging.srgb8 import encode_srgb8

    t_formula = min(timed(lambda: _quantize(encode_pixels(pixels, "linear", "uint8"), "uint8")) for _ in range(3))
    t_table = min(timed(lambda: encode_srgb8(pixels, 4, compiled=False)) for _ in range(3))
    t_compiled = min(timed(lambda: encode_srgb8(pixels, 4)) for _ in range(3))
    print(f"encoding 1920x1080 to 8-bit sRGB: compiled one pass {t_compiled:.3f} s; numpy table {t_table:.3f} s; "
          f"numpy formula {t_formula:.3f} s (the same bytes)")
    with tempfile.TemporaryDirectory() as d:
        for level in (3, 6, 9):
            path = os.path.join(d, f"l{level}.png")

            def write():
                with ImageWriter(path, pixels.shape[1], pixels.shape[0], png_level=level) as w:
                    w.write_rows(0, pixels)
            t = min(timed(write) for _ in range(2))
            print(f"  PNG level {level}: {t:.3f} s, {os.path.getsize(path) / 1e6:.2f} MB")


def process(*cmd):
    """Wall time and peak RSS (MB) of a command, as a whole process."""
    wrapper = ("import os, subprocess, sys, time; t = time.perf_counter(); p = subprocess.Popen(sys.argv[1:]); "
               "_, st, ru = os.wait4(p.pid, 0); "
               "print(time.perf_counter() - t, ru.ru_maxrss, os.waitstatus_to_exitcode(st), file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", wrapper, *map(str, cmd)], capture_output=True, text=True)
    dt, rss, status = out.stderr.split()[-3:]
    if status != "0":
        raise SystemExit(f"{cmd} failed: {out.stderr}")
    return float(dt), int(rss) / 1024


BARE_SKIA = """
import sys, numpy as np, skia, OpenImageIO as oiio
sys.path.insert(0, sys.argv[1])
from render import rect_painting
p = rect_painting(100_000, 1920, 1080)
s = p.strokes
surface = skia.Surface.MakeRaster(skia.ImageInfo.Make(1920, 1080, skia.kRGBA_8888_ColorType, skia.kPremul_AlphaType))
canvas, paint = surface.getCanvas(), skia.Paint(AntiAlias=True)
canvas.clear(skia.Color4f(1, 1, 1, 1))
xs, ys, half, d = s["x"].tolist(), s["y"].tolist(), (s["size"] / 2).tolist(), (-s["direction"]).tolist()
cols = np.stack([s["r"], s["g"], s["b"], s["a"]], 1).tolist()
for i in range(len(xs)):
    paint.setColor4f(skia.Color4f(*cols[i]))
    canvas.save(); canvas.translate(xs[i], ys[i]); canvas.rotate(d[i])
    canvas.drawRect(skia.Rect.MakeLTRB(-half[i], -half[i] / 3, half[i], half[i] / 3), paint)
    canvas.restore()
pixels = surface.makeImageSnapshot().toarray()
out = oiio.ImageOutput.create(sys.argv[2]); out.open(sys.argv[2], oiio.ImageSpec(1920, 1080, 4, "uint8"))
out.write_image(pixels); out.close()
"""


def whole_process():
    """strokes-render as a program: a small painting beside strokes-info --version and a bare numpy import (the
    floor), and 100k rects beside a bare skia-python program drawing them and writing its PNG with OpenImageIO."""
    with tempfile.TemporaryDirectory() as tmp:
        small, big = Path(tmp) / "small.strokes", Path(tmp) / "big.strokes"
        for path, n, w, h in ((small, 1000, 512, 512), (big, 100_000, 1920, 1080)):
            p = rect_painting(n, w, h)
            path.write_bytes(encode(p.header, p.strokes))
        process(BIN / "strokes-render", small, "-o", Path(tmp) / "s.png")  # bytecode written once
        best = lambda *cmd: min(process(*cmd)[0] for _ in range(5))  # noqa: E731
        t_small = best(BIN / "strokes-render", small, "-o", Path(tmp) / "s.png")
        t_info = best(BIN / "strokes-info", "--version")
        t_numpy = best(sys.executable, "-c", "import numpy")
        print(f"whole process: 1,000 strokes to a 512-pixel PNG {t_small:.3f} s; strokes-info --version "
              f"{t_info:.3f} s ({t_small / t_info:.1f}x); python -c 'import numpy' alone {t_numpy:.3f} s")
        t_ours = best(BIN / "strokes-render", big, "-o", Path(tmp) / "b.png")
        t_bare = min(process(sys.executable, "-c", BARE_SKIA, ROOT / "bench", Path(tmp) / "bare.png")[0]
                     for _ in range(3))
        print(f"whole process: 100k rects at 1920x1080 to PNG {t_ours:.2f} s; a bare skia-python program "
              f"drawing them to a PNG {t_bare:.2f} s ({t_ours / t_bare:.2f}x)")


def print_painting(tmp):
    """The default img2strokes painting of a 451 x 300 photo (scikit-image's cat): about 31k strokes."""
    from skimage import data, io, transform
    photo = Path(tmp) / "photo.png"
    io.imsave(photo, (transform.resize(data.chelsea(), (300, 451), anti_aliasing=True) * 255).astype(np.uint8))
    path = Path(tmp) / "print.strokes"
    subprocess.run([BIN / "img2strokes", photo, "-o", path], check=True)
    return path


def oiio_written(painting_path, out, width):
    """The baseline writer: the same render and 8-bit encoding, written band by band by OpenImageIO."""
    import OpenImageIO as oiio

    from strokefmt.format.painting import read_painting
    from strokefmt.imaging.srgb8 import encode_srgb8
    from strokefmt.render import output_size
    from strokefmt.render.compose import render_bands
    p = read_painting(str(painting_path))
    w, h = output_size(p.header, width=width)
    o = oiio.ImageOutput.create(str(out))
    o.open(str(out), oiio.ImageSpec(w, h, 4, "uint8"))
    render_bands(p, w, h, lambda y, rows: o.write_scanlines(y, y + len(rows), 0, encode_srgb8(rows, 4)),
                 band_rows=max(1, 4_000_000 // w))
    o.close()


def prints():
    """Print sizes from the 31k-stroke painting: whole process, peak memory, beside OpenImageIO writing the same
    render (the writer strokes-render used before)."""
    with tempfile.TemporaryDirectory() as tmp:
        src = print_painting(tmp)
        for width in (8000, 20000):
            for ext in ("tif", "png"):
                t, rss = process(BIN / "strokes-render", src, "-o", Path(tmp) / f"p.{ext}", "--width", width)
                size = os.path.getsize(Path(tmp) / f"p.{ext}") / 1e6
                t_base = timed(lambda: oiio_written(src, Path(tmp) / f"base.{ext}", width))
                base = os.path.getsize(Path(tmp) / f"base.{ext}") / 1e6
                print(f"print {width} px wide to {ext.upper()}: {t:.1f} s, peak {rss:.0f} MB, {size:.0f} MB; "
                      f"the same render written by OpenImageIO: {t_base:.1f} s, {base:.0f} MB")
            for f in Path(tmp).glob("*.*"):
                if f.suffix in (".tif", ".png"):
                    f.unlink()


def gigapixel():
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "p.strokes"
        p = rect_painting(200_000, 4000, 2500)
        src.write_bytes(encode(p.header, p.strokes))
        wrapper = ("import os, subprocess, sys; p = subprocess.Popen(sys.argv[1:]); _, st, ru = os.wait4(p.pid, 0); "
                   "print(ru.ru_maxrss, os.waitstatus_to_exitcode(st), file=sys.stderr)")
        t = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", wrapper, str(BIN / "strokes-render"), str(src), "-o",
                              str(Path(tmp) / "print.jpg"), "--width", "40000"], capture_output=True, text=True)
        dt = time.perf_counter() - t
        rss, status = out.stderr.split()[-2:]
        print(f"gigapixel: 40000x25000 JPEG from 200k strokes: {dt:.0f} s, peak RSS {int(rss) / 1024:.0f} MB "
              f"(exit {status}; the image itself is {40000 * 25000 * 4 / 1e9:.0f} GB as 8-bit RGBA)")


if __name__ == "__main__":
    main()
