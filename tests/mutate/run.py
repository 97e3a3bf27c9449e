"""`make mutate`: mutation testing of the modules where a silent defect costs most.

mutmut (the registry's, installed by `make mutate`, not a test extra) plants one small defect at a time in a copy
of the code (an operator, a constant, a condition, a string) and runs the tests that reach the changed function;
a mutant the tests let through is a defect a user could meet unwarned.  The modules are split into groups, each
mutated in its own copy of the tree under out/mutate/GROUP and tested by the test files that are about it
(GROUPS), so a reader's mutant does not wait for the renderer's tests:

    python tests/mutate/run.py [--group NAME ...] [--jobs N] [--report] [--tests-from REV] [--against TEST ...]

A run resumes where the last one stopped (mutmut keeps its results in out/mutate/GROUP/mutants), tries again
what survived, and re-tests functions whose code changed; ``--tests-from REV`` measures a baseline, the tests as
they were at REV; ``--against`` tries the survivors against new tests only.  It prints, per group and per
package, the mutants killed, those that survived, those no test reaches, and the score: killed over all but those
judged equivalent in tests/mutate/equivalent.txt (one mutant a line, then ``#`` and why its change cannot be
seen); then the survivors, each with the line it changed.  ``mutmut show NAME`` in the group's folder prints a mutant whole.

Only tests that call the library in-process count: mutmut learns which tests reach a function by watching them
run, which it cannot do in a tool started as a subprocess (such a tool runs the project's own code, unmutated).
"""

from __future__ import annotations

import argparse
import ast
import difflib
import filecmp
import hashlib
import json
import os
import shutil
import subprocess
import sys
from collections import Counter
from fnmatch import fnmatch
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "mutate"
EQUIVALENT = ROOT / "tests" / "mutate" / "equivalent.txt"
MEDIUM = ["medium", "media", "pigment", "paper", "watercolor", "ink", "pastel", "impasto", "bristles"]
# group: (modules mutated, modules left alone, the test files about them); the Lottie writer is tested by
# lottie-web in Chromium (test_lottie), which is not a test to run once a mutant
GROUPS = {
    "format": (["strokefmt/format/*"], [],
               ["test_format", "test_format_values", "test_format_inputs", "test_format_files", "test_conformance",
                "test_conformance_limits", "test_second_reader", "test_hostile", "test_hostile_fuzz", "test_prefetch",
                "test_paths", "test_cat", "test_sort", "test_lerp", "test_trips"]),
    "medium": ([f"strokefmt/render/{name}.py" for name in MEDIUM], [],
               ["test_media", "test_media_oracles", "test_medium", "test_medium_light", "test_medium_marks"]),
    "ops": (["strokefmt/ops/*"], [],
            ["test_xform", "test_select", "test_sort", "test_lerp", "test_noise", "test_grid", "test_expr", "test_cat",
             "test_map", "test_recolor", "test_duplicate", "test_trips", "test_paths", "test_info", "test_ops_errors"]),
    "interop": (["strokefmt/interop/*"], ["strokefmt/interop/lottie.py"],
                ["test_importer", "test_interop_errors", "test_image_painter", "test_exporter"]),
}
KILLED = {"killed", "timeout", "segfault"}


def tracked_files() -> list[str]:
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    return [name for name in listed.decode().split("\0") if name and (ROOT / name).is_file()]


def sync_tree(tree: Path) -> None:
    """The tracked files and the built extension, copied where they differ (mutmut reads their times)."""
    names = tracked_files() + [str(p.relative_to(ROOT)) for p in (ROOT / "strokefmt").rglob("*.so")]
    for name in names:
        source, target = ROOT / name, tree / name
        if target.exists() and filecmp.cmp(source, target, shallow=False):
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source, target)


