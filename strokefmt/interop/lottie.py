"""A painting as a Lottie animation (Bodymovin JSON, what lottie-web, the Lottie players of iOS and Android and
After Effects read): the painting laid down stroke by stroke, in painter's order.

The strokes are shared out over the frames in order; each frame's strokes are one shape layer that comes in at
that frame and stays, so frame k shows the painting's first strokes up to frame k's, and the last frame the
whole painting.  Lottie draws a layer listed earlier above a later one, and an item listed earlier above a
later one within a layer, so both lists run against the painter's order.  A layer of the background wash lies
under them all.

Shapes: ``rect`` and ``line`` are rectangles, ``ellipse`` ellipses, ``circle`` circles, all turned by the
stroke's direction (Lottie's rotation is clockwise as displayed); ``fill`` path strokes are closed filled paths;
other path strokes are open paths stroked with round caps and joins at the mean of their widths (Lottie's
strokes have one width: a stroke that swells or tapers is drawn even) and their first point's colour.
Texture brushes become the stroke's rectangle in its colour (their bristle image is lost), and the partition
brushes (cone, legacy, curved, which give every pixel to the nearest stroke) become ellipses of the stroke's
size (their cells are lost).  Colours are sRGB, blended "over" on sRGB values as lottie-web draws them: the
last frame is strokes-render's image with ``--blend srgb`` within the anti-aliasing.
"""

from __future__ import annotations

import json

import numpy as np

from strokefmt.format.errors import StrokeError

#: The Bodymovin version written.
VERSION = "5.7.4"
PARTITIONS = ("cone", "legacy", "curved")


def _static(value):
    return {"a": 0, "k": value}


def _rounded(values, digits: int = 3):
    return [round(float(v), digits) for v in values]


def _paint(rgba) -> dict:
    return {"ty": "fl", "c": _static(_rounded([*rgba[:3], 1.0], 4)), "o": _static(round(float(rgba[3]) * 100, 2)),
            "r": 1}


def _transform(x: float, y: float, degrees: float) -> dict:
    return {"ty": "tr", "p": _static(_rounded([x, y])), "a": _static([0, 0]), "s": _static([100, 100]),
            "r": _static(round(-degrees, 3)), "o": _static(100), "sk": _static(0), "sa": _static(0)}


def _stamp(kind: str, x, y, length, width, degrees, rgba) -> dict:
    """A stamp as a Lottie group: its shape about (0, 0), its fill, then its place and turn."""
    size = _rounded([max(length, 1e-3), max(width, 1e-3)])
    if kind in ("ellipse", "circle"):
        shape = {"ty": "el", "p": _static([0, 0]), "s": _static(size), "d": 1}
    else:
        shape = {"ty": "rc", "p": _static([0, 0]), "s": _static(size), "r": _static(0), "d": 1}
    return {"ty": "gr", "it": [shape, _paint(rgba), _transform(x, y, degrees)]}


def _path(points: np.ndarray, closed: bool, rgba, width: float) -> dict:
    """A path stroke's polyline (x, y) as a Lottie path, filled (closed) or stroked round."""
    zeros = [[0, 0]] * len(points)
    shape = {"ty": "sh", "d": 1, "ks": _static({"i": zeros, "o": zeros, "v": [_rounded(p) for p in points],
                                                "c": closed})}
    if closed:
        paint = _paint(rgba)
    else:
        paint = {"ty": "st", "c": _static(_rounded([*rgba[:3], 1.0], 4)), "o": _static(round(float(rgba[3]) * 100, 2)),
                 "w": _static(round(max(width, 0.1), 3)), "lc": 2, "lj": 2, "ml": 4}
    return {"ty": "gr", "it": [shape, paint, _transform(0, 0, 0)]}


