"""The compiled kernels (strokefmt/kernels/csrc, built by the install as
strokefmt.kernels._native): how many threads they run on, and the rows of
parameters they take.

The kernels are plain C compiled ahead of time, so a render pays no JIT
start-up; each takes C-contiguous arrays and checks their lengths against the
sizes it is given.
"""

from __future__ import annotations

import os
import threading
from contextlib import contextmanager

import numpy as np


def _load_build(path: str) -> None:
    """Load the kernels from the extension at ``path`` (STROKEFMT_NATIVE: a build of them for ``make sanitize``,
    with AddressSanitizer and UndefinedBehaviorSanitizer) in place of the installed one."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("strokefmt.kernels._native", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    sys.modules["strokefmt.kernels._native"] = module


if os.environ.get("STROKEFMT_NATIVE"):
    _load_build(os.environ["STROKEFMT_NATIVE"])

from strokefmt.kernels import _native  # noqa: E402, F401  (an ImportError here: the extension was not built)

#: Layout of a stamp stroke's row of parameters (csrc/kernels.h, P_*).
STAMP_COLUMNS = ("cx", "cy", "ux", "uy", "a", "b", "kind", "sides", "x0", "x1", "y0", "y1", "r", "g", "b_", "alpha")
#: Layout of a partition stroke's row (csrc/kernels.h, Q_*).
PARTITION_COLUMNS = ("ox", "oy", "ux", "uy", "a", "b", "curv", "kind", "order", "x0", "x1", "y0", "y1")


_share = threading.local()


def threads() -> int:
    """The threads a kernel called from this thread runs on: the cores this process may run on
    (STROKEFMT_THREADS caps them), or this thread's share of them (:func:`thread_share`)."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    asked = os.environ.get("STROKEFMT_THREADS", "")
    cores = max(1, min(cores, int(asked))) if asked.isdigit() and int(asked) > 0 else cores
    return max(1, min(cores, getattr(_share, "threads", cores)))


#: Pixels a kernel's thread is worth starting for: under it, starting a thread costs about what its share of the
#: work saves (a process video lights and encodes its changed tiles, a few thousand pixels a call).
PIXELS_A_THREAD = 1 << 16


def threads_for(pixels: int) -> int:
    """The threads a kernel over ``pixels`` pixels runs on: :func:`threads`, one a PIXELS_A_THREAD at most."""
    return max(1, min(threads(), pixels // PIXELS_A_THREAD))


@contextmanager
def thread_share(count: int):
    """Within the block, the kernels this thread calls run on at most ``count`` threads (a share of the
    cores, for work that runs several kernels side by side, as a video's frames are drawn)."""
    before = getattr(_share, "threads", None)
    _share.threads = count
    try:
        yield
    finally:
        if before is None:
            del _share.threads
        else:
            _share.threads = before


def rows(columns, **values) -> np.ndarray:
    """A C-contiguous (n, len(columns)) float64 array, one column per name, in order."""
    n = len(next(iter(values.values())))
    out = np.empty((n, len(columns)), np.float64)
    for k, name in enumerate(columns):
        out[:, k] = values[name]
    return out


def canvas_buffer(canvas: np.ndarray) -> np.ndarray:
    """``canvas`` itself when the kernels can write it in place (float32, C-contiguous)."""
    if canvas.dtype != np.float32 or not canvas.flags.c_contiguous:
        raise ValueError("the compiled kernels draw on a C-contiguous float32 canvas")
    return canvas
