"""The package as a user installs it: a wheel built from the tree, in a venv of its own.

Covers the blind spot of the editable install (which finds every module in the source tree whether or not the
package lists it): a wheel that left out strokefmt.methods.guo failed `img2strokes --method example`,
`strokes-brushes`, `strokes-field` and `strokes-render --fuse` with ModuleNotFoundError.  The wheel is installed
without its dependencies into a fresh venv that sees the test venv's dependencies through a .pth line (a .pth
line adds a folder to sys.path but runs none of that folder's .pth files, so the test venv's editable strokefmt
stays invisible); every command then runs from a folder outside the source tree.
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT
from test_example_painting import stamped_painting

SCRIPTS = ["strokes-cat", "strokes-sort", "strokes-noise", "strokes-lerp", "strokes-xform", "strokes-grid",
           "strokes-info", "strokes-select", "strokes-map", "strokes-render", "img2strokes", "strokes-recolor",
           "strokes-relax", "img-spice", "strokes-flow", "strokes-duplicate", "strokes-brushes", "strokes-field",
           "video2strokes"]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(bin folder, work folder, environment) of a venv holding only the built wheel."""
    base = tmp_path_factory.mktemp("wheel")
    src = base / "src"
    src.mkdir()
    for name in ("pyproject.toml", "setup.py", "README.md"):
        shutil.copy(ROOT / name, src / name)
    for folder in ("strokefmt", "tools"):
        shutil.copytree(ROOT / folder, src / folder, ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    pip = [sys.executable, "-m", "pip"]
    run(pip + ["wheel", "--no-deps", "-q", "-w", str(base / "dist"), str(src)], cwd=base)
    wheels = list((base / "dist").glob("strokefmt-*.whl"))
    assert len(wheels) == 1
    venv = base / "venv"
    run([sys.executable, "-m", "venv", "--without-pip", str(venv)], cwd=base)
    python = venv / "bin" / "python"
    purelib = run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                  cwd=base).stdout.strip()
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    Path(purelib, "test-dependencies.pth").write_text("\n".join(sorted(deps)) + "\n")
    run(pip + ["--python", str(python), "install", "--no-deps", "-q", str(wheels[0])], cwd=base)
    work = base / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["STROKEFMT_CACHE"] = str(base / "cache")
    return venv / "bin", work, env


def run(argv, cwd, env=None, check=True):
    result = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    if check:
        assert result.returncode == 0, f"{argv}: {result.stderr[-2000:]}"
    return result


def test_wheel_holds_every_module_of_the_tree(installed):
    bin_dir, work, env = installed
    code = ("import pkgutil, strokefmt, strokefmt_tools; "
            "print(strokefmt.__file__); "
            "print('\\n'.join(m.name for m in pkgutil.walk_packages(strokefmt.__path__, 'strokefmt.')))")
    out = run([str(bin_dir / "python"), "-c", code], cwd=work, env=env).stdout.split()
    assert out[0].startswith(str(bin_dir.parent)), f"strokefmt imported from {out[0]}, not the wheel"
    in_tree = {".".join(p.relative_to(ROOT).with_suffix("").parts) for p in (ROOT / "strokefmt").rglob("*.py")
               if p.name != "__init__.py"}
    assert in_tree - set(out[1:]) == set()


@pytest.mark.parametrize("script", SCRIPTS)
def test_every_console_script_runs_from_the_wheel(installed, script):
    bin_dir, work, env = installed
    assert (bin_dir / script).exists()
    result = run([str(bin_dir / script), "--help"], cwd=work, env=env)
    assert "Examples:" in result.stdout
    assert run([str(bin_dir / script), "--version"], cwd=work, env=env).stdout.startswith(script)


def test_every_method_and_the_example_tools_paint_from_the_wheel(installed):
    bin_dir, work, env = installed
    from strokefmt.imaging.imageio import write_image

    rng = np.random.default_rng(0)
    photo = np.dstack([np.kron(rng.random((8, 12, 3)), np.ones((8, 8, 1))), np.ones((64, 96))]).astype(np.float32)
    write_image(str(work / "photo.png"), photo)
    example, _ = stamped_painting(n=12)
    write_image(str(work / "example.png"), np.dstack([example, np.ones(example.shape[:2])]).astype(np.float32),
                blend="srgb")

    def tool(*argv):
        return run([str(bin_dir / argv[0]), *argv[1:]], cwd=work, env=env)

    for method in ("haeberli", "kasao", "guo"):
        extra = ["--example", "example.png"] if method == "guo" else []
        tool("img2strokes", "photo.png", "--method", method, *extra, "-o", f"{method}.strokes")
        tool("strokes-render", f"{method}.strokes", "-o", f"{method}.png")
        assert (work / f"{method}.png").stat().st_size > 100
    tool("strokes-brushes", "--builtin", "-o", "bristles")
    tool("strokes-field", "haeberli.strokes", "--example", "example.png", "-o", "field.strokes")
    tool("strokes-render", "guo.strokes", "-o", "fused.png", "--fuse", "photo.png")
    tool("video2strokes", "--help")
    info = tool("strokes-info", "field.strokes").stdout
    assert "strokes-field" in info  # the history line (issue 11.8)


def test_the_wheel_carries_the_web_viewer(installed):
    # strokes-render -o page.html bundles strokefmt/web's JavaScript, package data of the wheel, not a module
    bin_dir, work, env = installed
    from conftest import make_painting

    from strokefmt import encode
    from strokefmt.web import MODULES
    p = make_painting(20)
    (work / "w.strokes").write_bytes(encode(p.header, p.strokes))
    run([str(bin_dir / "strokes-render"), "w.strokes", "-o", "w.html"], cwd=work, env=env)
    page = (work / "w.html").read_text()
    assert all(f'__modules["./{name}"]' in page for name in MODULES) and "function drawPainting" in page
