"""JSON as the stroke format writes and reads it (spec 2.1, 3, 12): canonical output, numbers that are finite,
nesting that is bounded.  It depends on nothing else of strokefmt, so the schema and the value rules both use it.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np

#: Integral floats below this magnitude are written as integers (spec 2.1): 640.0 is written 640.
INTEGRAL_LIMIT = 2 ** 53
#: Deepest nesting of arrays and objects a header's JSON may have (spec 12): Python's parser recurses per level.
MAX_JSON_DEPTH = 64
_JSON_STRING = re.compile(r'"(?:[^"\\]|\\.)*"')


def read_json(text: str, depth: int = MAX_JSON_DEPTH):
    """A JSON value of a header (spec 2.1, 3): numbers finite binary64 values, no NaN or Infinity, no member
    name twice in an object, nesting at most ``depth`` deep, strings of Unicode characters (no lone surrogate).

    ``depth`` is the binary header's limit less the levels above the value there: a text header's values are
    held to the limit of the binary header that encodes them (spec 7).

    Raises
    ------
    ValueError
        With what is wrong.
    """
    outside = _JSON_STRING.sub("", text)
    if outside.count("[") + outside.count("{") > depth:
        levels = np.cumsum(_depth_steps(outside))
        if levels.size and levels.max() > depth:
            raise ValueError(f"arrays and objects nested more than {depth} deep"
                             + (f" here ({MAX_JSON_DEPTH} in a binary header)" if depth != MAX_JSON_DEPTH else ""))
    value = json.loads(text, parse_float=_finite_float, parse_int=_binary64_int, parse_constant=_reject_constant,
                       object_pairs_hook=_unique_members)
    _check_strings(value)
    return value


def _unique_members(pairs) -> dict:
    out = dict(pairs)
    if len(out) != len(pairs):
        seen = set()
        twice = next(k for k, _ in pairs if k in seen or seen.add(k))
        raise ValueError(f"member {twice!r} appears twice in an object")
    return out


def _binary64_int(text: str):
    """An integer literal as the number every JSON reader agrees on: exact below 2**53, else the nearest
    binary64 (spec 2.1: a header's numbers are binary64 values)."""
    value = int(text)
    if abs(value) < INTEGRAL_LIMIT:
        return value
    return _finite_float(text)


def _check_strings(value) -> None:
    """Refuse a string (or key) holding a lone surrogate (``"\\ud800"``): JSON's syntax lets it through, but it
    is no Unicode character, and no UTF-8 writer can write it back."""
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError as exc:
            bad = value[exc.start]
            raise ValueError(f"a lone surrogate \\u{ord(bad):04x} is not a Unicode character") from None
    elif isinstance(value, dict):
        for key, item in value.items():
            _check_strings(key)
            _check_strings(item)
    elif isinstance(value, list):
        for item in value:
            _check_strings(item)


def _depth_steps(text: str) -> np.ndarray:
    codes = np.frombuffer(text.encode("utf-8", "replace"), np.uint8)
    return ((codes == 91) | (codes == 123)).astype(np.int16) - ((codes == 93) | (codes == 125)).astype(np.int16)


def finite_number(value) -> bool:
    """Whether ``value`` is a JSON number (not a bool) that is finite as a float (an integer of 400 digits is
    not: it has no float)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def shown(value) -> str:
    """``repr(value)``, an integer of many digits cut to its first ones (so an error stays one short line)."""
    text = repr(value)
    return text if len(text) <= 24 else f"{text[:12]}... ({len(text)} characters)"


def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text} is beyond the range of a float")
    return value


def _reject_constant(name):
    raise ValueError(f"{name} is not allowed")


def tidy_number(value):
    """``value`` as an int if it is a whole number below :data:`INTEGRAL_LIMIT` (so 640.0 is written 640)."""
    if isinstance(value, float) and value.is_integer() and abs(value) < INTEGRAL_LIMIT:
        return int(value)
    return value


def canonical_json(obj) -> str:
    """JSON as the spec's canonical form (2.1): no spaces, UTF-8, integral numbers below 2**53 as integers,
    other numbers in their shortest form."""
    return json.dumps(_integral_as_int(obj), separators=(",", ":"), ensure_ascii=False, allow_nan=False)


def _integral_as_int(obj):
    if isinstance(obj, int) and not isinstance(obj, bool) and abs(obj) >= INTEGRAL_LIMIT:
        obj = float(obj)  # a header's numbers are binary64 values (spec 2.1)
    if isinstance(obj, float):
        return tidy_number(obj)
    if isinstance(obj, dict):
        return {k: _integral_as_int(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_integral_as_int(v) for v in obj]
    return obj
