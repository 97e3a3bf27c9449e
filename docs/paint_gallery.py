"""Make docs/gallery/paint-page.png and paint-4x.png and docs/PAINT.md: a painting made in strokes-paint's
page (headless Chromium, driven through Playwright by drags like a person's: fast sweeps for the rough layer,
slow ones over the face for detail), and the same file re-rendered at four times the size.

    python docs/paint_gallery.py
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from skimage import data, transform

HERE = Path(__file__).resolve().parent
BIN = Path(sys.executable).parent


def main():
    from playwright.sync_api import sync_playwright

    from strokefmt.format.stream import encode
    from strokefmt.methods.haeberli.interactive import Session
    from strokefmt.methods.haeberli.server import PaintServer
    photo = transform.resize(data.astronaut() / 255, (256, 256), anti_aliasing=True)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "page.strokes"
        app = PaintServer(Session(photo, seed=7), lambda p, e: out.write_bytes(encode(p.header, p.strokes)))
        app.start()
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=["--no-sandbox"])
            page = browser.new_page(viewport={"width": 800, "height": 700})
            page.goto(f"http://127.0.0.1:{app.port}/")
            page.wait_for_function("document.getElementById('status').textContent === 'ready'")
            box = page.locator("#canvas").bounding_box()
            k = box["width"] / 256
            rng = np.random.default_rng(1)
            for y in range(8, 256, 12):  # the rough layer: fast horizontal sweeps
                page.mouse.move(box["x"] + 2 * k, box["y"] + y * k)
                page.mouse.down()
                page.mouse.move(box["x"] + 254 * k, box["y"] + (y + rng.uniform(-6, 6)) * k, steps=12)
                page.mouse.up()
            for _ in range(40):  # detail: slow short strokes over the face and the flag
                x, y = rng.uniform(70, 150), rng.uniform(20, 110)
                page.mouse.move(box["x"] + x * k, box["y"] + y * k)
                page.mouse.down()
                for s in range(6):
                    page.mouse.move(box["x"] + (x + 1.5 * s) * k, box["y"] + (y + s) * k)
                    page.wait_for_timeout(25)
                page.mouse.up()
            page.locator("#save").click()
            page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
            page.wait_for_timeout(300)
            page.locator("#canvas").screenshot(path=str(HERE / "gallery" / "paint-page.png"))
            browser.close()
        app.close()
        subprocess.run([str(BIN / "strokes-render"), str(out), "-o", str(HERE / "gallery" / "paint-4x.png"),
                        "--scale", "4"], check=True)
        count = len(__import__("strokefmt").decode(out.read_bytes())[1])
    (HERE / "PAINT.md").write_text(f"""# strokes-paint: painting with the cursor

Haeberli's own technique ("A Simple Painting Technique", Figure 1): `strokes-paint photo.jpg -o
painting.strokes --open` serves a page on 127.0.0.1; the pointer samples the photo under it and scatters
strokes of that colour around it, big when it moves fast and small when it moves slowly, turned along its
motion.  Made by `python docs/paint_gallery.py`: a scripted session in headless Chromium (fast sweeps for the
rough layer, then slow short drags over the face), {count} strokes, saved from the page.

The page, as the browser shows it after the last stroke (the renderer's pixels: the page draws a preview while
the pointer moves, and strokes-render's image of the painting once it is lifted, so what is saved is what was
shown):

![the page](gallery/paint-page.png)

The saved file re-rendered at four times the size (`strokes-render painting.strokes -o big.png --scale 4`):

![at 4x](gallery/paint-4x.png)
""")


if __name__ == "__main__":
    main()
