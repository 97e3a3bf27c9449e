"""Shared helpers: small paintings built with numpy and a fixed seed."""

import os
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

from strokefmt import Header, Painting
from strokefmt.format.schema import default_columns

ROOT = Path(__file__).resolve().parents[1]

# Brush libraries cut on demand go to a cache of the test run's own, never the user's ~/.cache.
os.environ["STROKEFMT_CACHE"] = tempfile.mkdtemp(prefix="strokefmt-test-cache-")
BIN = Path(sys.executable).parent


def make_painting(n=50, seed=0, width=640, height=400, extra=(), **header_fields):
    """A painting of ``n`` random, valid strokes."""
    header = Header(columns=default_columns(extra), width=width, height=height, **header_fields)
    header.validate()
    rng = np.random.default_rng(seed)
    s = np.zeros(n, header.dtype)
    s["x"] = rng.uniform(0, width, n)
    s["y"] = rng.uniform(0, height, n)
    for c in "rgb":
        s[c] = rng.random(n)
    s["a"] = rng.uniform(0.5, 1, n)
    s["size"] = rng.uniform(1, 30, n)
    s["direction"] = rng.uniform(0, 360, n)
    s["shape"] = rng.integers(0, 4, n)
    for name in extra:
        s[name] = rng.integers(0, 3, n) if s.dtype[name].kind in "iu" else rng.random(n)
    return Painting(header, s)


def refusal(call, *args, **kwargs):
    """(code, message, source) of the StrokeError ``call(*args, **kwargs)`` raises."""
    from strokefmt.format.errors import StrokeError
    with pytest.raises(StrokeError) as caught:
        call(*args, **kwargs)
    return caught.value.code, caught.value.message, caught.value.source


def with_mark_brushes(p, folder, rng):
    """``p`` with two texture brushes more: the built-in bristle and a random 40 x 12 RGBA mark written to
    ``folder``/mark.png (from ``rng``); their indices."""
    from strokefmt.format.schema import Brush
    from strokefmt.imaging.imageio import write_image
    rgba = np.dstack([rng.random((12, 40, 3)), np.clip(rng.random((12, 40)) * 1.5, 0, 1)]).astype(np.float32)
    write_image(str(folder / "mark.png"), np.dstack([rgba[..., :3] * rgba[..., 3:], rgba[..., 3:]]), blend="srgb")
    p.header.brushes += [Brush("texture:bristle", {"path": "bristle.png"}), Brush("texture:mark", {"path": "mark.png"})]
    p.header.validate()
    n = len(p.header.brushes)
    return n - 2, n - 1


@pytest.fixture
def painting():
    return make_painting()


def tool_path(name):
    return str(BIN / name)


@pytest.fixture
def env():
    """Environment for subprocesses: the venv's tools first on PATH."""
    e = dict(os.environ)
    e["PATH"] = f"{BIN}{os.pathsep}{e.get('PATH', '')}"
    return e
