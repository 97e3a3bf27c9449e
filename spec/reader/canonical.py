"""The canonical text of data-line floats (spec 3, "Exact numbers"), written from the spec's text alone: a
second writer's half, checked against the reference writer by tests/test_second_reader.py."""

from __future__ import annotations

import math

import numpy as np


def _exponent(x: float) -> int:
    """⌊log10 |x|⌋, exactly (log10 may be off by one next to a power of ten)."""
    e = math.floor(math.log10(abs(x)))
    if abs(x) < 10.0 ** e:
        e -= 1
    elif abs(x) >= 10.0 ** (e + 1):
        e += 1
    return e


def f32_text(x: np.float32) -> str:
    if x == 0:
        return "-0" if math.copysign(1.0, float(x)) < 0 else "0"
    value, e = float(x), _exponent(float(x))
    if -12 <= e <= 8:
        for p in range(max(1, e + 1), 10):
            text = "%.*g" % (p, value)
            if np.float32(float(text)) == x:
                return text
    return "%.*g" % (9, value)


def f64_text(x: float) -> str:
    if x == 0:
        return "-0" if math.copysign(1.0, x) < 0 else "0"
    mantissa, _, exp = repr(abs(x)).partition("e")
    whole, _, frac = mantissa.partition(".")
    digits = (whole + frac).lstrip("0").rstrip("0") or "0"
    e = _exponent(x)
    sign = "-" if x < 0 else ""
    if -4 <= e < len(digits):
        if e >= 0:
            body = digits.ljust(e + 1, "0")
            out = body[:e + 1] + ("." + body[e + 1:] if len(body) > e + 1 else "")
        else:
            out = "0." + "0" * (-e - 1) + digits
    else:
        out = digits[0] + ("." + digits[1:] if len(digits) > 1 else "") + f"e{'+' if e >= 0 else '-'}{abs(e):02d}"
    return sign + out
