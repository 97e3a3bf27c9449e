"""strokes-paint: Haeberli's interactive technique in the browser, tested in headless Chromium (Debian's,
installed by `make test`; driven by Playwright), and its session and server without one."""

import http.client
import json
import os

import numpy as np
import pytest
from click.testing import CliRunner
from skimage import data, transform

from strokefmt import decode
from strokefmt.methods.haeberli.interactive import Session
from strokefmt.methods.haeberli.server import PaintServer
from strokefmt_tools.paint import main

BROWSER = os.environ.get("STROKEFMT_BROWSER", "/usr/bin/chromium")


@pytest.fixture(scope="module")
def photo():
    return transform.resize(data.astronaut() / 255, (240, 240), anti_aliasing=True)


def drag(x0, y0, x1, y1, seconds, steps=20, t0=0.0):
    events = [{"type": "down", "x": x0, "y": y0, "t": t0, "button": 0}]
    for k in range(1, steps + 1):
        u = k / steps
        events.append({"type": "move", "x": x0 + u * (x1 - x0), "y": y0 + u * (y1 - y0), "t": t0 + u * seconds})
    events.append({"type": "up", "x": x1, "y": y1, "t": t0 + seconds, "button": 0})
    return events


def test_slow_strokes_are_small_fast_ones_big_and_of_the_photos_colours(photo):
    session = Session(photo, seed=1)
    for e in drag(40, 40, 80, 40, 4.0):  # 10 px a second
        session.handle(e)
    slow = len(session.strokes)
    for e in drag(40, 150, 200, 150, 0.2, t0=10):  # 800 px a second
        session.handle(e)
    sizes = np.array([s[6] for s in session.strokes])
    assert sizes[:slow].max() < 3 < 10 < sizes[slow:].mean()
    # each stroke has the photo's colour where it lies (point sampling)
    for x, y, r, g, b, *_ in session.strokes[::7]:
        assert (r, g, b) == pytest.approx(tuple(photo[int(y), int(x)]))


def test_tracking_strokes_point_along_the_drag_and_keys_change_the_size(photo):
    session = Session(photo, seed=2)
    for e in drag(50, 200, 150, 100, 0.5):  # up and to the right: 45 degrees counter-clockwise as displayed
        session.handle(e)
    assert np.allclose([s[7] for s in session.strokes[3:]], 45, atol=1e-6)
    session.handle({"type": "settings", "values": {"size_mode": "keys"}})
    before = session.settings.key_size
    session.handle({"type": "key", "key": "ArrowUp"})
    assert session.settings.key_size == pytest.approx(before * 1.25)
    new = session.handle({"type": "down", "x": 100, "y": 100, "t": 9, "button": 0})
    assert [s[6] for s in new] == pytest.approx([before * 1.25] * len(new))


def test_undo_redo_clear_and_replay_to_the_same_bytes(photo, tmp_path):
    session = Session(photo, seed=5)
    events = drag(20, 20, 120, 60, 0.3) + drag(60, 160, 200, 200, 1.0, t0=5)
    for e in events:
        session.handle(e)
    full = len(session.strokes)
    for e in ({"type": "undo"}, {"type": "redo"}, {"type": "clear"}, {"type": "undo"}, {"type": "undo"}):
        session.handle(e)
    first = len(session.strokes)
    assert 0 < first < full
    (tmp_path / "events.json").write_text(json.dumps(session.events))
    from strokefmt.imaging.imageio import write_image
    write_image(str(tmp_path / "photo.png"), np.dstack([photo, np.ones(photo.shape[:2])]).astype(np.float32),
                blend="srgb")
    outs = []
    for name in ("a", "b"):
        with pytest.MonkeyPatch.context() as mp:
            mp.chdir(tmp_path)
            result = CliRunner().invoke(main, ["photo.png", "--replay", "events.json", "-o", f"{name}.strokes",
                                               "--seed", "5"])
        assert result.exit_code == 0, result.stderr
        outs.append((tmp_path / f"{name}.strokes").read_bytes())
    header, strokes = decode(outs[0])
    assert len(strokes) == first and (strokes["id"] == np.arange(first)).all()
    assert outs[0].replace(b"a.strokes", b"b.strokes") == outs[1]


@pytest.fixture
def server(photo, tmp_path):
    saved = {}

    def save(painting, events):
        from strokefmt.format.stream import encode
        (tmp_path / "out.strokes").write_bytes(encode(painting.header, painting.strokes))
        saved["events"] = events
    app = PaintServer(Session(photo, seed=3), save, port=0)
    app.start()
    yield app, tmp_path / "out.strokes"
    app.close()


def request(app, method, path, body=None, headers=None):
    conn = http.client.HTTPConnection("127.0.0.1", app.port, timeout=10)
    conn.request(method, path, body=body, headers={"Host": f"127.0.0.1:{app.port}", **(headers or {})})
    response = conn.getresponse()
    return response.status, response.read()