def stroke_items(painting) -> list:
    """Each stroke of ``painting`` as a Lottie group, in painter's order."""
    from strokefmt.format.paths import runs
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width

    h, s = painting.header, painting.strokes
    if h.colorspace != "srgb":
        raise StrokeError("usage", f"Lottie's colours are sRGB; convert the {h.colorspace} painting first "
                                   "(strokes-cat --colorspace srgb)")
    names = h.brush_names
    thin = s["thinness"] if "thinness" in s.dtype.names else np.full(len(s), DEFAULT_THINNESS)
    items = []
    for start, n in zip(*runs(s)):
        rec = s[start]
        brush = names[int(rec["shape"])]
        rgba = [float(rec[c]) for c in "rgba"]
        size = float(rec["size"])
        if n > 1:
            run = s[start:start + n]
            points = np.column_stack([run["x"], run["y"]]).astype(np.float64)
            # a path's width at each point is its record's size (spec 1.7)
            items.append(_path(points, brush == "fill", rgba, float(run["size"].astype(np.float64).mean())))
            continue
        width = float(stroke_width(size, float(thin[start])))
        if brush == "circle" or brush in PARTITIONS:
            kind, width = ("circle", size) if brush == "circle" else ("ellipse", width)
        elif brush == "line":
            kind, width = "rect", max(size / 12, 1.0)
        else:
            kind = "ellipse" if brush == "ellipse" else "rect"
        items.append(_stamp(kind, float(rec["x"]), float(rec["y"]), size, width, float(rec["direction"]), rgba))
    return items


def _layer(index: int, name: str, shapes: list, start: int, end: int) -> dict:
    return {"ddd": 0, "ind": index, "ty": 4, "nm": name, "sr": 1, "ks": _transform_layer(), "ao": 0,
            "shapes": shapes, "ip": start, "op": end, "st": 0, "bm": 0}


def _transform_layer() -> dict:
    return {"o": _static(100), "r": _static(0), "p": _static([0, 0, 0]), "a": _static([0, 0, 0]),
            "s": _static([100, 100, 100])}


def painting_to_lottie(painting, *, seconds: float = 5.0, fps: float = 25.0, hold: float = 1.0) -> bytes:
    """The Lottie animation (JSON bytes) of ``painting`` laid down over ``seconds``, at ``fps``, the finished
    painting held ``hold`` seconds more.

    Raises
    ------
    StrokeError
        'usage' for a painting that is not sRGB, or a length or rate out of range.
    """
    if not (0 < seconds <= 3600 and 0 < fps <= 120 and 0 <= hold <= 3600):
        raise StrokeError("usage", "give 0 < seconds <= 3600, 0 < fps <= 120 and 0 <= hold <= 3600")
    w, h = painting.header.width, painting.header.height
    items = stroke_items(painting)
    frames = max(1, int(round(seconds * fps)))
    end = frames + int(round(hold * fps))
    # stroke i comes in at frame floor(i * frames / n): every frame adds its share, the last frame the rest
    arrival = (np.arange(len(items)) * frames) // max(len(items), 1)
    layers = []
    for frame in np.unique(arrival)[::-1]:  # the latest strokes on top
        chosen = [items[i] for i in np.flatnonzero(arrival == frame)[::-1]]
        layers.append(_layer(len(layers) + 1, f"strokes from frame {int(frame)}", chosen, int(frame), end))
    wash = list(painting.header.background)
    layers.append(_layer(len(layers) + 1, "background", [_stamp("rect", w / 2, h / 2, w, h, 0.0, wash)], 0, end))
    doc = {"v": VERSION, "fr": fps, "ip": 0, "op": end, "w": int(round(w)), "h": int(round(h)), "nm": "strokefmt",
           "ddd": 0, "assets": [], "layers": layers}
    return json.dumps(doc, separators=(",", ":")).encode("utf-8")


def _held(values: list) -> dict:
    """An animated property held at each frame's value (Lottie's hold keyframes): exact at every frame."""
    if all(v == values[0] for v in values):
        return _static(values[0])
    return {"a": 1, "k": [{"t": t, "s": v if isinstance(v, list) else [v], "h": 1} for t, v in enumerate(values)]}


