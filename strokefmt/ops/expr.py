"""A small expression language over stroke columns, evaluated with numpy.

Used by ``strokes-select`` (keep strokes where an expression holds) and
``strokes-map`` (assign columns).  User text is parsed by the recursive
descent parser below into a tree of whitelisted operations; it is never
given to Python's ``eval``.

Grammar (lowest precedence first)::

    assignment := NAME '=' expr
    expr       := or
    or         := and ('or' and)*
    and        := not ('and' not)*
    not        := 'not' not | comparison
    comparison := sum (('==' | '!=' | '<' | '<=' | '>' | '>=') sum)*   # chained: a < b < c
    sum        := product (('+' | '-') product)*
    product    := unary (('*' | '/' | '//' | '%') unary)*
    unary      := ('-' | '+') unary | power
    power      := atom ('**' unary)?
    atom       := NUMBER | STRING | NAME | NAME '(' [expr (',' expr)*] ')' | '(' expr ')'

Names are columns, or the constants ``pi``, ``e``, ``width``, ``height``
(the canvas) and ``index`` (the stroke's position in the stream, from 0;
there is no stroke count, since a stream need not know it).  A string
literal stands for a brush: ``shape == "rect"``, ``shape = "cone"``.
Arithmetic is in float64; comparisons and ``and``/``or``/``not`` give
booleans; in arithmetic, true is 1.

Functions: ``abs sqrt exp log log10 sin cos tan asin acos atan atan2 hypot
floor ceil round min max clip where radians degrees sind cosd`` and, with a
seed, ``rand()`` (uniform in [0, 1)) and ``randn()`` (standard normal).
"""

from __future__ import annotations

import re

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.ops.expr_env import CONSTANTS

_TOKEN_RE = re.compile(r"""
    (?P<ws>\s+)
  | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<string>"[^"]*"|'[^']*')
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>\*\*|//|==|!=|<=|>=|[-+*/%<>(),=])
""", re.VERBOSE)

_KEYWORDS = {"and", "or", "not"}
_COMPARE = {"==": np.equal, "!=": np.not_equal, "<": np.less, "<=": np.less_equal,
            ">": np.greater, ">=": np.greater_equal}
_ARITH = {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.true_divide,
          "//": np.floor_divide, "%": np.mod, "**": np.power}


def _sind(x):
    return np.sin(np.radians(x))


def _cosd(x):
    return np.cos(np.radians(x))


#: name -> (function, minimum arguments, maximum arguments)
FUNCTIONS = {
    "abs": (np.abs, 1, 1), "sqrt": (np.sqrt, 1, 1), "exp": (np.exp, 1, 1), "log": (np.log, 1, 1),
    "log10": (np.log10, 1, 1), "sin": (np.sin, 1, 1), "cos": (np.cos, 1, 1), "tan": (np.tan, 1, 1),
    "asin": (np.arcsin, 1, 1), "acos": (np.arccos, 1, 1), "atan": (np.arctan, 1, 1),
    "atan2": (np.arctan2, 2, 2), "hypot": (np.hypot, 2, 2), "floor": (np.floor, 1, 1),
    "ceil": (np.ceil, 1, 1), "round": (np.round, 1, 1), "min": (np.minimum, 2, 2),
    "max": (np.maximum, 2, 2), "clip": (np.clip, 3, 3), "where": (np.where, 3, 3),
    "radians": (np.radians, 1, 1), "degrees": (np.degrees, 1, 1), "sind": (_sind, 1, 1),
    "cosd": (_cosd, 1, 1), "rand": (None, 0, 0), "randn": (None, 0, 0),
}
#: Names that stand for values of the stream rather than columns.
SPECIAL_NAMES = ("width", "height", "index")


#: An expression's size limits: its tree is walked recursively, and a user's text must not exhaust the stack.
MAX_TOKENS = 400
MAX_NESTING = 40


