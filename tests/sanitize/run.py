"""`make sanitize`: the compiled kernels under AddressSanitizer and UndefinedBehaviorSanitizer.

1. Builds strokefmt/kernels/csrc with gcc, ``-fsanitize=address,undefined`` and no recovery, into
   out/sanitize, warnings as errors (``-Wall -Wextra``, but the missing-initializer ones).
2. Checks the toolchain catches: a canary program with a heap overflow must be reported.
3. Runs, with gcc's libasan and libubsan preloaded into Python and STROKEFMT_NATIVE naming the build: the kernel
   tests and the conformance suite (pytest), and the corpora (tests/sanitize/corpus.py: every conformance file
   and every file of the CORPUS folders rendered flat and in oil, strokes-relax's bindings at their limits).

`make sanitize` first runs the atheris fuzzers without the sanitizers (gcc's libasan takes over the coverage
hooks libFuzzer needs, so under it atheris fuzzes blind) and hands their corpora to this as CORPUS.

Any report aborts its process, so a step that fails fails the run.  ``--short`` (what `make test` runs) is the
build, the canary, the first kernel tests and the corpora.

    python tests/sanitize/run.py [--short] [CORPUS...]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import sysconfig
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# float-cast-overflow is not part of gcc's "undefined": a double past the range of a long, cast, is how a
# huge coordinate becomes a loop of 2**63 rows
FLAGS = ["-fsanitize=address,undefined,float-cast-overflow", "-fno-omit-frame-pointer", "-fno-sanitize-recover=undefined", "-g"]
WARNINGS = ["-Wall", "-Wextra", "-Wno-unused-parameter", "-Wno-missing-field-initializers", "-Werror"]
KERNEL_TESTS = ["tests/test_kernels.py", "tests/test_texture_kernel.py", "tests/test_paths.py",
                "tests/test_medium.py", "tests/test_relax_search.py", "tests/test_relax_textured.py",
                "tests/test_segmentation_kernels.py",
                "tests/test_example.py::test_compiled_direction_synthesis_is_the_numpy_one_to_the_bit",
                "tests/test_example.py::test_compiled_piece_neighbours_are_the_numpy_ones",
                "tests/test_example.py::test_compiled_compass_is_its_definition_to_the_bit"]


def build(out: Path) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    target = out / f"_native{sysconfig.get_config_var('EXT_SUFFIX')}"
    sources = sorted(str(p) for p in (ROOT / "strokefmt" / "kernels" / "csrc").glob("*.c"))
    subprocess.run(["gcc", "-shared", "-fPIC", "-O1", "-std=c11", "-D_GNU_SOURCE", "-pthread", "-ffp-contract=off",
                    *FLAGS, *WARNINGS, "-I", sysconfig.get_paths()["include"], *sources, "-o", str(target), "-lm"],
                   check=True)
    return target


def runtime_env(build_path: Path) -> dict:
    libs = [subprocess.run(["gcc", f"-print-file-name={name}"], capture_output=True, text=True,
                           check=True).stdout.strip() for name in ("libasan.so", "libubsan.so")]
    return {**os.environ, "STROKEFMT_NATIVE": str(build_path), "LD_PRELOAD": " ".join(libs),
            # Python's own allocations are never freed at exit: leaks are not what this looks for
            "ASAN_OPTIONS": "detect_leaks=0:abort_on_error=1:check_initialization_order=1",
            "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1", "STROKEFMT_THREADS": "2"}


def canary(out: Path) -> None:
    """A heap overflow the build's flags must catch, or the run proves nothing."""
    source, program = out / "canary.c", out / "canary"
    source.write_text("#include <stdlib.h>\nint main(void) { char *p = malloc(8); p[8] = 1; free(p); return 0; }\n")
    subprocess.run(["gcc", *FLAGS, str(source), "-o", str(program)], check=True)
    result = subprocess.run([str(program)], capture_output=True, text=True)
    if result.returncode == 0 or "heap-buffer-overflow" not in result.stderr:
        sys.exit("sanitize: the canary's heap overflow was not reported: the sanitizers are not working")


def step(name: str, argv: list, env: dict) -> None:
    print(f"sanitize: {name}", flush=True)
    result = subprocess.run(argv, cwd=ROOT, env=env)
    if result.returncode != 0:
        sys.exit(f"sanitize: {name} failed (exit {result.returncode}): see the report above")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--short", action="store_true")
    parser.add_argument("corpus", nargs="*")
    args = parser.parse_args()
    out = ROOT / "out" / "sanitize"
    native = build(out)
    canary(out)
    env = runtime_env(native)
    pytest = [sys.executable, "-m", "pytest", "-q", "-p", "no:xdist", "-p", "no:cacheprovider"]
    step("kernel tests", [*pytest, *(KERNEL_TESTS[:1] if args.short else KERNEL_TESTS)], env)
    step("corpora", [sys.executable, str(ROOT / "tests" / "sanitize" / "corpus.py"), *args.corpus], env)
    if args.short:
        return
    step("conformance suite", [*pytest, "tests/test_conformance.py"], env)

if __name__ == "__main__":
    main()
