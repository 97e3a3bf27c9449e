"""Haeberli's interactive technique: paint over a photo with the cursor (strokes-paint).

"The program follows the cursor across the canvas, point samples the source image under it and paints a
brush stroke of that colour."  Strokes are scattered about the cursor, a few at each event (a small particle
system), so a drag leaves a scattering, not a line; their size follows the cursor's speed (fast for the rough
layer, slow for detail), the arrow keys, or a pen's pressure; their direction follows the cursor's motion
(the tracking brush), a gesture made with the middle button, or the photo's gradient as img2strokes computes
it; holding still keeps painting small strokes there, exposing detail.  The session is the whole state: the
page only sends it events and shows what it paints, and the same events with the same seed give the same
strokes (``--replay``).

References
----------
Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique"
and Figure 1 (the cursor, the source image, the brush strokes), "Brush Stroke Size" and "Stroke Direction".
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns

SIZE_MODES = ("speed", "keys", "pressure")
DIRECTION_MODES = ("tracking", "gesture", "gradient")
#: The stamp brushes a stroke can take (every stamp brush of the format).
BRUSHES = ("circle", "ellipse", "rect", "line", "points", "polygon", "curve")
#: Speed (canvas units a second) at which a stroke is one unit long; sizes are clipped to [MIN_SIZE, MAX_SIZE]
#: of the canvas's long side.
SPEED_PER_SIZE = 25.0
MIN_SIZE, MAX_SIZE = 0.004, 0.12
#: Largest events file replayed (an hour's session records a few MiB).
MAX_EVENT_BYTES = 64 << 20


@dataclass
class Settings:
    """What the page's controls set.

    Attributes
    ----------
    brush : str
    size_mode : {'speed', 'keys', 'pressure'}
    direction_mode : {'tracking', 'gesture', 'gradient'}
    scatter : float
        Strokes fall within ``scatter`` times their size of the cursor.
    count : int
        Strokes painted at each event.
    alpha : float
    key_size : float
        The size the arrow keys set (canvas units), and the largest a pen's pressure gives.
    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """

    brush: str = "rect"
    size_mode: str = "speed"
    direction_mode: str = "tracking"
    scatter: float = 0.8
    count: int = 3
    alpha: float = 1.0
    key_size: float = 0.0

    def update(self, values: dict) -> None:
        """Apply the page's ``values`` (the names above), each checked."""
        checks = {"brush": BRUSHES, "size_mode": SIZE_MODES, "direction_mode": DIRECTION_MODES}
        for name, value in values.items():
            if name in checks:
                if value not in checks[name]:
                    raise StrokeError("value", f"{name} {value!r}: use one of {', '.join(checks[name])}")
            elif name in ("scatter", "alpha", "key_size"):
                value = _number(value, name, 0.0, {"scatter": 5.0, "alpha": 1.0, "key_size": 1e6}[name])
            elif name == "count":
                value = int(_number(value, name, 1, 50))
            else:
                raise StrokeError("value", f"unknown setting {name!r}")
            setattr(self, name, value)


def _number(value, name, low, high) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StrokeError("value", f"{name}: {value!r} is not a number")
    if not low <= value <= high:
        raise StrokeError("value", f"{name}: {value} is not in [{low}, {high}]")
    return float(value)


@dataclass
class Cursor:
    """Where the cursor was, and when (seconds), and its smoothed speed.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """

    x: float = 0.0
    y: float = 0.0
    t: float = 0.0
    speed: float = 0.0
    down: bool = False
    direction: float = 0.0
    gesture_from: tuple | None = None