def test_other_origins_and_hosts_are_refused_and_bad_requests_get_errors(server):
    app, out = server
    ok = {"Origin": f"http://127.0.0.1:{app.port}", "Content-Type": "application/json"}
    event = json.dumps({"type": "down", "x": 10, "y": 10, "t": 0, "button": 0})
    assert request(app, "POST", "/event", event, {**ok, "Origin": "http://evil.example"})[0] == 403
    assert request(app, "POST", "/event", event, {**ok, "Host": "evil.example"})[0] == 403
    assert request(app, "POST", "/event", event, {"Content-Type": "application/json"})[0] == 403  # no origin
    assert request(app, "POST", "/save", "{}", {**ok, "Content-Type": "text/plain"})[0] == 415
    status, body = request(app, "POST", "/event", "{not json", ok)
    assert status == 400 and "bad JSON" in json.loads(body)["error"]
    status, body = request(app, "POST", "/event", json.dumps({"type": "move", "x": "far"}), ok)
    assert status == 400 and "x" in json.loads(body)["error"]
    assert not out.exists()  # nothing written but by a save
    assert request(app, "POST", "/event", event, ok)[0] == 200
    status, body = request(app, "POST", "/save", "{}", ok)
    assert status == 200 and json.loads(body)["saved"] == 3 and out.exists()


def chromium_page(playwright, url):
    browser = playwright.chromium.launch(executable_path=BROWSER, headless=True, args=["--no-sandbox"])
    page = browser.new_page(viewport={"width": 900, "height": 700})
    page.goto(url)
    page.wait_for_function("document.getElementById('status').textContent === 'ready'")
    return browser, page


def test_painting_in_the_browser_saves_what_the_page_shows(server, tmp_path):
    from playwright.sync_api import sync_playwright

    from strokefmt import Painting
    from strokefmt.render import render
    app, out = server
    with sync_playwright() as p:
        browser, page = chromium_page(p, f"http://127.0.0.1:{app.port}/")
        box = page.locator("#canvas").bounding_box()
        scale = box["width"] / 240
        page.mouse.move(box["x"] + 30 * scale, box["y"] + 40 * scale)
        page.mouse.down()
        for k in range(1, 15):  # slowly: 2 pixels every 80 ms
            page.mouse.move(box["x"] + (30 + 2 * k) * scale, box["y"] + 40 * scale)
            page.wait_for_timeout(80)
        page.mouse.up()
        page.mouse.move(box["x"] + 20 * scale, box["y"] + 200 * scale)
        page.mouse.down()
        page.mouse.move(box["x"] + 220 * scale, box["y"] + 120 * scale, steps=6)  # fast, up and to the right
        page.mouse.up()
        page.select_option("#size_mode", "keys")  # the arrow keys set the size
        page.wait_for_timeout(100)
        keyed = app.session.settings.key_size
        page.keyboard.press("ArrowUp")
        page.keyboard.press("ArrowUp")
        page.wait_for_timeout(200)
        assert app.session.settings.key_size == pytest.approx(keyed * 1.25 ** 2)
        page.select_option("#size_mode", "speed")
        page.keyboard.press("Control+s")
        page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
        page.wait_for_timeout(300)
        shot = page.locator("#canvas").screenshot()
        browser.close()
    from strokefmt_tools.info import main as info
    checked = CliRunner().invoke(info, ["--validate", str(out)])
    assert checked.exit_code == 0 and "ok (" in checked.output
    header, strokes = decode(out.read_bytes())
    slow = strokes["y"] < 120
    assert slow.sum() > 10 and (~slow).sum() > 5
    assert strokes["size"][slow].mean() < strokes["size"][~slow].mean() / 2
    angle = np.degrees(np.arctan2(80, 200))  # the fast drag's direction, counter-clockwise as displayed
    assert np.abs(strokes["direction"][~slow][3:] - angle).max() < 15
    # the page shows the renderer's pixels once the pointer is lifted: the screenshot is the saved render
    import io

    from PIL import Image
    shown = np.asarray(Image.open(io.BytesIO(shot)).convert("RGB").resize((240, 240))) / 255
    rendered = render(Painting(header, strokes), 240, 240)
    from strokefmt.imaging.srgb8 import encode_srgb8
    expected = encode_srgb8(rendered, 3) / 255
    # measured: mean 0.01 (the browser scales the canvas to the page, and the screenshot back)
    assert np.abs(shown - expected).mean() < 0.03


def test_a_request_from_another_page_in_the_browser_is_refused(server):
    from playwright.sync_api import sync_playwright
    app, out = server
    with sync_playwright() as p:
        browser, page = chromium_page(p, f"http://127.0.0.1:{app.port}/")
        # another origin (the same server reached as localhost) tries to clear and save the painting
        other = browser.new_page()
        other.goto(f"http://localhost:{app.port}/state")
        other.wait_for_timeout(200)
        assert app.refused >= 1  # its Host is not this server
        before = app.refused
        for path, body in (("/event", '{"type": "clear"}'), ("/save", "{}")):
            other.evaluate(f"""fetch('http://127.0.0.1:{app.port}{path}', {{method: 'POST', mode: 'no-cors',
                body: '{body}'}}).catch(() => null)""")
        page.wait_for_timeout(300)
        browser.close()
    assert app.refused == before + 2  # both posts, for their origin
    assert not out.exists() and app.session.events == []
