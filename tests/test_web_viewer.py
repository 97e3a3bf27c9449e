"""strokes-render -o painting.html: the page holds the painting and the JavaScript viewer (strokefmt/web), and
headless Chromium (the one `make test` installs) draws it as strokes-render does, blended on sRGB values (a plain
canvas, ?blend=srgb) and in linear light (the default, on a float16 canvas), at the painting's size and zoomed in
on a region."""

import os
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting, with_mark_brushes
from test_paths import path_painting

from strokefmt import encode
from strokefmt.imaging.imageio import load_image
from strokefmt_tools.render import main as render_main

BROWSER = os.environ.get("STROKEFMT_BROWSER", "/usr/bin/chromium")


def stamps():
    p = make_painting(400, seed=6, width=256, height=192, extra=("thinness",))
    p.strokes["size"] = np.maximum(p.strokes["size"], 6)
    p.strokes["shape"] = np.arange(400) % 7  # circle, ellipse, rect, line, points, polygon, curve
    p.strokes["direction"][::5] = 90 * (np.arange(80) % 4)  # a fifth square to the axes (a row's span in one axis)
    return p


def paths():
    # their widths and alphas vary along them (each point's random; the page laid a path on at its mean alpha
    # until it drew each piece at its own, 9-13 levels off then)
    return path_painting(n_paths=40, points=6, seed=3, width=256, height=192, plain=40)


def tapering_paths():
    # opaque, one colour each, their width growing or shrinking severalfold from point to point (a pen's
    # pressure): the outline tapers between the points as the renderer's does
    p = path_painting(n_paths=24, points=5, seed=9, width=256, height=192, plain=0)
    taper = np.array([3.0, 8.0, 16.0, 26.0, 12.0])
    p.strokes["size"] = np.concatenate([taper if k % 2 else taper[::-1] for k in range(24)]) * 0.8
    p.strokes["a"] = 1
    return p


def partition():
    p = make_painting(300, seed=7, width=256, height=192, extra=("layer",))
    p.strokes["layer"] = np.where(np.arange(300) < 200, 0, 1)  # a partition, then stamps over it
    p.strokes["shape"] = np.where(np.arange(300) < 200, 7, 1)  # cone, then ellipses
    p.strokes["a"][:200] = 1
    return p


def textures(folder, colour=False):
    """Stamps of texture brushes: the built-in bristle and a random mark read as Image Painter reads its brushes
    (grey-tint); with ``colour``, the random RGBA mark itself (its colour tinting the stroke's)."""
    from strokefmt.format.schema import Brush
    p = make_painting(150, seed=8, width=256, height=192, extra=("thinness",))
    bristle, mark = with_mark_brushes(p, folder, np.random.default_rng(4))
    p.header.brushes.append(Brush("texture:mark-grey", {"path": "mark.png", "ink": "grey-tint"}))
    p.strokes["shape"] = np.array([mark] if colour else [bristle, len(p.header.brushes) - 1])[np.arange(150) % (2 - colour)]
    p.strokes["size"] = p.strokes["size"] * 1.5 + 8
    return p


PAINTINGS = {"stamps": stamps, "path strokes": paths, "tapering paths": tapering_paths,
             "a partition under stamps": partition,
             "texture brushes": textures, "a colour texture brush": lambda folder: textures(folder, colour=True)}


def view_in_browser(page_path: Path, width: int, zoom: float = 1.0, at=(0.0, 0.0), query: str = "") -> np.ndarray:
    """The viewer's canvas, ``width`` pixels wide, zoomed ``zoom`` times with the canvas point ``at`` at its
    top left (``query``: more of the page's parameters, ``&blend=srgb``): RGB in 0..1."""
    from playwright.sync_api import sync_playwright
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
        try:
            page = browser.new_page(viewport={"width": width, "height": width}, device_scale_factor=1)
            errors = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(page_path.resolve().as_uri() + f"?width={width}{query}")
            page.wait_for_function("window.done === true")
            assert errors == []
            data = page.evaluate(f"""() => {{
                const v = window.viewer, fit = v.view.scale;
                Object.assign(v.view, {{x: {at[0]}, y: {at[1]}, scale: fit * {zoom}}});
                v.redraw();
                const c = document.getElementById('canvas');
                return [c.width, c.height, Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data)];
            }}""")
        finally:
            browser.close()
    w, h, pixels = data
    return np.array(pixels, np.float64).reshape(h, w, 4)[..., :3] / 255


