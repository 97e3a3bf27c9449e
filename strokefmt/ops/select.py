"""Choosing strokes and rewriting their columns with expressions
(strokes-select, strokes-map): how a user decides which strokes get which
treatment, the core idea of the Algorithmic Painter."""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.parts import PARTS, follow
from strokefmt.format.paths import WholeStrokes
from strokefmt.format.schema import FLOAT_TYPES, TYPES, default_type
from strokefmt.format.values import check_values
from strokefmt.ops.expr import Expression, broadcast, parse_assignment
from strokefmt.ops.expr_env import Environment, Generators
from strokefmt.ops.rows import compress


class Selector:
    """Keep the strokes for which ``text`` holds.

    Parameters
    ----------
    header : Header
    text : str
        A boolean expression, e.g. ``'class == 2 and size > 4'``.
    seed : int
        Seed for ``rand()`` in the expression.
    """

    def __init__(self, header, text: str, *, seed: int = 0):
        self.header = header
        self.expression = Expression(text)
        self.expression.check(header)
        self.rngs = Generators(seed)
        self.offset = 0
        self.whole = WholeStrokes()

    def mask(self, records: np.ndarray) -> np.ndarray:
        """Where the expression holds, for the next chunk of the stream; a path stroke (spec 1.7) is kept or
        dropped whole, as its first record decides."""
        env = Environment(self.header, records, self.offset, self.rngs)
        self.offset += len(records)
        value = broadcast(self.expression.evaluate(env), len(records))
        return self.whole.spread(records, value if value.dtype == bool else value != 0)

    def __call__(self, records: np.ndarray) -> np.ndarray:
        return compress(records, self.mask(records))


class Mapper:
    """Assign columns from expressions, optionally only where a condition holds.

    Parameters
    ----------
    header : Header
        Header of the input; :attr:`header` is that of the output, with any
        new columns (default types of the spec) and brushes added.
    assignments : sequence of str
        ``'NAME = EXPR'``, applied in order; later ones see earlier results.
    where : str, optional
        Only strokes where this holds are changed.
    seed : int

    Raises
    ------
    StrokeError
        'expression' for a bad expression; 'value' when a result breaks a
        value rule (negative size, NaN...), naming the stroke.
    """

    def __init__(self, header, assignments, *, where: str | None = None, seed: int = 0):
        if not assignments:
            raise StrokeError("usage", "give at least one assignment, e.g. 'size = size * 2'")
        self.input_header = header
        self.assignments = [parse_assignment(text, site=i + 1) for i, text in enumerate(assignments)]
        self.where = Expression(where, site=0) if where else None
        out = header.copy()
        known = set(header.names)
        for name, expression in self.assignments:
            for brush in sorted(expression.strings()):
                out.brush_index(brush, add=True)
            expression.check(out, extra_names=known)
            if name not in known:
                out.columns.append((name, default_type(name)))
                known.add(name)
        if self.where:
            self.where.check(out)
        out.validate()
        self.header = out
        self.rngs = Generators(seed)
        self.offset = 0

    def __call__(self, records: np.ndarray) -> np.ndarray:
        n = len(records)
        out = np.zeros(n, self.header.dtype)
        for name in self.input_header.names:
            out[name] = records[name]
        env = Environment(self.header, out, self.offset, self.rngs)
        mask = None
        if self.where is not None:
            value = broadcast(self.where.evaluate(env), n)
            mask = value if value.dtype == bool else value != 0
        for name, expression in self.assignments:
            value = broadcast(expression.evaluate(env), n).astype(np.float64)
            if mask is not None:
                value = np.where(mask, value, env.lookup(name))
            typ = self.header.column_type(name)
            if typ not in FLOAT_TYPES:
                value = self._to_integer(name, typ, value)
            out[name] = value
            env.set(name, out[name].astype(np.float64))
        assigned = {name for name, _ in self.assignments}
        if not assigned & {name for pair in PARTS for name in pair} and assigned & {"direction", "size"}:
            follow(out, records["direction"], records["size"])  # curvature parts turn and scale with a stroke
        try:
            check_values(out, self.header, self.offset)
        except StrokeError as exc:
            raise StrokeError(exc.code, f"{exc.message} (after strokes-map)") from None
        self.offset += n
        return out

    def _to_integer(self, name, typ, value):
        info = np.iinfo(TYPES[typ])
        rounded = np.rint(value)
        # float(info.max) + 1 is 2**bits exactly: for 64-bit types float(info.max) already rounds up to it
        bad = ~np.isfinite(rounded) | (rounded < info.min) | (rounded >= float(info.max) + 1)
        if bad.any():
            i = int(np.argmax(bad))
            raise StrokeError("value", f"stroke {self.offset + i}: {name} = {float(value[i])!r} does not fit the "
                                       f"column's type {typ}")
        return rounded.astype(TYPES[typ])
