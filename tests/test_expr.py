"""The expression language of strokes-select and strokes-map."""

import numpy as np
import pytest
from conftest import make_painting

from strokefmt import StrokeError
from strokefmt.ops.expr import Expression, parse_assignment
from strokefmt.ops.expr_env import Environment, Generators


def evaluate(text, painting, offset=0):
    e = Expression(text)
    e.check(painting.header)
    return e.evaluate(Environment(painting.header, painting.strokes, offset, Generators(0)))


@pytest.fixture
def p():
    q = make_painting(6, extra=("class",))
    q.strokes["size"] = [1, 2, 3, 4, 5, 6]
    q.strokes["class"] = [0, 1, 2, 2, 3, 1]
    q.strokes["shape"] = [0, 2, 2, 7, 0, 1]
    return q


@pytest.mark.parametrize("text, expected", [
    ("size > 3", [0, 0, 0, 1, 1, 1]),
    ("size >= 2 and size < 5", [0, 1, 1, 1, 0, 0]),
    ("2 <= size < 5", [0, 1, 1, 1, 0, 0]),
    ("not (size == 3)", [1, 1, 0, 1, 1, 1]),
    ("class == 2 or class == 3", [0, 0, 1, 1, 1, 0]),
    ('shape == "rect"', [0, 1, 1, 0, 0, 0]),
    ('shape != "circle" and class > 0', [0, 1, 1, 1, 0, 1]),
    ("index % 2 == 0", [1, 0, 1, 0, 1, 0]),
    ("size * 2 - 1 > 6", [0, 0, 0, 1, 1, 1]),
])
def test_boolean_expressions(p, text, expected):
    assert evaluate(text, p).astype(int).tolist() == expected


@pytest.mark.parametrize("text, expected", [
    ("size ** 2", [1, 4, 9, 16, 25, 36]),
    ("-size + 10", [9, 8, 7, 6, 5, 4]),
    ("2 ** -1 * size", [0.5, 1, 1.5, 2, 2.5, 3]),
    ("size // 4 + size % 4 / 10", [0.1, 0.2, 0.3, 1.0, 1.1, 1.2]),
    ("max(size, 3.5)", [3.5, 3.5, 3.5, 4, 5, 6]),
    ("clip(size, 2, 4)", [2, 2, 3, 4, 4, 4]),
    ("where(class == 1, 100, size)", [1, 100, 3, 4, 5, 100]),
    ("sqrt(size * size)", [1, 2, 3, 4, 5, 6]),
    ("round(size / 4)", [0, 0, 1, 1, 1, 2]),
    ("cosd(60) * 2 + sind(90)", [2] * 6),
    ("(size > 3) * 10", [0, 0, 0, 10, 10, 10]),
    ("width / 640 + height / 400 + pi - pi", [2] * 6),
])
def test_arithmetic(p, text, expected):
    value = np.broadcast_to(evaluate(text, p), (6,))
    assert np.allclose(value, expected)


def test_index_counts_from_the_chunk_offset(p):
    assert evaluate("index", p, offset=100).tolist() == [100, 101, 102, 103, 104, 105]


@pytest.mark.parametrize("text, message", [
    ("size >", "at column 7: expected a value, found 'the end'"),
    ("size > > 2", "at column 8: expected a value, found '>'"),
    ("(size", "expected ')', found 'the end'"),
    ("size $ 2", "at column 6: unexpected character '$'"),
    ("sise > 2", "unknown name 'sise'"),
    ("foo(size)", "unknown function 'foo'"),
    ("max(size)", "max() takes 2 argument(s), not 1"),
    ('shape == "watercolour"', "brush 'watercolour' is not in the brush table"),
    ("size 2", "unexpected '2'"),
    ("__import__('os')", "unknown function '__import__'"),
    ("size.__class__", "unexpected character '.'"),
    # Python's grammar beyond the language, refused by name and column
    ("size[0] > 1", "at column 5: unexpected character '['"),
    ("(lambda: 1)()", "at column 8: unexpected character ':'"),
    ("size if size > 1 else 0", "at column 6: unexpected 'if'"),
    ("size in (1, 2)", "at column 6: unexpected 'in'"),
    ("(1, 2) < size", "at column 1: '(1, 2)' is not part of the language (Tuple)"),
    ("max(size, x=1)", "at column 1: 'max(size, x=1)' is not part of the language (Call)"),
    ("0x10 > size", "at column 1: numbers are written 12, 0.5 or 1e-3"),
    ("1_000 > size", "at column 1: numbers are written 12, 0.5 or 1e-3"),
    ("True", "at column 1: 'True' is not part of the language (Constant)"),
])
def test_errors_are_clear(p, text, message):
    with pytest.raises(StrokeError) as info:
        evaluate(text, p)
    assert info.value.code == "expression"
    assert message in str(info.value)


def test_keyword_columns_and_long_chains(p):
    # class is a Python keyword and a standard column; and/or chains fold left as before
    assert evaluate("class == 1 and size > 1 and not size > 5", p).astype(int).tolist() == [0, 1, 0, 0, 0, 0]
    assert evaluate("class == 0 or class == 3 or 1 < size < 3", p).astype(int).tolist() == [1, 1, 0, 0, 1, 0]
    name, e = parse_assignment("class = class + 1")
    assert name == "class" and e.names() == {"class"}


def test_assignment_parses():
    name, e = parse_assignment("bend = 1.6")
    assert name == "bend" and e.evaluate(None) == 1.6
    with pytest.raises(StrokeError, match="an assignment starts with a column name"):
        parse_assignment("1 = size")


def test_rand_does_not_depend_on_chunking(p):
    big = make_painting(1000)
    e = Expression("rand() + randn()", site=3)
    whole = e.evaluate(Environment(big.header, big.strokes, 0, Generators(9)))
    gens = Generators(9)
    parts = [e.evaluate(Environment(big.header, big.strokes[a:b], a, gens)) for a, b in ((0, 10), (10, 700),
                                                                                           (700, 1000))]
    assert np.array_equal(whole, np.concatenate(parts))
    assert 0.3 < np.mean(np.asarray(Expression("rand()").evaluate(
        Environment(big.header, big.strokes, 0, Generators(1))))) < 0.7
