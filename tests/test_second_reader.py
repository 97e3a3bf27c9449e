"""The second reader (spec/reader/strokes_reader.py), written from spec/FORMAT.md alone, agrees with the suite
and with the reference reader (issue 28): where it needed a look at the project's code, the spec was missing a
sentence."""

import ast
import random
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "spec" / "reader"))

import run_suite  # noqa: E402
from strokes_reader import FormatError, read  # noqa: E402

from strokefmt import decode  # noqa: E402
from strokefmt.format.errors import StrokeError  # noqa: E402


def test_it_agrees_with_every_file_of_the_suite():
    assert run_suite.disagreements() == []
    assert sum(1 for _ in run_suite.expectations()) >= 170


def test_it_imports_nothing_of_strokefmt():
    tree = ast.parse((ROOT / "spec" / "reader" / "strokes_reader.py").read_text())
    modules = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    modules |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert modules == {"__future__", "json", "math", "re", "struct", "numpy"}


def _mutated(rng, data: bytes) -> bytes:
    d = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        if not d:
            break
        k, op = rng.randrange(len(d)), rng.random()
        if op < 0.4:
            d[k] = rng.randrange(256)
        elif op < 0.6:
            del d[k:k + rng.randint(1, 8)]
        elif op < 0.8:
            d[k:k] = bytes([rng.choice(b"0123456789.-e#\n \t[]{}\",:")])
        else:
            del d[k:]
    return bytes(d)


@pytest.mark.parametrize("seed", range(4))
def test_it_agrees_with_the_reference_reader_on_damaged_files(seed):
    # which fault a stream of several is reported by may differ (spec 9): valid or not, and what it holds,
    # may not
    rng = random.Random(seed)
    files = sorted(p for p in (ROOT / "spec" / "conformance" / "valid").iterdir() if p.stat().st_size < 100_000)
    for _ in range(300):
        data = _mutated(rng, rng.choice(files).read_bytes())
        try:
            reference = decode(data)[1].tobytes()
        except StrokeError:
            reference = None
        try:
            second = read(data)[1].tobytes()
        except FormatError:
            second = None
        assert reference == second, data[:200]


def _one_value_changed(rng, data: bytes) -> bytes:
    """One digit of a text file changed to another (past its first line), or one bit of a binary file's second
    half flipped: one fault at most, and most such files are still valid."""
    d = bytearray(data)
    if data.startswith(b"\x89STK"):
        d[rng.randrange(len(d) // 2, len(d))] ^= 1 << rng.randrange(8)
        return bytes(d)
    places = [i for i in range(data.index(b"\n") + 1, len(d)) if chr(d[i]).isdigit()]
    k = rng.choice(places)
    d[k] = rng.choice([c for c in b"0123456789" if c != d[k]])
    return bytes(d)


def _outcome(read_stream, error, data):
    try:
        return read_stream(data)[1].tobytes(), None
    except error as e:
        return None, e.code


def test_it_reads_the_same_values_as_the_reference_where_one_value_is_changed():
    # the random damage above leaves few files valid; here most stay valid, so the readers must agree on what
    # a valid file holds, and on a damaged one's error code (with one fault there is no choice of which to
    # report, but in a file of several members one change can break a member's own rules and its agreement
    # with the first member's header at once, spec 9)
    rng = random.Random(11)
    files = sorted(p for p in (ROOT / "spec" / "conformance" / "valid").iterdir() if p.stat().st_size < 100_000)
    read_both = refused = 0
    for _ in range(600):
        original = rng.choice(files).read_bytes()
        data = _one_value_changed(rng, original)
        reference, reference_code = _outcome(decode, StrokeError, data)
        second, second_code = _outcome(read, FormatError, data)
        assert reference == second, data[:200]
        members = original.count(b"\x89STK") + original.count(b"#strokes ")
        assert reference_code == second_code or members > 1, (reference_code, second_code, data[:200])
        read_both += reference is not None
        refused += reference is None
    assert read_both >= 300 and refused >= 100, (read_both, refused)


def test_a_writer_from_the_spec_writes_the_reference_writers_floats():
    import numpy as np
    from canonical import f32_text, f64_text

    from strokefmt.format.decimal import format_float64
    from strokefmt.format.text import format_records
    from strokefmt.ops.grid import grid

    rng = np.random.default_rng(3)
    bits = rng.integers(0, 2 ** 32, 20_000, dtype=np.uint64).astype(np.uint32).view(np.float32)
    wide = (rng.standard_normal(20_000) * 10.0 ** rng.integers(-15, 15, 20_000)).astype(np.float32)
    special = np.array([360, -720, 1e9, 1e-30, 2 ** -149, 3.4e38, 0.447, 12345678, -0.0, 1e-5, 1.5e-12],
                       np.float32)
    values = np.concatenate([bits[np.isfinite(bits)], wide, special])
    p = grid(len(values), 1, 1)
    p.strokes = np.zeros(len(values), p.header.dtype)
    p.strokes["x"] = values
    written = [line.split(" ", 1)[0] for line in format_records(p.strokes, p.header).splitlines()]
    assert written == [f32_text(v) for v in values]
    doubles = np.concatenate([rng.standard_normal(5000) * 10.0 ** rng.integers(-300, 300, 5000),
                              [100.0, 12345678.0, -0.0, 0.1 + 0.2, 2.0 ** 53, 1e16, 1e-5]])
    assert [format_float64(v) for v in doubles.tolist()] == [f64_text(v) for v in doubles.tolist()]