@dataclass
class Session:
    """One painting made with the cursor over ``photo`` ((h, w, 3) sRGB floats), seeded by ``seed``.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """

    photo: np.ndarray
    seed: int = 0
    base: Painting | None = None
    settings: Settings = field(default_factory=Settings)
    events: list = field(default_factory=list)

    def __post_init__(self):
        h, w = self.photo.shape[:2]
        self.rng = np.random.default_rng(self.seed)
        self.cursor = Cursor()
        if not self.settings.key_size:
            self.settings.key_size = 0.03 * max(w, h)
        self.strokes: list = []     # (x, y, r, g, b, a, size, direction, brush) in painting order
        self.history: list = []     # [action, strokes] of each gesture ("add") and each "clear", for undo
        self.undone: list = []
        self._directions = None

    @property
    def long_side(self) -> float:
        return float(max(self.photo.shape[:2]))

    def handle(self, event: dict) -> list:
        """Apply one event of the page (recorded for replay); returns the strokes it painted.

        Events: ``{"type": "down"|"move"|"tick"|"up", "x", "y", "t", "button", "pressure"}`` (canvas units,
        seconds; button 0 paints, 1 makes a direction gesture), ``{"type": "key", "key": "ArrowUp"|
        "ArrowDown"}``, ``{"type": "settings", "values": {...}}``, ``{"type": "undo"|"redo"|"clear"}``.
        """
        if not isinstance(event, dict) or event.get("type") not in HANDLERS:
            raise StrokeError("value", f"event {str(event)[:60]}: type must be one of {', '.join(HANDLERS)}")
        new = HANDLERS[event["type"]](self, event)
        self.events.append(event)
        return new

    def _position(self, event) -> tuple:
        h, w = self.photo.shape[:2]
        x, y = (_number(event.get(k), k, -1e6, 1e6) for k in ("x", "y"))
        t = _number(event.get("t", self.cursor.t), "t", 0, 1e9)
        return min(max(x, 0.0), w - 1e-3), min(max(y, 0.0), h - 1e-3), t

    def _down(self, event) -> list:
        x, y, t = self._position(event)
        self.cursor = Cursor(x, y, t, 0.0, down=event.get("button", 0) == 0, direction=self.cursor.direction,
                             gesture_from=(x, y) if event.get("button", 0) == 1 else None)
        if not self.cursor.down:
            return []
        self.history.append(["add", []])
        self.undone.clear()
        return self._paint(event)

    def _move(self, event) -> list:
        x, y, t = self._position(event)
        c = self.cursor
        dx, dy, dt = x - c.x, y - c.y, max(t - c.t, 1e-3)
        if dx or dy:
            c.speed = 0.5 * c.speed + 0.5 * math.hypot(dx, dy) / dt
            c.direction = math.degrees(math.atan2(-dy, dx))  # counter-clockwise as displayed (spec 1.1)
        c.x, c.y, c.t = x, y, t
        return self._paint(event) if c.down else []

    def _tick(self, event) -> list:
        """The cursor held still: it slows down, and paints smaller and smaller strokes there."""
        c = self.cursor
        c.t = _number(event.get("t", c.t), "t", 0, 1e9)
        c.speed *= 0.5
        return self._paint(event) if c.down else []

    def _up(self, event) -> list:
        x, y, t = self._position(event)
        if self.cursor.gesture_from is not None and event.get("button", 0) == 1:
            x0, y0 = self.cursor.gesture_from
            if (x, y) != (x0, y0):
                self.gesture_direction = math.degrees(math.atan2(-(y - y0), x - x0))
        self.cursor.down, self.cursor.gesture_from = False, None
        return []

    def _key(self, event) -> list:
        key = event.get("key")
        if key not in ("ArrowUp", "ArrowDown"):
            raise StrokeError("value", f"key {key!r}: only ArrowUp and ArrowDown change the size")
        factor = 1.25 if key == "ArrowUp" else 1 / 1.25
        lo, hi = MIN_SIZE * self.long_side, MAX_SIZE * self.long_side
        self.settings.key_size = min(max(self.settings.key_size * factor, lo), hi)
        return []

    def _settings(self, event) -> list:
        values = event.get("values")
        if not isinstance(values, dict):
            raise StrokeError("value", "settings need a 'values' object")
        self.settings.update(values)
        return []

    def size(self, pressure: float) -> float:
        """The stroke size the size mode gives now (Haeberli: fast strokes big, slow ones small)."""
        lo, hi = MIN_SIZE * self.long_side, MAX_SIZE * self.long_side
        mode = self.settings.size_mode
        if mode == "keys":
            return self.settings.key_size
        if mode == "pressure":
            return min(max(2 * self.settings.key_size * pressure, lo), hi)
        return min(max(self.cursor.speed / SPEED_PER_SIZE, lo), hi)

    def _paint(self, event) -> list:
        s, c = self.settings, self.cursor
        pressure = _number(event.get("pressure", 0.5), "pressure", 0, 1)
        size = self.size(pressure)
        h, w = self.photo.shape[:2]
        radius = np.sqrt(self.rng.random(s.count)) * s.scatter * size
        angle = self.rng.random(s.count) * 2 * np.pi
        xs = np.clip(c.x + radius * np.cos(angle), 0, w - 1e-3)
        ys = np.clip(c.y + radius * np.sin(angle), 0, h - 1e-3)
        colours = self.photo[ys.astype(int), xs.astype(int)]  # point sampling
        directions = self._directions_at(xs, ys)
        new = [(float(x), float(y), *map(float, rgb), s.alpha, float(size), float(d), s.brush)
               for x, y, rgb, d in zip(xs, ys, colours, directions)]
        self.strokes.extend(new)
        self.history[-1][1].extend(new)
        return new

    def _directions_at(self, xs, ys) -> np.ndarray:
        mode = self.settings.direction_mode
        if mode == "tracking":
            return np.full(len(xs), self.cursor.direction)
        if mode == "gesture":
            return np.full(len(xs), getattr(self, "gesture_direction", 0.0))
        from strokefmt.imaging.directions import directions_at
        from strokefmt.imaging.spice import luminance
        if self._directions is None:
            self._directions = luminance(self.photo)
        return directions_at(self._directions, xs, ys, "gradient", blur=max(2.0, self.long_side / 180))

    def _undo(self, event) -> list:
        if self.history:
            action, strokes = self.history.pop()
            self._apply(action, strokes, undo=True)
            self.undone.append([action, strokes])
        return []

    def _redo(self, event) -> list:
        if self.undone:
            action, strokes = self.undone.pop()
            self._apply(action, strokes, undo=False)
            self.history.append([action, strokes])
        return []

    def _clear(self, event) -> list:
        """Back to the background wash (undone like a gesture)."""
        self.history.append(["clear", list(self.strokes)])
        self.undone.clear()
        self.strokes = []
        return []

    def _apply(self, action: str, strokes: list, *, undo: bool) -> None:
        if (action == "add") == undo:  # undo an addition, or redo a clear: take those strokes away
            self.strokes = self.strokes[:len(self.strokes) - len(strokes)] if action == "add" else []
        else:
            self.strokes = strokes if action == "clear" else self.strokes + strokes

    def painting(self) -> Painting:
        """The painting so far: the base painting's strokes (if any), then the ones painted here, in order,
        on the photo's canvas (pixels), each with an ``id``."""
        h, w = self.photo.shape[:2]
        header = Header(columns=default_columns(("id",)), width=float(w), height=float(h))
        header.background = (*(float(v) for v in np.clip(self.photo.reshape(-1, 3).mean(axis=0), 0, 1)), 1.0)
        records = np.zeros(len(self.strokes), header.dtype)
        for k, name in enumerate(("x", "y", "r", "g", "b", "a", "size", "direction")):
            records[name] = [stroke[k] for stroke in self.strokes]
        records["shape"] = [header.brush_index(stroke[8], add=True) for stroke in self.strokes]
        painted = Painting(header, records)
        if self.base is not None:
            painted = _over(self.base, painted)
        painted.strokes["id"] = np.arange(len(painted.strokes))
        return painted