def _nesting(tokens) -> int:
    depth = deepest = 0
    for kind, value, _ in tokens:
        if value == "(":
            depth += 1
            deepest = max(deepest, depth)
        elif value == ")":
            depth -= 1
    return deepest


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.tokens = []
        pos = 0
        while pos < len(text):
            m = _TOKEN_RE.match(text, pos)
            if not m:
                self.fail(pos, f"unexpected character {text[pos]!r}")
            kind = m.lastgroup
            if kind != "ws":
                value = m.group()
                if kind == "name" and value in _KEYWORDS:
                    kind = "op"
                self.tokens.append((kind, value, pos))
            pos = m.end()
        self.tokens.append(("end", "", len(text)))
        self.i = 0
        if len(self.tokens) > MAX_TOKENS:
            self.fail(0, f"an expression may have at most {MAX_TOKENS} tokens, this one has {len(self.tokens)}")
        depth = max(_nesting(self.tokens), 0)
        if depth > MAX_NESTING:
            self.fail(0, f"brackets nested {depth} deep; at most {MAX_NESTING}")

    def fail(self, pos, message):
        text = self.text if len(self.text) <= 80 else self.text[max(0, pos - 30):pos + 30]
        where = "" if text is self.text else " (near here)"
        raise StrokeError("expression", f"in {text!r}{where} at column {pos + 1}: {message}")

    def peek(self):
        return self.tokens[self.i]

    def take(self, value=None):
        tok = self.tokens[self.i]
        if value is not None and tok[1] != value:
            self.fail(tok[2], f"expected {value!r}, found {tok[1] or 'the end'!r}")
        self.i += 1
        return tok

    def at(self, *values):
        kind, value, _ = self.peek()
        return kind == "op" and value in values

    def parse_expression(self):
        node = self.or_()
        kind, value, pos = self.peek()
        if kind != "end":
            self.fail(pos, f"unexpected {value!r}")
        return node

    def parse_assignment(self):
        kind, name, pos = self.take()
        if kind != "name":
            self.fail(pos, "an assignment starts with a column name ('size = size * 2')")
        self.take("=")
        return name, self.parse_expression()

    def or_(self):
        node = self.and_()
        while self.at("or"):
            self.take()
            node = ("or", node, self.and_())
        return node

    def and_(self):
        node = self.not_()
        while self.at("and"):
            self.take()
            node = ("and", node, self.not_())
        return node

    def not_(self):
        if self.at("not"):
            self.take()
            return ("not", self.not_())
        return self.comparison()

    def comparison(self):
        node = self.sum_()
        terms = []
        left = node
        while self.at(*_COMPARE):
            op = self.take()[1]
            right = self.sum_()
            terms.append(("cmp", op, left, right))
            left = right
        if not terms:
            return node
        node = terms[0]
        for term in terms[1:]:
            node = ("and", node, term)
        return node

    def sum_(self):
        node = self.product()
        while self.at("+", "-"):
            op = self.take()[1]
            node = ("arith", op, node, self.product())
        return node

    def product(self):
        node = self.unary()
        while self.at("*", "/", "//", "%"):
            op = self.take()[1]
            node = ("arith", op, node, self.unary())
        return node

    def unary(self):
        if self.at("-"):
            self.take()
            return ("neg", self.unary())
        if self.at("+"):
            self.take()
            return self.unary()
        return self.power()

    def power(self):
        node = self.atom()
        if self.at("**"):
            self.take()
            node = ("arith", "**", node, self.unary())
        return node

    def atom(self):
        kind, value, pos = self.take()
        if kind == "number":
            return ("num", float(value))
        if kind == "string":
            return ("str", value[1:-1], pos)
        if kind == "name":
            if self.at("("):
                if value not in FUNCTIONS:
                    self.fail(pos, f"unknown function {value!r} (functions: {', '.join(sorted(FUNCTIONS))})")
                self.take("(")
                args = []
                if not self.at(")"):
                    args.append(self.or_())
                    while self.at(","):
                        self.take()
                        args.append(self.or_())
                self.take(")")
                _, lo, hi = FUNCTIONS[value]
                if not lo <= len(args) <= hi:
                    want = lo if lo == hi else f"{lo} to {hi}"
                    self.fail(pos, f"{value}() takes {want} argument(s), not {len(args)}")
                return ("call", value, args, pos)
            return ("name", value, pos)
        if kind == "op" and value == "(":
            node = self.or_()
            self.take(")")
            return node
        self.fail(pos, f"expected a value, found {value or 'the end'!r}")