def render(src, out, *args):
    result = CliRunner().invoke(render_main, [str(src), "-o", str(out), *map(str, args)])
    assert result.exit_code == 0, result.stderr
    return load_image(str(out), 10**7)[..., :3].astype(np.float64)


@pytest.mark.parametrize("blend", ["srgb", "linear"])
@pytest.mark.parametrize("name", PAINTINGS)
def test_the_page_draws_the_painting_as_strokes_render_does_at_three_zooms(tmp_path, name, blend):
    p = PAINTINGS[name](tmp_path) if "texture" in name else PAINTINGS[name]()
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "p.html")])
    assert result.exit_code == 0, result.stderr
    rmse = []
    for zoom, at in ((1, (0, 0)), (2, (64, 48)), (4, (100, 80))):
        shown = view_in_browser(tmp_path / "p.html", 512, zoom, at, "&blend=srgb" if blend == "srgb" else "")
        w = 256 / zoom  # 512 px show 256 / zoom canvas units at 2 px a unit times zoom
        expected = render(src, tmp_path / f"z{zoom}.png", "--width", 512 * zoom, "--region", f"{at[0]},{at[1]},{w},{w * 0.75}",
                          *(["--blend", "srgb"] if blend == "srgb" else []))
        assert shown.shape == expected.shape == (384, 512, 3)
        rmse.append(np.sqrt(((shown - expected) ** 2).mean()) * 255)
    print("RMSE", name, blend, rmse)
    assert max(rmse) < LIMITS[name], rmse


#: RMSE in 8-bit levels, measured at the three zooms on sRGB values (in linear light on the page's float16
#: canvas they are as close or closer: the texture brushes 0.4, random-alpha paths 2.9, 3.2, 2.9): stamps 0.04,
#: 0.00, 0.00, in linear light 0.14, 0.16, 0.21 (raster.js draws them with strokes-render's own coverage; 2.4, 2.1,
#: 1.5 while the canvas drew them, its anti-aliasing against ours; 19-21 levels when the page blended on sRGB
#: values whatever it was asked); a cone partition under ellipses 0.53, 0.10, 0.16 (1.2, 0.9, 0.6 with the
#: ellipses on the canvas); opaque paths
#: tapering severalfold from point to point 2.3, 2.8, 2.8 (12.8, 16.9, 19.6 when the page drew each piece as a
#: line of its middle's width); path strokes 2 to 9 px wide whose width and alpha change at every point 3.2, 3.7,
#: 3.5 (6.5, 7.5, 8.0 with those lines; 3.7, 4.6, 5.9 with the pieces drawn widest last, not last to first: the
#: kernel gives a pixel covered whole by several pieces the first one's paint, so where width and alpha change
#: a lot from point to point its alpha steps in crescents at the joints, which the page now draws too); the
#: bristle and a grey-tint mark 0.82, 0.82, 0.78, and a mark of random colour and alpha texel by texel 0.95,
#: 0.95, 0.93 (9.7 levels when the page clamped the brush image at its edge where strokes-render fades it, 5.1
#: while strokes-render filtered a brush's colour straight where the canvas filters it premultiplied)
LIMITS = {"stamps": 0.5, "path strokes": 4.5, "tapering paths": 3.5, "a partition under stamps": 1.0,
          "texture brushes": 1.5, "a colour texture brush": 1.5}