def _drawing_order(rows: np.ndarray, frames: list) -> np.ndarray:
    """The tracks in drawing order: each one's mean place among its frames' strokes (Lottie cannot reorder in
    time)."""
    counts = np.maximum([len(f.strokes) for f in frames], 1)
    place = np.where(rows >= 0, rows / counts, np.nan)
    return np.argsort(np.nanmean(place, axis=1), kind="stable")


def sequence_to_lottie(frames: list, fps: float, rows: np.ndarray) -> bytes:
    """One Lottie animation (JSON bytes) of a frame sequence: every stroke a group whose place, turn, size,
    colour and opacity are held at each frame's values, at opacity 0 in the frames it is absent from.

    ``rows`` (tracks, frames) is each stroke's record in every frame, -1 where it is absent
    (strokefmt.ops.match.tracks)."""
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width

    first = frames[0].header
    for f in frames:
        if f.header.colorspace != "srgb":
            raise StrokeError("usage", "Lottie's colours are sRGB; convert the frames first (strokes-cat --colorspace srgb)")
        if (f.header.width, f.header.height) != (first.width, first.height):
            raise StrokeError("mismatch", "the frames' canvases differ")
    if any("vertex" in f.header.names and (f.strokes["vertex"] > 0).any() for f in frames):
        raise StrokeError("usage", "path strokes do not move in a Lottie sequence yet: export one frame, or frames "
                                   "of stamps")
    order = _drawing_order(rows, frames)
    items = []
    for track in order[::-1]:  # Lottie draws the first item on top
        values = {key: [] for key in ("p", "r", "s", "c", "o")}
        kind = "rect"
        for k, f in enumerate(frames):
            i = rows[track, k]
            if i < 0:
                for key, v in values.items():
                    v.append(v[-1] if v else ([0, 0] if key in ("p", "s") else ([0, 0, 0, 1] if key == "c" else 0)))
                values["o"][-1] = 0
                continue
            rec = f.strokes[i]
            name = f.header.brush_names[int(rec["shape"])]
            kind = "ellipse" if name in ("ellipse", "circle", *PARTITIONS) else "rect"
            size = float(rec["size"])
            thin = float(rec["thinness"]) if "thinness" in f.header.names else DEFAULT_THINNESS
            width = size if name == "circle" else (max(size / 12, 1.0) if name == "line" else
                                                   float(stroke_width(size, thin)))
            values["p"].append(_rounded([rec["x"], rec["y"]]))
            values["r"].append(round(-float(rec["direction"]), 3))
            values["s"].append(_rounded([max(size, 1e-3), max(width, 1e-3)]))
            values["c"].append(_rounded([rec["r"], rec["g"], rec["b"], 1.0], 4))
            values["o"].append(round(float(rec["a"]) * 100, 2))
        shape = ({"ty": "el", "p": _static([0, 0]), "s": _held(values["s"]), "d": 1} if kind == "ellipse" else
                 {"ty": "rc", "p": _static([0, 0]), "s": _held(values["s"]), "r": _static(0), "d": 1})
        fill = {"ty": "fl", "c": _held(values["c"]), "o": _held(values["o"]), "r": 1}
        move = {"ty": "tr", "p": _held(values["p"]), "a": _static([0, 0]), "s": _static([100, 100]),
                "r": _held(values["r"]), "o": _static(100), "sk": _static(0), "sa": _static(0)}
        items.append({"ty": "gr", "it": [shape, fill, move]})
    end = len(frames)
    w, h = first.width, first.height
    layers = [_layer(1, "strokes", items, 0, end),
              _layer(2, "background", [_stamp("rect", w / 2, h / 2, w, h, 0.0, list(first.background))], 0, end)]
    doc = {"v": VERSION, "fr": fps, "ip": 0, "op": end, "w": int(round(w)), "h": int(round(h)), "nm": "strokefmt",
           "ddd": 0, "assets": [], "layers": layers}
    return json.dumps(doc, separators=(",", ":")).encode("utf-8")
