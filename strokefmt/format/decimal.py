"""Exact decimal numbers for the text encoding (spec 3, "Exact numbers"): the fewest digits that give a float
back, and a vectorised reader of plain decimals that rounds as a correct ``strtod`` does.
"""

from __future__ import annotations

import re

import numpy as np


def float32_precisions(values: np.ndarray) -> np.ndarray:
    """Fewest significant digits (1..9) that give each float32 back exactly.

    A candidate with ``p`` digits is the integer ``m = rint(x * 10**k)``,
    ``k = p - 1 - floor(log10|x|)``.  For ``0 <= k <= 12`` the product is
    exact in float64 (24 + 28 bits), so ``m`` is the correctly rounded
    decimal that ``'%.*g'`` prints, and ``m / 10**k`` is the float64 a reader
    gets from that decimal; the candidate is kept if that float64 rounds to
    ``x`` as float32.  Values outside that range get 9 digits, which always
    suffice for float32.
    """
    x32 = np.asarray(values, dtype=np.float32)
    x = x32.astype(np.float64)
    p = np.full(x.shape, 9, dtype=np.int64)
    ax = np.abs(x)
    nonzero = ax > 0
    p[~nonzero] = 1
    with np.errstate(divide="ignore"):
        e = np.where(nonzero, np.floor(np.log10(np.where(nonzero, ax, 1.0))), 0.0)
    # log10 may be off by one just below a power of ten; correct it exactly.
    e = np.where(nonzero & (ax < 10.0 ** e), e - 1, e)
    e = np.where(nonzero & (ax >= 10.0 ** (e + 1)), e + 1, e)
    searchable = nonzero & (e >= -12) & (e <= 8)
    idx = np.flatnonzero(searchable)
    if idx.size:
        xs, es, target = x[idx], e[idx], x32[idx]
        lo = np.maximum(1, es + 1).astype(np.int64)  # k = p - 1 - e must be >= 0
        hi = np.minimum(9, es + 13).astype(np.int64)  # and <= 12
        ok_hi = _roundtrips(xs, es, hi, target)
        # binary search for the smallest p in [lo, hi] that round-trips, where hi does (9 always does: only
        # tiny values, hi < 9, can fail, and they are printed and read back below)
        lo_b, hi_b = np.where(ok_hi, lo, 9), np.where(ok_hi, hi, 9)
        for _ in range(4):
            active = lo_b < hi_b
            if not active.any():
                break
            mid = (lo_b + hi_b) // 2
            ok = _roundtrips(xs, es, mid, target) & active
            hi_b = np.where(ok, mid, hi_b)
            lo_b = np.where(active & ~ok, mid + 1, lo_b)
        # past k = 12 the scaled test is inexact: where [lo, hi] held no answer, print and read back
        for j in np.flatnonzero(~ok_hi):
            hi_b[j] = next((q for q in range(int(hi[j]) + 1, 10)
                            if np.float32(float("%.*g" % (q, xs[j]))) == target[j]), 9)
        p[idx] = hi_b
    return p


def format_float64(value: float) -> str:
    """The shortest decimal that gives ``value`` back (Python's ``repr`` digits), laid out as C's ``%g`` lays
    out a number of that many digits: ``12345678``, ``0.30000000000000004``, ``1e+02``, ``-2.5e-300``.

    ``'%.*g'`` with repr's digit count is not enough: at a tie (2**-24 is
    ...0625 exactly) printf rounds to even, and the even neighbour need
    not give the value back.
    """
    text = repr(float(value))
    sign = "-" if text.startswith("-") else ""
    mantissa, _, exp = text.lstrip("-").partition("e")
    whole, _, frac = mantissa.partition(".")
    digits = (whole + frac).lstrip("0")
    exponent = (int(exp) if exp else 0) + len(whole) - 1 - (len(whole + frac) - len((whole + frac).lstrip("0")))
    digits = digits.rstrip("0")
    if not digits:
        return sign + "0"
    p = len(digits)
    if -4 <= exponent < max(p, 1):
        if exponent >= 0:
            body = digits.ljust(exponent + 1, "0")
            out = body[:exponent + 1] + ("." + body[exponent + 1:] if len(body) > exponent + 1 else "")
        else:
            out = "0." + "0" * (-exponent - 1) + digits
    else:
        out = digits[0] + ("." + digits[1:] if p > 1 else "") + f"e{'+' if exponent >= 0 else '-'}{abs(exponent):02d}"
    return sign + out


def _roundtrips(x, e, p, target):
    k = (p - 1 - e).astype(np.float64)
    scale = 10.0 ** k
    m = np.rint(x * scale)
    return (m / scale).astype(np.float32) == target


_SPACE = np.zeros(256, bool)
_SPACE[[9, 10, 13, 32]] = True
_POW10 = 10.0 ** np.arange(23)


def tokenize(buf: np.ndarray):
    """Start and end offsets of the white-space separated tokens of ``buf`` (uint8)."""
    space = _SPACE[buf]
    edge = np.diff(np.concatenate(([True], space, [True])).view(np.int8))
    return np.flatnonzero(edge == -1), np.flatnonzero(edge == 1)


