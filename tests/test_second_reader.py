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
