"""Speed and memory figures of the format and the plumbing tools, each beside a
baseline measured in the same run (`make bench`).

Prints one line per figure.  Sizes can be reduced for a quick look with
BENCH_STROKES=100000.
"""

from __future__ import annotations

import io
import os
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BIN = Path(sys.executable).parent

from strokefmt import Header, decode, encode  # noqa: E402
from strokefmt.format.schema import default_columns  # noqa: E402

N = int(os.environ.get("BENCH_STROKES", 1_000_000))

PASSTHROUGH = r"""
import sys, numpy as np
buf = np.empty(1 << 20, np.uint8)
inp, out = (getattr(f.buffer, 'raw', f.buffer) for f in (sys.stdin, sys.stdout))
while True:
    k = inp.readinto(buf)
    if not k:
        break
    view = memoryview(buf)[:k]
    while view:
        view = view[out.write(view):]
"""


def painting(n: int, seed: int = 0):
    header = Header(columns=default_columns(), width=1920, height=1080)
    rng = np.random.default_rng(seed)
    s = np.zeros(n, header.dtype)
    s["x"], s["y"] = rng.uniform(0, 1920, n), rng.uniform(0, 1080, n)
    for c in "rgb":
        s[c] = rng.random(n)
    s["a"] = 1
    s["size"] = rng.uniform(2, 30, n)
    s["direction"] = rng.uniform(0, 360, n)
    s["shape"] = rng.integers(0, 3, n)
    return header, s


def run_shell(cmd: str, env) -> float:
    t = time.perf_counter()
    subprocess.run(["bash", "-o", "pipefail", "-c", cmd], check=True, env=env)
    return time.perf_counter() - t


def best(f, repeat=3):
    return min(f() for _ in range(repeat))


RSS_WRAPPER = r"""
import os, subprocess, sys
proc = subprocess.Popen(sys.argv[1:])
_, status, usage = os.wait4(proc.pid, 0)
print(usage.ru_maxrss, os.waitstatus_to_exitcode(status), file=sys.stderr)
"""


def peak_rss_of(cmd, stdin_cmd, env, tmp) -> float:
    """Peak RSS (MB) of ``cmd`` reading the output of ``stdin_cmd``.

    Measured by a small wrapper process: a child forked from this (large)
    process would report this process's memory as its own high-water mark.
    """
    wrapper = tmp / "rss.py"
    wrapper.write_text(RSS_WRAPPER)
    out = subprocess.run(["bash", "-c", f"{stdin_cmd} | {sys.executable} {wrapper} {shlex.join(cmd)} > /dev/null"],
                         env=env, capture_output=True, text=True, check=True)
    rss_kb, status = out.stderr.split()[-2:]
    assert status == "0", out.stderr
    return int(rss_kb) / 1024


def main():
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        header, s = painting(N)
        data = encode(header, s)
        big = tmp / "big.strokes"
        big.write_bytes(data)
        mb = len(data) / 1e6
        print(f"# {N} strokes, {mb:.1f} MB binary")

        # -- the plumbing pipeline against numpy pass-through processes and cat ----------------
        pipe = (f"strokes-cat {big} | strokes-noise --position 2 | strokes-sort --by size | strokes-cat > /dev/null")
        script = tmp / "passthrough.py"
        script.write_text(PASSTHROUGH)
        py = f"{sys.executable} {script}"
        base = f"cat {big} | {py} | {py} | {py} | {py} > /dev/null"
        t_pipe = best(lambda: run_shell(pipe, env))
        t_base = best(lambda: run_shell(base, env))
        print(f"pipeline cat|noise|sort|cat: {t_pipe:.2f} s ({N / t_pipe / 1e6:.2f} M strokes/s); "
              f"baseline 4 numpy pass-through processes: {t_base:.2f} s; ratio {t_pipe / t_base:.2f}x")
        t_cat = best(lambda: run_shell(f"cat {big} | cat > /dev/null", env))
        print(f"  plain cat through a pipe: {t_cat:.3f} s ({mb / t_cat:.0f} MB/s)")
        for stage in ("strokes-cat", "strokes-noise --position 2", "strokes-sort --by size",
                      "strokes-select 'size > 10'", "strokes-map 'size = size * 2'", "strokes-info"):
            t = best(lambda: run_shell(f"cat {big} | {stage} > /dev/null", env))
            print(f"  stage {stage:<32} {t:.2f} s  {mb / t:6.0f} MB/s  {N / t / 1e6:.2f} M strokes/s")

        # -- text encoding against numpy's loadtxt/savetxt --------------------------------------
        n_text = min(N, 500_000)
        h2, s2 = header, s[:n_text]
        t_write = best(lambda: _time(lambda: encode(h2, s2, text=True)), 2)
        text = encode(h2, s2, text=True)
        t_read = best(lambda: _time(lambda: decode(text)), 2)
        assert decode(text)[1].tobytes() == s2.tobytes()
        table = np.column_stack([s2[c].astype(np.float32) for c in ("x", "y", "r", "g", "b", "a", "size",
                                                                     "direction", "shape")])
        buf = io.BytesIO()
        t_savetxt = _time(lambda: np.savetxt(buf, table, fmt="%.9g"))
        raw = buf.getvalue()
        t_loadtxt = _time(lambda: np.loadtxt(io.BytesIO(raw), dtype=np.float32))
        print(f"text write: {n_text / t_write / 1e6:.2f} M strokes/s (numpy savetxt %.9g: "
              f"{n_text / t_savetxt / 1e6:.2f} M/s)")
        print(f"text read:  {n_text / t_read / 1e6:.2f} M strokes/s (numpy loadtxt: {n_text / t_loadtxt / 1e6:.2f} M/s)")

        # -- start-up -------------------------------------------------------------------------
        def startup(cmd):
            times = []
            for _ in range(15):
                t = time.perf_counter()
                subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
                times.append(time.perf_counter() - t)
            return statistics.median(times)
        t_tool = startup([str(BIN / "strokes-info"), "--version"])
        t_py = startup([sys.executable, "-c", "pass"])
        t_np = startup([sys.executable, "-c", "import numpy"])
        print(f"start-up strokes-info --version: {t_tool * 1000:.0f} ms (python -c pass: {t_py * 1000:.0f} ms, "
              f"python -c 'import numpy': {t_np * 1000:.0f} ms)")

        # -- flat memory of streaming tools ----------------------------------------------------
        for stroke_count, spacing in ((1_000_000, "10000x100"), (10_000_000, "10000x1000")):
            gen = f"strokes-grid --canvas {spacing} --spacing 1"
            for tool in (["strokes-noise", "--position", "1"], ["strokes-map", "size = size * 2"]):
                rss = peak_rss_of([str(BIN / tool[0]), *tool[1:]], gen, env, tmp)
                print(f"peak RSS {tool[0]} on {stroke_count // 1_000_000}M strokes: {rss:.0f} MB")


def _time(f) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