def test_the_page_blends_as_the_painting_asks(tmp_path):
    # a painting made for sRGB blending (strokes-relax's, an import's) says so in its meta; opened as it is, the
    # page blends so, as strokes-render does, and ?blend=linear overrides it (the two differ by some 20 levels)
    p = stamps()
    p.header.meta["blend"] = "srgb"
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    assert CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "p.html")]).exit_code == 0
    rmse = lambda a, b: np.sqrt(((a - b) ** 2).mean()) * 255  # noqa: E731
    as_asked = render(src, tmp_path / "srgb.png", "--width", 512)
    linear = render(src, tmp_path / "linear.png", "--width", 512, "--blend", "linear")
    assert rmse(as_asked, linear) > 10
    assert rmse(view_in_browser(tmp_path / "p.html", 512), as_asked) < 3.0
    assert rmse(view_in_browser(tmp_path / "p.html", 512, query="&blend=linear"), linear) < 3.0
    # strokes-render -o page.html --blend says how the page blends it, unless ?blend= says otherwise
    assert CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "q.html"), "--blend", "linear"]).exit_code == 0
    assert rmse(view_in_browser(tmp_path / "q.html", 512), linear) < 3.0
    assert rmse(view_in_browser(tmp_path / "q.html", 512, query="&blend=srgb"), as_asked) < 3.0


#: An older browser, as an init script: no Uint8Array.fromBase64, and no canvas of float16 values.
OLDER_BROWSER = """
delete Uint8Array.fromBase64;
for (const kind of [HTMLCanvasElement, OffscreenCanvas]) {
  const own = kind.prototype.getContext;
  kind.prototype.getContext = function (type, options) {
    const { colorType, ...rest } = options ?? {};
    return own.call(this, type, rest);
  };
}
"""


def test_an_older_browser_reads_the_page_and_blends_on_srgb_values(tmp_path):
    # without the engine's base64 decoder the page decodes with atob; without a float16 canvas it blends on sRGB
    # values, and says so (in linear light it would be 19 levels from strokes-render --blend srgb)
    from playwright.sync_api import sync_playwright
    p = stamps()
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    assert CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "p.html")]).exit_code == 0
    expected = render(src, tmp_path / "srgb.png", "--width", 512, "--blend", "srgb")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
        try:
            page = browser.new_page(viewport={"width": 512, "height": 512})
            page.add_init_script(OLDER_BROWSER)
            page.goto((tmp_path / "p.html").resolve().as_uri() + "?width=512")
            page.wait_for_function("window.done === true")
            info, width, height, pixels = page.evaluate("""() => {
                const c = document.getElementById('canvas');
                return [document.getElementById('info').textContent, c.width, c.height,
                        Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data)];
            }""")
        finally:
            browser.close()
    assert "400 records" in info and info.endswith("blended on sRGB values")
    shown = np.array(pixels, np.float64).reshape(height, width, 4)[..., :3] / 255
    assert np.sqrt(((shown - expected) ** 2).mean()) * 255 < 3.0


def test_a_painting_whose_height_rounds_is_drawn_as_strokes_render_maps_it(tmp_path):
    # 250 x 141 units drawn 512 px wide: 288.77 rows rounded to 289, so a unit down is 289 / 141 px, a little more
    # than across (512 / 250); the page maps it so, as strokes-render does (0.00 levels; 3.0 with one scale for
    # both, the stamps near the bottom a third of a pixel high)
    p = make_painting(300, seed=11, width=250, height=141, extra=("thinness",))
    p.strokes["shape"] = np.arange(300) % 4
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    assert CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "p.html")]).exit_code == 0
    shown = view_in_browser(tmp_path / "p.html", 512, query="&blend=srgb")
    expected = render(src, tmp_path / "p.png", "--width", 512, "--blend", "srgb")
    assert shown.shape == expected.shape == (289, 512, 3)
    assert np.sqrt(((shown - expected) ** 2).mean()) * 255 < 0.2


