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
        render(q, 100, 60)  # compiled kernels come from numba's cache after the first run
        t = min(timed(lambda: render(q, 1920, 1080)) for _ in range(2))
        t8 = timed(lambda: render(q, 8000, 4500))
        print(f"{brush}: 50k strokes at 1920x1080: {t:.2f} s; at 8000x4500: {t8:.2f} s")
    encoding(render(p, 1920, 1080))
    if os.environ.get("BENCH_GIGAPIXEL"):
        gigapixel()


def encoding(pixels):
    """8-bit encoding of a 1080p render (un-premultiply, sRGB, round) and its PNG write, each beside its
    baseline in this run: the formula with a power a sample, and zlib level 6 (OpenImageIO's default)."""
    import tempfile

    from strokefmt.imaging.imageio import ImageWriter, _quantize, encode_pixels
    from strokefmt.imaging.srgb8 import encode_srgb8

    t_formula = min(timed(lambda: _quantize(encode_pixels(pixels, "linear", "uint8"), "uint8")) for _ in range(3))
    t_table = min(timed(lambda: encode_srgb8(pixels, 4)) for _ in range(3))
    print(f"encoding 1920x1080 to 8-bit sRGB: table {t_table:.3f} s, formula {t_formula:.3f} s (same bytes)")
    with tempfile.TemporaryDirectory() as d:
        for level in (3, 6, 9):
            path = os.path.join(d, f"l{level}.png")

            def write():
                with ImageWriter(path, pixels.shape[1], pixels.shape[0], png_level=level) as w:
                    w.write_rows(0, pixels)
            t = min(timed(write) for _ in range(2))
            print(f"  PNG level {level}: {t:.3f} s, {os.path.getsize(path) / 1e6:.2f} MB")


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
