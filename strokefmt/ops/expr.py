"""A small expression language over stroke columns, evaluated with numpy.

Used by ``strokes-select`` (keep strokes where an expression holds) and
``strokes-map`` (assign columns).  User text is parsed by Python's own
parser (``ast``, its expression grammar) and translated into a tree of
whitelisted operations: any other node (attributes, subscripts, lambdas,
comprehensions, keywords) is refused by name and column.  Nothing is given
to Python's ``eval``.

The language, a subset of Python's expressions (lowest precedence first)::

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

import ast
import keyword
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


#: Python's operators that are this language's (the rest of Python's grammar is refused by name).
_BINARY = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.FloorDiv: "//", ast.Mod: "%", ast.Pow: "**"}
_COMPARISON = {ast.Eq: "==", ast.NotEq: "!=", ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}
_NUMBER_RE = re.compile(r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_VALUE_TOKENS = {"number", "string", "name"}


class _Parser:
    """The text, scanned into tokens (for its characters, its size limits and the words of its errors), then
    parsed by Python's own parser (``ast``) and translated, node type by node type from a whitelist, into the
    tree :class:`Expression` evaluates."""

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
        if len(self.tokens) + 1 > MAX_TOKENS:
            self.fail(0, f"an expression may have at most {MAX_TOKENS} tokens, this one has {len(self.tokens) + 1}")
        depth = max(_nesting(self.tokens), 0)
        if depth > MAX_NESTING:
            self.fail(0, f"brackets nested {depth} deep; at most {MAX_NESTING}")
        self.source, self.renamed = self._unkeyworded()

    def _unkeyworded(self):
        """The text with column names that are Python keywords (``class``) replaced by names of the same length
        that no column can have (a capital first), so that Python parses it with the same columns."""
        source, stand_ins = list(self.text), {}
        for kind, value, pos in self.tokens:
            if kind == "name" and keyword.iskeyword(value) and value not in _KEYWORDS and value.islower():
                stand_in = stand_ins.setdefault(value, "K" * (len(value) - 1) + str(len(stand_ins)))
                source[pos:pos + len(value)] = stand_in
        return "".join(source), {v: k for k, v in stand_ins.items()}

    def fail(self, pos, message):
        text = self.text if len(self.text) <= 80 else self.text[max(0, pos - 30):pos + 30]
        where = "" if text is self.text else " (near here)"
        raise StrokeError("expression", f"in {text!r}{where} at column {pos + 1}: {message}")

    def _syntax(self, exc: SyntaxError):
        """Python's syntax error in this language's words, at the token it points to."""
        offset = (exc.offset or 0) - 1
        if "was never closed" in (exc.msg or ""):
            self.fail(len(self.text), "expected ')', found 'the end'")
        at = next((i for i, t in enumerate(self.tokens) if t[2] >= offset), None) if offset >= 0 else None
        if at is None:
            self.fail(len(self.text), "expected a value, found 'the end'")
        kind, value, pos = self.tokens[at]
        before = self.tokens[at - 1] if at else None
        if before is not None and (before[0] in _VALUE_TOKENS or before[1] == ")") and (kind in _VALUE_TOKENS
                                                                                        or value in ("(", ")")):
            self.fail(pos, f"unexpected {value!r}")
        self.fail(pos, f"expected a value, found {value!r}")

    def _parse(self, mode: str):
        try:
            return ast.parse(self.source, mode=mode)
        except SyntaxError as exc:
            if mode == "exec":
                raise
            self._syntax(exc)

    def parse_expression(self):
        return self.node(self._parse("eval").body)

    def parse_assignment(self):
        kind, _, pos = self.tokens[0] if self.tokens else ("end", "", 0)
        try:
            module = self._parse("exec")
        except SyntaxError as exc:
            if kind != "name" or "assign" in (exc.msg or ""):
                self.fail(pos, "an assignment starts with a column name ('size = size * 2')")
            self._syntax(exc)
        statement = module.body[0] if len(module.body) == 1 else None
        if not (isinstance(statement, ast.Assign) and len(statement.targets) == 1
                and isinstance(statement.targets[0], ast.Name)):
            self.fail(pos, "an assignment starts with a column name ('size = size * 2')")
        target = statement.targets[0].id
        return self.renamed.get(target, target), self.node(statement.value)

    def node(self, n):
        """The evaluator's tree of an ``ast`` node; any node type not listed here is refused."""
        pos = getattr(n, "col_offset", 0)
        if isinstance(n, ast.Constant) and isinstance(n.value, (int, float)) and not isinstance(n.value, bool):
            if not _NUMBER_RE.fullmatch(ast.get_source_segment(self.text, n) or ""):
                self.fail(pos, "numbers are written 12, 0.5 or 1e-3")
            return ("num", float(n.value))
        if isinstance(n, ast.Constant) and isinstance(n.value, str):
            return ("str", n.value, pos)
        if isinstance(n, ast.Name):
            return ("name", self.renamed.get(n.id, n.id), pos)
        if isinstance(n, ast.UnaryOp) and isinstance(n.op, (ast.USub, ast.UAdd, ast.Not)):
            inner = self.node(n.operand)
            return inner if isinstance(n.op, ast.UAdd) else ("neg" if isinstance(n.op, ast.USub) else "not", inner)
        if isinstance(n, ast.BinOp) and type(n.op) in _BINARY:
            return ("arith", _BINARY[type(n.op)], self.node(n.left), self.node(n.right))
        if isinstance(n, ast.BoolOp):
            tag, values = ("and" if isinstance(n.op, ast.And) else "or"), [self.node(v) for v in n.values]
            tree = values[0]
            for value in values[1:]:
                tree = (tag, tree, value)
            return tree
        if isinstance(n, ast.Compare) and all(type(op) in _COMPARISON for op in n.ops):
            operands = [self.node(v) for v in [n.left, *n.comparators]]
            terms = [("cmp", _COMPARISON[type(op)], a, b) for op, a, b in zip(n.ops, operands, operands[1:])]
            tree = terms[0]
            for term in terms[1:]:  # a < b < c: a < b and b < c
                tree = ("and", tree, term)
            return tree
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and not n.keywords:
            return self._call(n, pos)
        what = type(n).__name__
        self.fail(pos, f"{ast.get_source_segment(self.text, n) or what!r} is not part of the language ({what})")

    def _call(self, n, pos):
        name = n.func.id
        if name not in FUNCTIONS:
            self.fail(pos, f"unknown function {name!r} (functions: {', '.join(sorted(FUNCTIONS))})")
        if any(isinstance(a, ast.Starred) for a in n.args):
            self.fail(pos, f"{name}() takes its arguments one by one")
        _, lo, hi = FUNCTIONS[name]
        if not lo <= len(n.args) <= hi:
            want = lo if lo == hi else f"{lo} to {hi}"
            self.fail(pos, f"{name}() takes {want} argument(s), not {len(n.args)}")
        return ("call", name, [self.node(a) for a in n.args], pos)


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