class Expression:
    """A parsed expression, ready to evaluate on chunks of strokes.

    Parameters
    ----------
    text : str
        The expression (see the module docstring for the language).
    """

    def __init__(self, text: str, _tree=None, site: int = 0):
        self.text = text
        self.site = site  # tells apart the rand() calls of several expressions
        self.tree = _Parser(text).parse_expression() if _tree is None else _tree

    def names(self) -> set:
        """Column and special names the expression reads."""
        found = set()

        def walk(node):
            tag = node[0]
            if tag == "name":
                if node[1] not in CONSTANTS:
                    found.add(node[1])
            elif tag == "call":
                for arg in node[2]:
                    walk(arg)
            else:
                for child in node[1:]:
                    if isinstance(child, tuple):
                        walk(child)
        walk(self.tree)
        return found

    def strings(self) -> set:
        """String literals (brush names) the expression uses."""
        found = set()

        def walk(node):
            if node[0] == "str":
                found.add(node[1])
            for child in node[1:]:
                if isinstance(child, tuple):
                    walk(child)
                elif isinstance(child, list):
                    for c in child:
                        walk(c)
        walk(self.tree)
        return found

    def check(self, header, extra_names=()) -> None:
        """Raise 'expression' if a name is neither a column nor a known name."""
        allowed = set(header.names) | set(SPECIAL_NAMES) | set(extra_names)
        for name in sorted(self.names()):
            if name not in allowed:
                raise StrokeError("expression", f"in {self.text!r}: unknown name {name!r} (columns: "
                                                f"{', '.join(header.names)}; also {', '.join(SPECIAL_NAMES)})")
        for s in self.strings():
            if s not in header.brush_names:
                raise StrokeError("expression", f"in {self.text!r}: brush {s!r} is not in the brush table "
                                                f"({', '.join(header.brush_names)})")

    def evaluate(self, env):
        """Value of the expression for every stroke of ``env``'s chunk (a strokefmt.ops.expr_env.Environment)."""
        with np.errstate(all="ignore"):
            return self._eval(self.tree, env)

    def _eval(self, node, env):
        tag = node[0]
        if tag == "num":
            return node[1]
        if tag == "str":
            return float(env.header.brush_index(node[1]))
        if tag == "name":
            return env.lookup(node[1])
        if tag == "neg":
            return np.negative(_numeric(self._eval(node[1], env)))
        if tag == "arith":
            return _ARITH[node[1]](_numeric(self._eval(node[2], env)), _numeric(self._eval(node[3], env)))
        if tag == "cmp":
            return _COMPARE[node[1]](_numeric(self._eval(node[2], env)), _numeric(self._eval(node[3], env)))
        if tag == "and":
            return np.logical_and(_truth(self._eval(node[1], env)), _truth(self._eval(node[2], env)))
        if tag == "or":
            return np.logical_or(_truth(self._eval(node[1], env)), _truth(self._eval(node[2], env)))
        if tag == "not":
            return np.logical_not(_truth(self._eval(node[1], env)))
        if tag == "call":
            name, args = node[1], node[2]
            if name in ("rand", "randn"):
                return env.random(name, (self.site, node[3]))
            values = [self._eval(a, env) for a in args]
            if name == "where":
                return np.where(_truth(values[0]), _numeric(values[1]), _numeric(values[2]))
            return FUNCTIONS[name][0](*(_numeric(v) for v in values))
        raise AssertionError(tag)


def _numeric(value):
    if isinstance(value, np.ndarray) and value.dtype == bool:
        return value.astype(np.float64)
    return value


def _truth(value):
    if isinstance(value, np.ndarray):
        return value if value.dtype == bool else value != 0
    return bool(value)


def parse_assignment(text: str, site: int = 0):
    """Parse ``'NAME = EXPR'`` into ``(name, Expression)``."""
    parser = _Parser(text)
    name, tree = parser.parse_assignment()
    return name, Expression(text, tree, site)


def broadcast(value, n: int) -> np.ndarray:
    """An expression's value as an array of ``n`` strokes."""
    arr = np.asarray(value)
    if arr.dtype == bool:
        arr = arr.astype(np.float64)
    return np.broadcast_to(arr, (n,)) if arr.ndim == 0 else arr

