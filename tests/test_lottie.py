"""strokes-export --to lottie (strokefmt/interop/lottie.py), played by lottie-web (the npm registry's, installed by
`make test`) in headless Chromium: its last frame is strokes-render's image, its first frames the painting's
first strokes."""

import json
import os
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting
from test_paths import path_painting

from strokefmt.format.stream import encode
from strokefmt.imaging.imageio import read_image
from strokefmt_tools.exporter import main as export_main
from strokefmt_tools.render import main as render_main

BROWSER = os.environ.get("STROKEFMT_BROWSER", "/usr/bin/chromium")
LOTTIE = os.environ.get("STROKEFMT_LOTTIE_WEB", str(Path(__file__).resolve().parents[1] / "out" / "npm" /
                                                     "node_modules" / "lottie-web" / "build" / "player" /
                                                     "lottie_canvas.min.js"))


def painting():
    """Rects, ellipses, circles, lines and path strokes, opaque and translucent, on a 160 x 120 canvas."""
    p = path_painting(n_paths=8, points=5, seed=2, width=160, height=120, plain=120)
    p.strokes["size"] = np.maximum(p.strokes["size"], 4)
    p.strokes["shape"][p.strokes["vertex"] == 0] = np.arange((p.strokes["vertex"] == 0).sum()) % 4
    return p


def export(tmp_path, p, *args) -> dict:
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(export_main, [str(src), "--to", "lottie", "-o", str(tmp_path / "a.json"), *args])
    assert result.exit_code == 0, result.stderr
    return json.loads((tmp_path / "a.json").read_text())


def play(doc: dict, frame: int) -> np.ndarray:
    """lottie-web's canvas renderer at ``frame``: RGB in 0..1 (h, w, 3)."""
    from playwright.sync_api import sync_playwright

    w, h = doc["w"], doc["h"]
    page_html = (f"<html><body style='margin:0'><div id='box' style='width:{w}px;height:{h}px'></div>"
                 f"<script>{Path(LOTTIE).read_text()}</script><script>"
                 f"const anim = lottie.loadAnimation({{container: document.getElementById('box'), renderer: 'canvas',"
                 f" loop: false, autoplay: false, animationData: {json.dumps(doc)},"
                 f" rendererSettings: {{clearCanvas: true, dpr: 1}}}});"
                 f"anim.addEventListener('DOMLoaded', () => {{ anim.goToAndStop({frame}, true);"
                 f" window.done = true; }});</script></body></html>")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
        try:
            page = browser.new_page(viewport={"width": w, "height": h}, device_scale_factor=1)
            page.set_content(page_html)
            page.wait_for_function("window.done === true")
            data = page.evaluate("() => { const c = document.querySelector('canvas');"
                                 " return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data); }")
        finally:
            browser.close()
    return np.array(data, np.float64).reshape(h, w, 4)[..., :3] / 255.0


def test_lottie_webs_last_frame_is_strokes_renders_image(tmp_path):
    p = painting()
    doc = export(tmp_path, p, "--seconds", "2", "--fps", "10", "--hold", "0.5")
    assert (doc["w"], doc["h"], doc["fr"], doc["op"]) == (160, 120, 10, 25)
    assert doc["layers"][-1]["nm"] == "background" and len(doc["layers"]) == 21  # 20 frames of strokes
    src = tmp_path / "p.strokes"
    result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "r.png"), "--blend", "srgb"])
    assert result.exit_code == 0, result.stderr
    ours = read_image(str(tmp_path / "r.png"))[..., :3]
    last = play(doc, doc["op"] - 1)
    diff = np.abs(last - ours).max(axis=2)
    # measured: the anti-aliased rims and the path strokes' even width (their records' widths vary)
    assert diff.mean() < 0.03 and (diff > 0.25).mean() < 0.03


def test_the_first_frames_show_the_first_strokes_only(tmp_path):
    p = make_painting(40, seed=3, width=120, height=90)
    p.strokes["shape"] = 2  # rects
    p.strokes["a"] = 1.0
    doc = export(tmp_path, p, "--seconds", "4", "--fps", "10")
    first = play(doc, 0)
    wash = np.array(p.header.background[:3])
    # frame 0 holds the first stroke of the 40 alone (one stroke a frame): most of the canvas is the wash
    assert (np.abs(first - wash).max(axis=2) < 0.02).mean() > 0.5
    assert (np.abs(play(doc, doc["op"] - 1) - wash).max(axis=2) < 0.02).mean() < (
        np.abs(first - wash).max(axis=2) < 0.02).mean()


def test_lottie_refuses_what_it_cannot_hold(tmp_path):
    p = make_painting(5)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(export_main, [str(src), "--to", "lottie", "-o", str(tmp_path / "a.json"),
                                              "--fps", "500"])
    assert result.exit_code == 2 and "--fps" in result.stderr and not (tmp_path / "a.json").exists()


@pytest.fixture(autouse=True, scope="module")
def _lottie_web_is_there():
    assert Path(LOTTIE).exists(), f"lottie-web is missing at {LOTTIE}: make test installs it (npm install lottie-web)"


def test_a_frame_sequence_is_one_animation_of_its_strokes_moving(tmp_path):
    """strokes-lerp's frames exported as one Lottie: every stroke one group held at each frame's place, turn,
    size and colour; lottie-web's frame k is strokes-render's image of frame k."""
    from strokefmt_tools.lerp import main as lerp

    a = make_painting(30, seed=1, width=120, height=90)
    b = make_painting(30, seed=2, width=120, height=90)
    for p in (a, b):
        p.strokes["shape"] = np.arange(30) % 3  # circles, ellipses, rects
        p.strokes["size"] = np.maximum(p.strokes["size"], 6)
    for name, p in (("a", a), ("b", b)):
        (tmp_path / f"{name}.strokes").write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(lerp, [str(tmp_path / "a.strokes"), str(tmp_path / "b.strokes"), "--frames", "3",
                                       "-o", str(tmp_path / "f-%02d.strokes")])
    assert result.exit_code == 0, result.stderr
    result = CliRunner().invoke(export_main, [str(tmp_path / "f-%02d.strokes"), "--to", "lottie", "-o",
                                              str(tmp_path / "m.json"), "--fps", "5"])
    assert result.exit_code == 0, result.stderr
    doc = json.loads((tmp_path / "m.json").read_text())
    assert (doc["op"], doc["fr"], len(doc["layers"])) == (3, 5, 2)
    assert len(doc["layers"][0]["shapes"]) == 30  # one group a stroke, not one a stroke a frame
    for k in (0, 2):
        result = CliRunner().invoke(render_main, [str(tmp_path / f"f-{k:02d}.strokes"), "-o", str(tmp_path / "r.png"),
                                                  "--blend", "srgb"])
        assert result.exit_code == 0, result.stderr
        diff = np.abs(play(doc, k) - read_image(str(tmp_path / "r.png"))[..., :3]).max(axis=2)
        assert diff.mean() < 0.03 and (diff > 0.25).mean() < 0.03
    frames = [play(doc, k) for k in (0, 2)]
    assert np.abs(frames[0] - frames[1]).mean() > 0.02  # and the strokes did move