def test_the_bundle_refuses_an_export_it_cannot_read(monkeypatch):
    # the page's bundle gathers each module's exports by pattern: one it does not know (a destructured const)
    # would reach its importers as undefined, so it is refused, naming the module (seen: RASTER, undefined in
    # render.js, drew every stamp on the canvas)
    import strokefmt.web
    from strokefmt.render.html import bundle
    own = strokefmt.web.sources()
    assert "__modules[\"./target.js\"]" in bundle()
    odd = own["target.js"] + "export const [A, B] = [0, 1];\n"
    monkeypatch.setattr(strokefmt.web, "sources", lambda: {**own, "target.js": odd})
    with pytest.raises(ValueError, match=r"strokefmt/web/src/target.js: an export the page's bundle does not read"):
        bundle()


def test_the_page_holds_the_painting_and_tells_its_size(tmp_path):
    p = stamps()
    src = tmp_path / "p.strokes"
    data = encode(p.header, p.strokes)
    src.write_bytes(data)
    assert CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "p.html"), "--width", "300"]).exit_code == 0
    page = (tmp_path / "p.html").read_text()
    import base64
    import re
    held = re.search(r'id="painting" data-width="(\d+)">\n(.*?)\n</script>', page, re.S)
    assert held.group(1) == "300" and base64.b64decode(held.group(2)) == data
    assert "</script" not in page.split("<script type=\"module\">")[1].rsplit("</script>", 1)[0]
    result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "q.html"), "--medium", "oil"])
    assert result.exit_code == 2 and "the web page draws the painting flat" in result.stderr
    for option in (["--brush", "cone"], ["--background", "black"]):
        result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "q.html"), *option])
        assert result.exit_code == 2 and "leave out --brush and --background" in result.stderr, option
        assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "q.html").exists()


def test_a_painting_fetched_with_src_is_drawn_while_it_arrives(tmp_path):
    # 100,000 strokes (3.6 MB) sent 64 kB at a time, 10 ms apart: the first strokes are on the canvas as soon as
    # the writer's first chunk of records (1 MiB) is here, and the finished page is the embedded one, pixel for pixel
    import threading
    import time
    from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

    from playwright.sync_api import sync_playwright
    p = make_painting(100_000, seed=8, width=256, height=192)
    data = encode(p.header, p.strokes)
    (tmp_path / "p.strokes").write_bytes(data)
    assert CliRunner().invoke(render_main, [str(tmp_path / "p.strokes"), "-o", str(tmp_path / "p.html")]).exit_code == 0
    page = (tmp_path / "p.html").read_bytes()

    class Slow(BaseHTTPRequestHandler):
        def do_GET(self):
            body = page if self.path.startswith("/p.html") else data
            self.send_response(200)
            self.send_header("Content-Type", "text/html" if body is page else "application/octet-stream")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            for at in range(0, len(body), 65536):
                self.wfile.write(body[at:at + 65536])
                self.wfile.flush()
                if body is data:
                    time.sleep(0.03)  # 3.4 MB in about 1.6 s

        def log_message(self, *args):
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), Slow)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
            page_view = browser.new_page(viewport={"width": 512, "height": 512})
            grab = ("() => Array.from(document.getElementById('canvas').getContext('2d')"
                    ".getImageData(0, 0, 512, 384).data)")
            page_view.goto(f"{base}/p.html?width=512&src=/p.strokes")
            page_view.wait_for_function("window.done === true", timeout=60_000)
            first_bytes = page_view.evaluate("window.firstDrawnBytes")
            streamed = page_view.evaluate(grab)
            page_view.goto(f"{base}/p.html?width=512")
            page_view.wait_for_function("window.done === true", timeout=60_000)
            embedded = page_view.evaluate(grab)
            browser.close()
    finally:
        server.shutdown()
    # drawn from the first chunk, four of the server's 64 KiB later at most (a loaded machine draws 30,000
    # strokes in under 0.12 s), long before the file has arrived
    assert first_bytes <= 2**20 + 4 * 65536 and first_bytes < len(data) / 2, (first_bytes, len(data))
    assert streamed == embedded


