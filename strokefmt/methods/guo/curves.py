"""Key curves for a direction field: a text file of polylines, or the paths of an SVG file.

The text format, one curve per line::

    # key curves: x,y points in image pixels (y down), one polyline a line
    10,200 80,180 160,170 240,175
    30,60 90,40 150,45

Blank lines and text after ``#`` are ignored.  An SVG file gives its
``<path d>`` (commands M, L, H, V, C, S, Q, T, Z, absolute and relative; arcs
are drawn as straight lines), ``<polyline>``, ``<polygon>`` and ``<line>``
elements, in the SVG's user units (1 unit = 1 pixel; transforms are not
applied).  Curves are resampled at even spacing; the tangent at each sample
is the key direction there.
"""

from __future__ import annotations

import re

import numpy as np

from strokefmt.format.errors import StrokeError


def read_curves(path: str) -> list[np.ndarray]:
    """The curves in ``path`` (text or SVG), each (k, 2) points x, y.

    Raises
    ------
    StrokeError
        'io' if the file cannot be read; 'syntax' naming the line of a bad
        point; 'value' for a curve of fewer than two distinct points.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (1. interactive construction: key curves).
    """
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except FileNotFoundError:
        raise StrokeError("io", "no such file", path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise StrokeError("io", f"cannot read curves: {exc}", path) from None
    curves = _svg_curves(text, path) if text.lstrip().startswith("<") else _text_curves(text, path)
    if not curves:
        raise StrokeError("value", "no curve in the file", path)
    return curves


def _text_curves(text, path):
    curves = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        points = []
        for item in line.split():
            parts = item.split(",")
            try:
                if len(parts) != 2:
                    raise ValueError
                x, y = float(parts[0]), float(parts[1])
                if not (np.isfinite(x) and np.isfinite(y)):
                    raise ValueError
            except ValueError:
                raise StrokeError("syntax", f"line {number}: {item!r} is not a point x,y", path) from None
            points.append((x, y))
        curve = np.array(points, np.float64)
        if len(curve) < 2 or not np.any(np.abs(np.diff(curve, axis=0)) > 0):
            raise StrokeError("value", f"line {number}: a curve needs two distinct points", path)
        curves.append(curve)
    return curves


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _svg_curves(text, path):
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise StrokeError("syntax", f"line {exc.position[0]}: not well-formed SVG", path) from None
    curves = []
    for el in root.iter():
        tag = el.tag.rsplit("}", 1)[-1]
        if tag == "path" and el.get("d"):
            curves += _path_curves(el.get("d"), path)
        elif tag in ("polyline", "polygon") and el.get("points"):
            values = [float(v) for v in re.findall(_NUMBER, el.get("points"))]
            pts = np.array(values[: len(values) // 2 * 2], np.float64).reshape(-1, 2)
            if tag == "polygon" and len(pts):
                pts = np.vstack([pts, pts[:1]])
            curves.append(pts)
        elif tag == "line":
            curves.append(np.array([[float(el.get(k, 0)) for k in ("x1", "y1")],
                                    [float(el.get(k, 0)) for k in ("x2", "y2")]]))
    return [c for c in curves if len(c) >= 2 and np.any(np.abs(np.diff(c, axis=0)) > 0)]


def _path_curves(d, path):
    """The polylines of one SVG path's data ``d`` (curves flattened to 16 segments each)."""
    return _PathReader(d, path).curves()


class _PathReader:
    """SVG path data, command by command (M L H V C S Q T A Z, absolute and relative)."""

    def __init__(self, d: str, path):
        self.d, self.path = d, path
        self.tokens = re.findall(rf"[MmLlHhVvCcSsQqTtAaZz]|{_NUMBER}", d)
        self.i = 0
        self.pos, self.start, self.last_control = np.zeros(2), np.zeros(2), None
        self.done, self.current = [], []

    def take(self, k):
        try:
            vals = [float(t) for t in self.tokens[self.i:self.i + k]]
        except ValueError:
            vals = []
        if len(vals) < k:
            raise StrokeError("syntax", f"path data {self.d[:40]!r}: a number is missing", self.path)
        self.i += k
        return vals

    def curves(self):
        cmd = None
        while self.i < len(self.tokens):
            if re.fullmatch("[A-Za-z]", self.tokens[self.i]):
                cmd = self.tokens[self.i]
                self.i += 1
                if cmd in "Zz":
                    self.current.append(self.start.copy())
                    self.pos = self.start.copy()
                    continue
            elif cmd is None:
                raise StrokeError("syntax", f"path data {self.d[:40]!r} does not start with a command", self.path)
            cmd = self.step(cmd)
        if len(self.current) >= 2:
            self.done.append(np.array(self.current))
        return self.done

    def step(self, cmd: str) -> str:
        """Read one command's numbers; returns the command that further numbers repeat (M repeats as L)."""
        rel = cmd.islower()
        base = self.pos if rel else np.zeros(2)
        c = cmd.upper()
        pos = self.pos
        if c == "M":
            if len(self.current) >= 2:
                self.done.append(np.array(self.current))
            self.pos = base + self.take(2)
            self.start, self.current, self.last_control = self.pos.copy(), [self.pos.copy()], None
            return "l" if rel else "L"
        if c in "LTA":
            end = base + (self.take(2) if c != "A" else self.take(7)[5:7])
            self.current.append(end)
            self.pos, self.last_control = end, None if c != "A" else self.last_control
        elif c in "HV":
            v = self.take(1)[0]
            k = 0 if c == "H" else 1
            self.pos = pos.copy()
            self.pos[k] = pos[k] + v if rel else v
            self.current.append(self.pos.copy())
        elif c in "CS":
            c1 = base + self.take(2) if c == "C" else (
                2 * pos - self.last_control if self.last_control is not None else pos.copy())
            c2, end = base + self.take(2), base + self.take(2)
            t = np.linspace(0, 1, 17)[1:, None]
            self.current += list((1 - t) ** 3 * pos + 3 * (1 - t) ** 2 * t * c1 + 3 * (1 - t) * t ** 2 * c2
                                 + t ** 3 * end)
            self.pos, self.last_control = end, c2
        elif c == "Q":
            q, end = base + self.take(2), base + self.take(2)
            t = np.linspace(0, 1, 17)[1:, None]
            self.current += list((1 - t) ** 2 * pos + 2 * (1 - t) * t * q + t ** 2 * end)
            self.pos, self.last_control = end, None
        return cmd


def check_inside(curves, width: float, height: float, source: str | None = None, *, slack: float = 0.0,
                 what: str = "canvas") -> None:
    """Raise a 'value' error naming the first point of a curve outside [0, width] x [0, height] (+ ``slack``).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (1. interactive construction: key curves).
    """
    for c in curves:
        out = ((c[:, 0] < -slack) | (c[:, 0] > width + slack) | (c[:, 1] < -slack) | (c[:, 1] > height + slack))
        if out.any():
            raise StrokeError("value", f"a key curve leaves the {width:g} x {height:g} {what} (a point at "
                                       f"{c[np.argmax(out)].round(2).tolist()})", source)


def sample_curves(curves, spacing: float):
    """Points along the curves every ``spacing`` pixels and their tangent angles (degrees CCW as displayed).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Direction field
    construction" (1. interactive construction: key curves).
    """
    points, angles = [], []
    for c in curves:
        seg = np.diff(c, axis=0)
        length = np.hypot(seg[:, 0], seg[:, 1])
        keep = length > 0
        c = np.vstack([c[:1], c[1:][keep]])
        seg, length = seg[keep], length[keep]
        arc = np.r_[0, np.cumsum(length)]
        s = np.arange(0, arc[-1] + 1e-9, spacing) if arc[-1] > spacing else np.array([0, arc[-1]])
        k = np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(seg) - 1)
        f = ((s - arc[k]) / length[k])[:, None]
        points.append(c[k] + f * seg[k])
        # y down: as displayed the angle of (dx, dy) is atan2(-dy, dx)
        angles.append(np.degrees(np.arctan2(-seg[k, 1], seg[k, 0])))
    return np.concatenate(points), np.concatenate(angles)