def tests_as_at(tree: Path, rev: str, selection: list[str]) -> None:
    """The tree's tests as they were at the commit ``rev`` (a baseline to measure new tests against): a test file
    of the selection that did not exist then is left empty, so the selection, and mutmut's record of it, is the
    same as a later run's."""
    shutil.rmtree(tree / "tests")
    archive = subprocess.run(["git", "archive", rev, "tests"], cwd=ROOT, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
    for name in selection:
        path = tree / "tests" / f"{name}.py"
        if not path.exists():
            path.write_text(f'"""{name}: not yet written at {rev}."""\n')


def test_paths(tests: list[str]) -> list[str]:
    """``test_x`` is tests/test_x.py, ``test_x::test_y`` that file's test_y."""
    return ["tests/{}.py{}{}".format(*name.partition("::")) for name in tests]


def selection_hash(tests: list[str]) -> str:
    """mutmut 3.8's fingerprint of a test selection (configuration.Config.config_fingerprint)."""
    return hashlib.sha256(repr(tuple(test_paths(tests))).encode()).hexdigest()[:12]


def keep_verdicts_when_tests_are_added(tree: Path, tests: list[str]) -> None:
    """mutmut starts over when the test selection changes; one that only grew cannot let a killed mutant live,
    so its verdicts are kept (the stored fingerprint made the new selection's) and mutmut collects the new files'
    tests as new tests; what survived is tried again by run_group."""
    stats, record = tree / "mutants" / "mutmut-stats.json", tree / "selection.json"
    if stats.exists() and record.exists():
        before = json.loads(record.read_text())
        data = json.loads(stats.read_text())
        if set(before) < set(tests) and data["config_fingerprint"].get("test_selection") == selection_hash(before):
            data["config_fingerprint"]["test_selection"] = selection_hash(tests)
            stats.write_text(json.dumps(data))
    record.write_text(json.dumps(tests))


def write_config(tree: Path, modules: list[str], left: list[str], tests: list[str]) -> None:
    """The project's pyproject.toml with the group's [tool.mutmut] table after it."""
    text = (ROOT / "pyproject.toml").read_text()
    table = {
        "source_paths": ["strokefmt"],
        "only_mutate": modules,
        "do_not_mutate": left,
        "also_copy": ["spec/", "tools/", "examples/", "docs/", "Makefile", "README.md"],
        "pytest_add_cli_args_test_selection": test_paths(tests),
        "pytest_add_cli_args": ["-p", "no:xdist", "-p", "no:cacheprovider", "-q"],
    }
    lines = ["", "[tool.mutmut]"] + [f"{key} = {json.dumps(value)}" for key, value in table.items()]
    (tree / "pyproject.toml").write_text(text + "\n".join(lines) + "\n")


def run_group(name: str, jobs: int, tests_from: str | None = None) -> int:
    modules, left, tests = GROUPS[name]
    tree = OUT / name
    tree.mkdir(parents=True, exist_ok=True)
    sync_tree(tree)
    if tests_from:
        tests_as_at(tree, tests_from, tests)
    write_config(tree, modules, left, tests)
    keep_verdicts_when_tests_are_added(tree, tests)
    # mutmut lets a result stand on a resumed run: what survived before is tried again, as new tests may kill it
    print(f"{name}: mutating {', '.join(modules)} (log: out/mutate/{name}/mutmut.log)", flush=True)
    return mutmut_run(tree, [[], *batches(survivors(name))], jobs)


AGAIN = ("survived", "no tests", "suspicious")


def survivors(name: str, results: dict[str, str] | None = None) -> list[str]:
    """What the group's last run (or ``results``) let through, but those judged equivalent."""
    judged = equivalent_mutants()
    results = group_results(name) if results is None else results
    return [m for m, status in results.items() if status in AGAIN and m not in judged]


def batches(names: list[str]) -> list[list[str]]:
    return [names[i:i + 2000] for i in range(0, len(names), 2000)]


def mutmut_run(tree: Path, runs: list[list[str]], jobs: int) -> int:
    """``mutmut run`` in ``tree`` once for each list of mutants (an empty one: all not yet run)."""
    mutmut = Path(sys.executable).with_name("mutmut")
    env = {**os.environ, "STROKEFMT_THREADS": "1"}
    env.pop("STROKEFMT_NATIVE", None)
    with open(tree / "mutmut.log", "w") as log:
        for names in runs:
            done = subprocess.run([str(mutmut), "run", "--max-children", str(jobs), *names], cwd=tree, env=env,
                                  stdout=log, stderr=subprocess.STDOUT)
            if done.returncode:
                print(f"mutmut failed with exit {done.returncode}; see {tree.relative_to(ROOT)}/mutmut.log",
                      file=sys.stderr)
                return done.returncode
    return 0


def fold_kills(against: Path, tree: Path) -> None:
    """The mutants killed in ``against`` recorded as killed in ``tree``'s results (mutmut's .meta files)."""
    from mutmut.stats import status_by_exit_code

    for meta in against.joinpath("mutants").rglob("*.py.meta"):
        killed = {m: c for m, c in json.loads(meta.read_text())["exit_code_by_key"].items()
                  if status_by_exit_code[c] in KILLED}
        target = tree / meta.relative_to(against)
        if killed and target.exists():
            data = json.loads(target.read_text())
            data["exit_code_by_key"].update({m: c for m, c in killed.items() if m in data["exit_code_by_key"]})
            target.write_text(json.dumps(data))


def run_against(name: str, tests: list[str], jobs: int) -> int:
    """Try what survived the group's last run against ``tests`` alone (new tests: the others passed on those
    mutants already, and a test's verdict does not depend on the others), in a copy of its tree,
    out/mutate/GROUP-against; the report counts a mutant killed in either."""
    names = survivors(name)
    tree = OUT / f"{name}-against"
    if tree.exists():
        fold_kills(tree, OUT / name)
        shutil.rmtree(tree)
    shutil.copytree(OUT / name, tree, symlinks=True)
    sync_tree(tree)
    (tree / "selection.json").unlink(missing_ok=True)
    modules, left, _ = GROUPS[name]
    write_config(tree, modules, left, tests)
    print(f"{name}: {len(names)} survivors against {', '.join(tests)} (log: out/mutate/{name}-against/mutmut.log)",
          flush=True)
    return mutmut_run(tree, batches(names), jobs) if names else 0


def equivalent_mutants() -> dict[str, str]:
    """The mutants judged equivalent, with why."""
    judged = {}
    for line in EQUIVALENT.read_text().splitlines():
        name, _, why = line.partition("#")
        if name.strip():
            judged[name.strip()] = why.strip()
    return judged


def group_results(name: str) -> dict[str, str]:
    """Each mutant of the group's last run and its status (mutmut's own names for its exit codes)."""
    from mutmut.stats import status_by_exit_code

    modules, left, _ = GROUPS[name]
    results = {}
    for tree in (OUT / name, OUT / f"{name}-against"):
        for meta in sorted((tree / "mutants").rglob("*.py.meta")):
            source = str(meta.relative_to(tree / "mutants"))[:-len(".meta")]
            if not any(fnmatch(source, p) for p in modules) or any(fnmatch(source, p) for p in left):
                continue
            for mutant, code in json.loads(meta.read_text())["exit_code_by_key"].items():
                if tree.name == name or status_by_exit_code[code] in KILLED:  # the copy's kills only
                    results[mutant] = status_by_exit_code[code]
    return results


def package_of(mutant: str) -> str:
    """``strokefmt.format.values.x_check__mutmut_3`` is of ``strokefmt.format``; the media's modules are one."""
    parts = mutant.split(".")
    return "strokefmt.render (media)" if parts[1] == "render" else ".".join(parts[:2])


def score_table(results: dict[str, str], judged: dict[str, str]) -> list[str]:
    """Per package: mutants, killed, survived, reached by no test, judged equivalent, not yet run, and the score
    (killed over all but the equivalent and those not yet run)."""
    by_package: dict[str, Counter] = {}
    for mutant, status in results.items():
        if mutant in judged and status not in KILLED:
            status = "equivalent"
        elif status in KILLED:
            status = "killed"
        elif status not in ("survived", "no tests"):
            status = "not run"
        by_package.setdefault(package_of(mutant), Counter())[status] += 1
    rows = [f"{'package':28} {'mutants':>8} {'killed':>7} {'survived':>9} {'no test':>8} {'equiv.':>7} {'not run':>8} "
            f"{'score':>7}"]
    for package, count in sorted(by_package.items()):
        total = sum(count.values())
        counted = total - count["equivalent"] - count["not run"]
        score = 100 * count["killed"] / counted if counted else 100.0
        rows.append(f"{package:28} {total:8} {count['killed']:7} {count['survived']:9} {count['no tests']:8} "
                    f"{count['equivalent']:7} {count['not run']:8} {score:6.1f}%")
    return rows


def mutant_sources(tree: Path) -> dict[str, str]:
    """Every function of the mutated copy by name, as its source: the originals end in ``__mutmut_orig``."""
    sources = {}
    for path in (tree / "mutants" / "strokefmt").rglob("*.py"):
        text = path.read_text()
        if "__mutmut_orig" not in text:
            continue
        module = ".".join(path.relative_to(tree / "mutants").with_suffix("").parts)
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and "__mutmut_" in node.name:
                sources[f"{module}.{node.name}"] = "\n".join(lines[node.lineno - 1:node.end_lineno])
    return sources


def changed_line(sources: dict[str, str], mutant: str) -> str:
    """The first line a mutant changed, as it reads in the mutant (its def line too: a default's value)."""
    stem = mutant.rpartition("__mutmut_")[0]
    own = mutant.rpartition(".")[2]
    original = sources.get(stem + "__mutmut_orig", "").replace(stem.rpartition(".")[2] + "__mutmut_orig", own)
    added = [line[1:].strip() for line in difflib.unified_diff(original.splitlines(), sources.get(mutant, "").splitlines(),
                                                               lineterm="", n=0)
             if line.startswith("+") and not line.startswith("+++")]
    return added[0] if added else "(a line removed)"


def report(name: str, judged: dict[str, str]) -> list[str]:
    """Print the group's scores and its survivors; give back the equivalent mutants it killed or lost."""
    results = group_results(name)
    print(f"\n== {name}")
    print("\n".join(score_table(results, judged)))
    left = survivors(name, results)
    sources = mutant_sources(OUT / name) if left else {}
    for mutant in left:
        print(f"  {results[mutant]:9} {mutant}: {changed_line(sources, mutant)}")
    return [mutant for mutant in judged if results.get(mutant) in KILLED]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--group", action="append", choices=sorted(GROUPS), help="only these groups (repeatable)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="mutants tested at once")
    parser.add_argument("--report", action="store_true", help="report the last run, run nothing")
    parser.add_argument("--tests-from", metavar="REV", help="the tests as at commit REV (a baseline)")
    parser.add_argument("--against", nargs="+", metavar="TEST",
                        help="try the last run's survivors against these tests only (test_x, test_x::test_y)")
    args = parser.parse_args(argv)
    groups = args.group or list(GROUPS)
    if args.report:
        failed = 0
    elif args.against:
        failed = sum(run_against(name, args.against, args.jobs) != 0 for name in groups)
    else:
        failed = sum(run_group(name, args.jobs, args.tests_from) != 0 for name in groups)
    judged = equivalent_mutants()
    stale = [mutant for name in groups for mutant in report(name, judged)]
    for mutant in stale:
        print(f"tests/mutate/equivalent.txt: {mutant} is killed now; it is not equivalent", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