def parse_decimals(buf: np.ndarray, starts: np.ndarray, ends: np.ndarray):
    """Values of plain decimal tokens, computed exactly without Python floats.

    A token ``-?digits[.digits]`` with at most 15 digits is the integer ``m``
    of its digits over ``10**f`` (``f`` digits after the point).  ``m`` is
    summed from exact terms ``d * 10**k`` in float64 (every partial sum is an
    integer below 2**53), and ``m / 10**f`` is one correctly rounded
    division: the float64 a correctly rounding ``strtod`` gives, which the
    writer's precision check (:func:`float32_precisions`) relies on.

    Returns
    -------
    values : float64 array, one per token
    plain : bool array, which tokens were of that form (the others need
        another parser: exponents, ``inf``, names, long integers)
    fraction : bool array, which plain tokens had a decimal point
    """
    n = len(starts)
    if n == 0:
        return np.zeros(0), np.zeros(0, bool), np.zeros(0, bool)
    # Work on the whole buffer: white space holds no digits, so sums from one token's start to the
    # next token's start are sums over the token.
    lo, hi = int(starts[0]), int(ends[-1])
    chars = buf[lo:hi]
    starts, ends = starts - lo, ends - lo
    d = chars - np.uint8(48)
    digit = d < 10
    digits_so_far = np.cumsum(digit, dtype=np.int32)
    total = digits_so_far[ends - 1]
    before = np.zeros(n, np.int32)
    before[1:] = total[:-1]
    first = starts > 0
    before[first] = digits_so_far[starts[first] - 1]
    ndigits = total - before
    # per char: digits of its token to its right (forward fill of the token's total)
    step = np.zeros(len(chars), np.int32)
    step[starts[1:]] = np.diff(total)
    step[0] = total[0]
    after = np.cumsum(step, dtype=np.int32)
    after -= digits_so_far
    np.minimum(after, 22, out=after)
    np.maximum(after, 0, out=after)
    terms = _POW10[after]
    terms *= d
    terms[~digit] = 0.0
    m = np.add.reduceat(terms, starts)
    # the points: few, so find their tokens by search rather than by a pass over every char
    dots = np.flatnonzero(chars == 46)
    token_of_dot = np.searchsorted(starts, dots, side="right") - 1
    ndots = np.bincount(token_of_dot, minlength=n)
    frac = np.zeros(n, np.int32)
    frac[token_of_dot] = after[dots]
    negative = chars[starts] == 45
    lengths = ends - starts
    plain = (ndigits + ndots + negative == lengths) & (ndots <= 1) & (ndigits >= 1) & (ndigits <= 15)
    values = m / _POW10[frac]
    np.negative(values, out=values, where=negative)
    return values, plain, ndots == 1


def parse_numbers(tokens: np.ndarray, dtype) -> np.ndarray:
    """Parse an array of byte-string tokens into ``dtype``, exactly.

    Raises
    ------
    ValueError
        If a token is not a number (or, for an integer dtype, not an integer).
    """
    dtype = np.dtype(dtype)
    items = [bytes(t) for t in tokens]
    buf = np.frombuffer(b" ".join(items) + b" ", np.uint8)
    starts, ends = tokenize(buf)
    if len(starts) != len(items):
        raise ValueError("empty or blank token")
    values, plain, fraction = parse_decimals(buf, starts, ends)
    return finish_numbers(values, plain, fraction, items, dtype)


def finish_numbers(values, plain, fraction, items, dtype: np.dtype) -> np.ndarray:
    """Cast parsed values to ``dtype``, parsing the tokens that were not plain.

    ``items`` gives the token bytes by index (a list, or a callable).
    """
    get = items if callable(items) else items.__getitem__
    if dtype.kind in "iu":
        bad = fraction & plain
        if bad.any():
            raise ValueError(f"{get(int(np.argmax(bad)))!r} is not an integer")
        safe = np.where(plain, values, 0.0)
        lo, hi = (0.0, 2.0 ** 64) if dtype == np.uint64 else (-(2.0 ** 63), 2.0 ** 63)
        out_of_range = (safe < lo) | (safe >= hi)  # the cast would wrap: -5 into u64 is 2**64 - 5
        if out_of_range.any():
            raise OverflowError(f"{get(int(np.argmax(out_of_range))).decode(errors='replace')} does not fit {dtype}")
        out = safe.astype(np.int64) if dtype != np.uint64 else safe.astype(np.uint64)
        for i in np.flatnonzero(~plain):
            out[i] = int(_checked(get(i), INTEGER))
        return out
    out = values.astype(dtype)
    rest = np.flatnonzero(~plain)
    if len(rest):
        out[rest] = np.array([float(_checked(get(i), FLOAT)) for i in rest], np.float64).astype(dtype)
    return out


#: The number syntax of the text encoding (spec 3): Python's int() and float() take more than it does
#: (underscores as in ``1_000``, digits of other scripts as in ``１``), so tokens are matched first.
#: ``nan`` and ``inf`` are numbers here, refused afterwards as values that are not finite.
INTEGER = re.compile(rb"[+-]?[0-9]+")
FLOAT = re.compile(rb"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:nan|inf|infinity)", re.IGNORECASE)


def _checked(token: bytes, pattern) -> bytes:
    if not pattern.fullmatch(token):
        raise ValueError(f"{token!r} is not a number")
    return token
