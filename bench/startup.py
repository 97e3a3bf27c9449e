"""Start-up of a render in a pipe (issue 37, item 5): 1,000 strokes to a 512 px PNG as a whole process, beside
the floor measured in the same run (Python importing numpy and click, which every tool needs), medians of 15.

Also the modules a PNG render imports that the floor does not, by their own import time (python -X importtime),
and the same render with the package's bytecode unwritten (PYTHONDONTWRITEBYTECODE with no __pycache__: what a
checkout run in place pays; `make` and `pip install` write it).

    python bench/startup.py
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
sys.path.insert(0, str(ROOT))

from strokefmt import encode  # noqa: E402
from strokefmt.ops.grid import grid  # noqa: E402

RUNS = 15


def seconds(argv, env=None) -> float:
    t = time.perf_counter()
    subprocess.run(argv, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def interleaved(*commands) -> list:
    """Each command's median and least time over RUNS rounds, the commands taking turns within a round, so a
    machine that slows for a while slows them all (this one's timings drift by tens of ms between runs)."""
    times = [[] for _ in commands]
    for _ in range(RUNS):
        for k, (argv, env) in enumerate(commands):
            times[k].append(seconds(argv, env))
    return [(statistics.median(t), min(t)) for t in times]


def own_imports(argv) -> list:
    """(milliseconds, module) of the modules the command imports beyond numpy and click, by self time."""
    def modules(cmd):
        err = subprocess.run([sys.executable, "-X", "importtime", *cmd], capture_output=True, text=True).stderr
        out = {}
        for line in err.splitlines():
            if line.startswith("import time:") and "self" not in line:
                own, _, name = line[12:].split("|")
                out[name.strip()] = int(own) / 1000
        return out
    floor = modules(["-c", "import numpy, click"])
    seen = modules(argv)
    return sorted(((ms, name) for name, ms in seen.items() if name not in floor), reverse=True)


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        p = grid(512, 512, 16, shape="rect")
        src = Path(tmp) / "k.strokes"
        src.write_bytes(encode(p.header, p.strokes[:1000]))
        render = [str(BIN / "strokes-render"), str(src), "-o", str(Path(tmp) / "k.png")]
        cold = Path(tmp) / "cold"  # the package's own bytecode unwritten, as a checkout run in place without it
        shutil.copytree(ROOT / "strokefmt", cold / "strokefmt", ignore=shutil.ignore_patterns("__pycache__"))
        cold_env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", PYTHONPATH=str(cold))
        cold_render = [sys.executable, "-c", "import sys; sys.argv[0] = 'strokes-render'; "
                       "from strokefmt_tools.render import main; main()", *render[1:]]
        (floor, floor_min), (whole, whole_min), (no_pyc, _) = interleaved(
            ([sys.executable, "-c", "import numpy, click"], None), (render, None), (cold_render, cold_env))
        print(f"1,000 strokes to a 512 px PNG: {whole * 1000:.0f} ms (least {whole_min * 1000:.0f}); floor "
              f"(python -c 'import numpy, click') {floor * 1000:.0f} ms (least {floor_min * 1000:.0f}); over the "
              f"floor {1000 * (whole - floor):.0f} ms, least over least {1000 * (whole_min - floor_min):.0f} ms "
              "(goal 150 ms)")
        print(f"the same with the package's bytecode unwritten: {no_pyc * 1000:.0f} ms")
        extra = own_imports(render)
        total = sum(ms for ms, _ in extra)
        print(f"imports beyond the floor: {total:.0f} ms self time in {len(extra)} modules; the largest: "
              + ", ".join(f"{name} {ms:.1f}" for ms, name in extra[:8]))


if __name__ == "__main__":
    main()