def _over(base: Painting, painted: Painting) -> Painting:
    """``painted``'s strokes after ``base``'s, in ``base``'s layout and on its canvas (ids renumbered)."""
    from strokefmt.ops.combine import Converter, merge_headers
    header = merge_headers([base.header, painted.header])
    if "id" not in header.names:
        header.columns.append(("id", "i64"))
    header.background = base.header.background
    strokes = np.concatenate([Converter(base.header, header)(base.strokes),
                              Converter(painted.header, header)(painted.strokes)])
    return Painting(header, strokes)


def read_events(path: str) -> list:
    """The events of a file ``--record`` wrote: a JSON list, at most :data:`MAX_EVENT_BYTES` and nested as
    deep as the format's JSON may be (strokefmt.format.jsontext).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """
    from strokefmt.format.jsontext import read_json
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_EVENT_BYTES + 1)
    except OSError as exc:
        raise StrokeError("io", f"cannot read the events: {exc.strerror or exc}", path) from None
    if len(data) > MAX_EVENT_BYTES:
        raise StrokeError("limit", f"more than {MAX_EVENT_BYTES >> 20} MiB of events", path)
    try:
        events = read_json(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise StrokeError("syntax", f"the events are not JSON: {exc}", path) from None
    if not isinstance(events, list):
        raise StrokeError("value", "the events must be a JSON list", path)
    return events


def replay(photo: np.ndarray, events: list, *, seed: int = 0, base: Painting | None = None,
           name: str | None = None) -> Session:
    """A session that received ``events`` (as recorded): the same strokes as the page made with this seed.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """
    session = Session(photo, seed=seed, base=base)
    for i, event in enumerate(events):
        try:
            session.handle(event)
        except StrokeError as exc:
            raise StrokeError(exc.code, f"event {i}: {exc.message}", name) from None
    return session


HANDLERS = {"down": Session._down, "move": Session._move, "tick": Session._tick, "up": Session._up,
            "key": Session._key, "settings": Session._settings, "undo": Session._undo, "redo": Session._redo,
            "clear": Session._clear}
