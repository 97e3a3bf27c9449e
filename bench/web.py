"""The painting on the web (issue 38): strokes-render -o painting.html opened in headless Chromium, beside
strokes-render's own PNG of the same painting in the same run.

Haeberli paintings of about 100,000 and 169,000 strokes (img2strokes --count 59000 and --count 100000 on
skimage's astronaut, drawn 1920 x 1920), of 105,000 on its coffee cut to 16:9 (drawn 1920 x 1082), and
Hertzmann's paths (opaque, and the expressionist style's translucent ones): the page's size, the time from
opening it to the first drawing (decode, columns, draw at 1920 px), a redraw at 8x zoom of the visible region,
and the RMSE (8-bit levels) against strokes-render blended the same way: on sRGB values (?blend=srgb, a plain
canvas) and in linear light (the page's default for a painting with no meta blend, on a float16 canvas encoded
to sRGB once drawn).

    python bench/web.py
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
BROWSER = os.environ.get("STROKEFMT_BROWSER", "/usr/bin/chromium")
WIDTH = 1920


def in_browser(page_path: Path, query: str = ""):
    """(seconds to the first drawing, its draw ms, 8x redraw ms, pixels) of the page at WIDTH px."""
    from playwright.sync_api import sync_playwright
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": WIDTH, "height": WIDTH}, device_scale_factor=1)
        start = time.perf_counter()
        page.goto(page_path.resolve().as_uri() + f"?width={WIDTH}{query}")
        page.wait_for_function("window.done === true", timeout=120_000)
        first = time.perf_counter() - start
        out = page.evaluate("""() => {
            const c = document.getElementById('canvas');
            const drawn = Number(c.dataset.drawnMs);
            const pixels = Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
            const v = window.viewer, fit = v.view.scale;
            Object.assign(v.view, {x: v.painting.header.width * 0.4, y: v.painting.header.height * 0.3, scale: fit * 8});
            v.redraw();
            return [c.width, c.height, drawn, Number(c.dataset.drawnMs), pixels];
        }""")
        browser.close()
    w, h, drawn, zoomed, pixels = out
    return first, drawn, zoomed, np.array(pixels, np.float64).reshape(h, w, 4)[..., :3]


def main() -> None:
    import skimage.data
    import skimage.io

    from strokefmt.imaging.imageio import load_image
    print(f"strokes-render -o painting.html in headless Chromium at {WIDTH} px, beside strokes-render's PNG.\n")
    print("| painting | strokes (records) | blend | page MB | open to drawn s | draw ms | 8x redraw ms "
          "| strokes-render PNG s | RMSE (levels) |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        photo, wide = tmp / "astronaut.png", tmp / "coffee-16x9.png"
        skimage.io.imsave(photo, skimage.data.astronaut(), check_contrast=False)
        skimage.io.imsave(wide, skimage.data.coffee()[31:369], check_contrast=False)  # 600 x 338: 1920 x 1082 shown
        paintings = (("haeberli", [photo, "--count", "59000"]), ("haeberli", [photo, "--count", "100000"]),
                     ("haeberli 16:9", [wide, "--count", "59000"]), ("hertzmann", [photo, "--method", "hertzmann"]),
                     ("hertzmann expressionist", [photo, "--method", "hertzmann", "--style", "expressionist"]))
        for k, (label, options) in enumerate(paintings):
            src = tmp / f"painting-{k}.strokes"
            subprocess.run([BIN / "img2strokes", "-o", src, *options], check=True)
            info = subprocess.run([BIN / "strokes-info", src], capture_output=True, text=True).stdout.split("\n")[0]
            page = src.with_suffix(".html")
            subprocess.run([BIN / "strokes-render", src, "-o", page], check=True)
            for blend in ("srgb", "linear"):
                start = time.perf_counter()
                subprocess.run([BIN / "strokes-render", src, "-o", tmp / "ref.png", "--width", str(WIDTH), "--blend",
                                blend], check=True)
                png_s = time.perf_counter() - start
                first, drawn, zoomed, shown = in_browser(page, f"&blend={blend}")
                ref = np.round(load_image(str(tmp / "ref.png"), 10**8)[..., :3] * 255)
                rmse = float(np.sqrt(((shown - ref) ** 2).mean()))
                count = info.split(" binary, ")[1].split(" (")[0].split(")")[0]
                print(f"| {label} | {count} | {blend} | {page.stat().st_size / 1e6:.1f} | {first:.2f} | {drawn:.0f} | "
                      f"{zoomed:.0f} | {png_s:.2f} | {rmse:.2f} |", flush=True)


if __name__ == "__main__":
    main()
