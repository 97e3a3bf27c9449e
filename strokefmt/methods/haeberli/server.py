"""strokes-paint's local server: one page, and the session (strokefmt.methods.haeberli.interactive) it drives.

Safe by default: it binds 127.0.0.1 only; a request whose Host is not this server, or a POST whose Origin is
not this page's, is refused (403), so no other site open in the browser can paint or save; a POST must be
JSON of at most MAX_BODY bytes; a malformed request gets a JSON error (400), never a traceback; nothing is
written but ``-o`` (and ``--record``), atomically.

References
----------
Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
"""

from __future__ import annotations

import json
import sys
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.methods.haeberli.interactive import BRUSHES, DIRECTION_MODES, SIZE_MODES, Session

MAX_BODY = 1 << 20


def stroke_json(stroke) -> list:
    """A stroke as the page draws it: x, y, r, g, b, a, length, width, direction, brush.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width
    x, y, r, g, b, a, size, direction, brush = stroke
    width = size if brush == "circle" else max(size / 12, 1) if brush == "line" else float(
        stroke_width(size, DEFAULT_THINNESS))
    return [round(v, 4) for v in (x, y, r, g, b, a, size, width, direction)] + [brush]


class PaintServer:
    """The session, what saving does (``save(painting, events)``), and the HTTP server on 127.0.0.1.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """

    def __init__(self, session: Session, save, port: int = 0):
        self.session, self.save_to, self.lock = session, save, threading.Lock()
        self.httpd = ThreadingHTTPServer(("127.0.0.1", port), _handler(self))
        self.port = self.httpd.server_address[1]
        self.saved = 0
        self.refused = 0

    @property
    def origins(self) -> set:
        """The one origin allowed: the address strokes-paint prints (not even localhost, another origin)."""
        return {f"http://127.0.0.1:{self.port}"}

    def save(self) -> int:
        with self.lock:
            painting, events = self.session.painting(), list(self.session.events)
        self.save_to(painting, events)
        self.saved = len(painting.strokes)
        return self.saved

    def start(self) -> None:
        """Serve on a thread of its own (so the caller's thread is free to take a Ctrl+C at any moment)."""
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.2}, daemon=True)
        self.thread.start()

    def serve(self) -> None:
        """Serve until interrupted (KeyboardInterrupt reaches the caller)."""
        if getattr(self, "thread", None) is None:
            self.start()
        while self.thread.is_alive():
            self.thread.join(0.2)

    def close(self) -> None:
        if getattr(self, "thread", None) is not None:
            self.httpd.shutdown()
            self.thread.join()
        self.httpd.server_close()



class Handler(BaseHTTPRequestHandler):
    """The requests of the page to its PaintServer (``app``, set by :func:`_handler`).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """

    server_version = "strokes-paint"
    app = None

    def log_message(self, format, *args):  # noqa: A002 - the standard library's name
        pass

    def _send(self, status: int, body: bytes, kind: str = "application/json") -> None:
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, status: int, value) -> None:
        self._send(status, json.dumps(value).encode())

    def _allowed(self, post: bool) -> bool:
        host = self.headers.get("Host", "")
        origin = self.headers.get("Origin")
        if host not in {o.split("//", 1)[1] for o in self.app.origins}:
            message = f"refused: host {host!r} is not this server"
        elif (origin is not None or post) and origin not in self.app.origins:
            message = f"refused: origin {origin!r} is not this page"
        else:
            return True
        self.app.refused += 1
        self._json(403, {"error": message})
        return False

    def do_GET(self):
        if not self._allowed(post=False):
            return
        try:
            self._get()
        except Exception as exc:  # noqa: BLE001 - a request never brings the server down
            print(f"strokes-paint: error: GET {self.path}: {exc}", file=sys.stderr)
            self._json(500, {"error": "internal error"})

    def _get(self):
        path = self.path.split("?", 1)[0]
        if path == "/":
            from strokefmt.methods.haeberli.page import page
            s = self.app.session
            return self._send(200, page(s.photo.shape[1], s.photo.shape[0], BRUSHES, SIZE_MODES,
                                        DIRECTION_MODES).encode(), "text/html; charset=utf-8")
        if path == "/photo.png":
            return self._send(200, _png(self.app.session.photo), "image/png")
        if path == "/render.png":
            with self.app.lock:
                painting = self.app.session.painting()
            return self._send(200, _render_png(painting, self.app.session.photo.shape), "image/png")
        if path == "/state":
            with self.app.lock:
                s = self.app.session
                strokes = [stroke_json(x) for x in s.strokes]
                settings = vars(s.settings).copy()
            return self._json(200, {"strokes": strokes, "settings": settings, "saved": self.app.saved})
        self._json(404, {"error": f"no {self.path}"})

    def do_POST(self):
        if not self._allowed(post=True):
            return
        try:
            length = int(self.headers.get("Content-Length", "0"))
            if length > MAX_BODY or length < 0:
                return self._json(413, {"error": f"a request is at most {MAX_BODY} bytes"})
            if "application/json" not in self.headers.get("Content-Type", ""):
                return self._json(415, {"error": "send JSON (Content-Type: application/json)"})
            body = json.loads(self.rfile.read(length) or b"null")
            self._post(body)
        except (ValueError, StrokeError) as exc:
            self._json(400, {"error": exc.message if isinstance(exc, StrokeError) else f"bad JSON: {exc}"})
        except Exception as exc:  # noqa: BLE001
            print(f"strokes-paint: error: POST {self.path}: {exc}", file=sys.stderr)
            self._json(500, {"error": "internal error"})

    def _post(self, body):
        if self.path == "/event":
            with self.app.lock:
                new = self.app.session.handle(body)
            return self._json(200, {"strokes": [stroke_json(x) for x in new]})
        if self.path == "/save":
            return self._json(200, {"saved": self.app.save()})
        self._json(404, {"error": f"no {self.path}"})


def _handler(app: PaintServer):
    return type("BoundHandler", (Handler,), {"app": app})


def _png(rgb: np.ndarray) -> bytes:
    import io

    from strokefmt.imaging.png8 import PngWriter
    f = io.BytesIO()
    pixels = np.round(np.clip(rgb, 0, 1) * 255).astype(np.uint8)
    writer = PngWriter(f, pixels.shape[1], pixels.shape[0], 3, level=1, threads=1)
    writer.write_rows(pixels)
    writer.close()
    return f.getvalue()


def _render_png(painting, shape) -> bytes:
    """The painting as strokes-render draws it at the photo's size, 8-bit sRGB."""
    from strokefmt.imaging.srgb8 import encode_srgb8
    from strokefmt.render import render
    pixels = render(painting, shape[1], shape[0])
    return _png(encode_srgb8(pixels, 3) / 255.0)