def folder_painting(folder):
    """Stamps of brushes in ``folder``, one of each way an image is read: a colour mark (RGBA), a scan (grey,
    dark paint on white, auto), a grey image with alpha, a light mask turned a quarter, and the mark read
    grey-tint."""
    from skimage import io

    from strokefmt.format.schema import Brush
    rng = np.random.default_rng(9)
    p = make_painting(120, seed=10, width=256, height=192, extra=("thinness",))
    with_mark_brushes(p, folder, rng)
    yy, xx = np.mgrid[0:24, 0:64]
    scan = np.clip(255 - 200 * np.exp(-((yy - 12) / 8.0) ** 2) * (0.6 + 0.4 * rng.random((24, 64))), 0, 255)
    io.imsave(folder / "scan.png", scan.astype(np.uint8), check_contrast=False)
    io.imsave(folder / "la.png", np.dstack([np.full((20, 50), 90), rng.integers(0, 256, (20, 50))]).astype(np.uint8),
              check_contrast=False)
    io.imsave(folder / "mask.png", (255 * (xx[:16, :40] < 30) * (0.5 + 0.5 * rng.random((16, 40)))).astype(np.uint8),
              check_contrast=False)
    p.header.brushes = p.header.brushes[:-2] + [
        Brush("texture:mark", {"path": "mark.png"}), Brush("texture:scan", {"path": "scan.png"}),
        Brush("texture:la", {"path": "la.png"}), Brush("texture:mask", {"path": "mask.png", "ink": "light", "turn": 90}),
        Brush("texture:mark-grey", {"path": "mark.png", "ink": "grey-tint"})]
    first = len(p.header.brushes) - 5
    p.strokes["shape"] = first + np.arange(120) % 5
    p.strokes["size"] = p.strokes["size"] * 1.5 + 8
    return p


def test_a_painting_fetched_with_src_takes_its_brushes_from_a_folder_url(tmp_path):
    """?src=painting&brushes=folder/: each texture brush read from the folder as strokes-render reads it (its
    ink and turn), the painting drawn as strokes-render draws it (in linear light, the tints made linear)."""
    import functools
    import threading
    from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer

    from playwright.sync_api import sync_playwright
    brushes = tmp_path / "brushes"
    brushes.mkdir()
    p = folder_painting(brushes)
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    assert CliRunner().invoke(render_main, [str(tmp_path / "p.strokes"), "-o", str(tmp_path / "v.html"),
                                            "--brushes", brushes]).exit_code == 0
    expected = render(tmp_path / "p.strokes", tmp_path / "e.png", "--width", 512, "--brushes", brushes)
    quiet = type("Quiet", (SimpleHTTPRequestHandler,), {"log_message": lambda self, *args: None})
    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(quiet, directory=str(tmp_path)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
            view = browser.new_page(viewport={"width": 512, "height": 512})
            errors = []
            view.on("pageerror", lambda e: errors.append(str(e)))
            view.goto(f"http://127.0.0.1:{server.server_address[1]}/v.html?width=512&src=p.strokes&brushes=brushes/")
            view.wait_for_function("window.done === true", timeout=60_000)
            pixels = view.evaluate("() => Array.from(document.getElementById('canvas').getContext('2d')"
                                   ".getImageData(0, 0, 512, 384).data)")
            browser.close()
    finally:
        server.shutdown()
    assert errors == []
    shown = np.array(pixels, np.float64).reshape(384, 512, 4)[..., :3] / 255
    rmse = np.sqrt(((shown - expected) ** 2).mean()) * 255
    # measured 0.35 in linear light, 0.80 on sRGB values (each brush alone 0.38-0.50; the colour mark 5.4 and its
    # grey-tint reading 11 while strokes-render took a brush file's colour premultiplied by its alpha, as the
    # image reader hands it over; 25.9 when the page blended on sRGB values where strokes-render blends in linear light)
    assert rmse < 1.5, rmse
