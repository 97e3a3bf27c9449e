"""Every example in every tool's --help runs, as written, in a folder holding the files it names.

The examples are read from the commands themselves, so help and behaviour cannot drift apart: an example that
stops working fails here.  Each runs in bash with pipefail, in its own copy of the folder; the one example that
names a cluster nobody runs (tcp://farm:8786) must fail with the error that names it.
"""

import importlib
import json
import os
import re
import shutil
import struct
import subprocess

import numpy as np
import pytest
from conftest import BIN, ROOT
from test_example_painting import stamped_painting

from strokefmt.imaging.imageio import write_image

TOOLS = sorted(p.stem for p in (ROOT / "tools").glob("*.py") if not p.name.startswith("_"))
#: Examples that must fail, and what their error must say.
EXPECTED_FAILURES = {"tcp://farm:8786": "cannot reach the dask scheduler at tcp://farm:8786"}


def examples():
    out = []
    for stem in TOOLS:
        command = importlib.import_module(f"strokefmt_tools.{stem}").main
        lines = (command.epilog or "").splitlines()[2:]
        text = "\n".join(line[2:] for line in lines).replace("\\\n", " ")
        out += [(command.name, line.split("  #")[0].strip()) for line in text.splitlines() if line.strip()]
    return out


def gbr(width, height, pixels, name):
    name_bytes = name.encode() + b"\0"
    header = struct.pack(">5I", 28 + len(name_bytes), 2, width, height, 1) + b"GIMP" + struct.pack(">I", 25)
    return header + name_bytes + bytes(pixels)


def sh(line, cwd):
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    return subprocess.run(["bash", "-o", "pipefail", "-c", line], cwd=cwd, env=env, capture_output=True,
                          timeout=600, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    """The files the examples name, small: a photo, paintings of it, frames, a clip, an example painting."""
    from skimage import data, transform

    d = tmp_path_factory.mktemp("examples")
    photo = transform.resize(data.coffee() / 255, (64, 96), anti_aliasing=True)
    for name in ("photo.jpg", "photo.png", "frame.png", "mask.png", "normals.png", "depth.png"):
        write_image(str(d / name), np.dstack([photo, np.ones((64, 96))]).astype(np.float32), blend="srgb")
    example, _ = stamped_painting(n=12)
    example = np.tile(example, (2, 2, 1))
    write_image(str(d / "starry_night.jpg"), np.dstack([example, np.ones(example.shape[:2])]).astype(np.float32),
                blend="srgb")
    pixels = (np.arange(24, dtype=np.uint8) * 10).tolist()
    (d / "pencil.gbr").write_bytes(gbr(6, 4, pixels, "pencil"))
    (d / "confetti.gih").write_bytes(b"confetti\n2 ncells:2\n" + gbr(6, 4, pixels, "a") + gbr(6, 4, pixels[::-1], "b"))
    (d / "curves.txt").write_text("10,10 60,40 90,50\n")
    (d / "c.txt").write_text("10,10 300,200 600,400\n")
    (d / "sketch.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 5 5 Q 40 60 90 10"/></svg>')
    shutil.copy(ROOT / "tests" / "data" / "interop" / "primitive.svg", d / "shapes.svg")
    shutil.copy(ROOT / "tests" / "data" / "interop" / "geometrize.json", d / "shapes.json")
    shutil.copy(ROOT / "tests" / "data" / "interop" / "learning-to-paint.npy", d / "actions.npy")
    (d / "events.json").write_text('[{"type": "down", "x": 10, "y": 10, "t": 0, "button": 0}, '
                                   '{"type": "move", "x": 40, "y": 30, "t": 0.1}, {"type": "up", "x": 40, "y": 30}]')
    shutil.copy(ROOT / "tests" / "data" / "interop" / "snp-oilpaintbrush_strokes.npz", d / "photo_strokes.npz")
    for folder in ("png", "strokes", "ip", "ip/brush"):
        (d / folder).mkdir()
    from test_image_painter import ragged_brush, random_doc  # Image Painter's JSON and a brush of its kind
    (d / "flower.json").write_text(json.dumps(random_doc(30)))
    write_image(str(d / "ip" / "brush" / "oilbrush2.png"), ragged_brush(), depth="8")
    setup = [
        "img2strokes photo.png -o painting.strokes", "strokes-cat --text painting.strokes > painting.txt",
        "cp painting.strokes photo.strokes",
        "strokes-xform --resize 4000x2667 painting.strokes -o huge.strokes && cp huge.strokes print.strokes",
        "img2strokes photo.png --seed 1 -o a.strokes", "img2strokes photo.png --seed 2 --spacing 4 -o b.strokes",
        "strokes-grid --canvas 96x64 --spacing 8 --color skyblue > sky.strokes",
        "strokes-grid --canvas 96x64 --spacing 12 --shape ellipse --color darkgreen > trees.strokes",
        "img2strokes photo.png --method kasao -o analysed.strokes", "cp analysed.strokes lab.strokes",
        "strokes-grid --canvas 96x64 --spacing 5 --ids > grid.strokes",
        "strokes-grid --canvas 96x64 --spacing 16 --shape rect > start.strokes",
        "strokes-lerp a.strokes b.strokes --frames 3 -o 'frame-%04d.strokes'",
        "strokes-render 'frame-%04d.strokes' -o clip.mp4", "strokes-brushes --builtin -o starry",
    ]
    for line in setup:
        result = sh(line, d)
        assert result.returncode == 0, (line, result.stderr.decode())
    return d


def serve_until_interrupted(line, cwd):
    """An example that serves (strokes-paint): it must say where it paints, then save and exit when stopped."""
    import signal
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}", BROWSER="true")
    line = line.replace("strokes-paint ", "exec strokes-paint --port 0 ")  # any free port: tests run side by side
    proc = subprocess.Popen(["bash", "-c", line], cwd=cwd, env=env, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    first = proc.stderr.readline().decode()  # (a hang here is a failure: the test has a timeout below)
    assert "painting at http://127.0.0.1:" in first, first
    proc.send_signal(signal.SIGTERM)  # (SIGINT may be ignored in a test runner's children)
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 0, err
    return err


@pytest.mark.parametrize("tool, line", examples(), ids=lambda v: v if " " not in v else None)
def test_help_example_runs(workspace, tmp_path, tool, line):
    here = tmp_path / "w"
    shutil.copytree(workspace, here, symlinks=True)
    if tool == "strokes-paint" and "--replay" not in line:
        assert re.search(r"saved \d+ strokes", serve_until_interrupted(line, here))
        assert (here / "painting.strokes").exists()
        return
    result = sh(line, here)
    err = result.stderr.decode(errors="replace")
    expected = next((msg for key, msg in EXPECTED_FAILURES.items() if key in line), None)
    if expected is not None:
        assert result.returncode == 1 and expected in err, err
    else:
        assert result.returncode == 0, f"{line}\n{err[-1500:]}"
        assert "Traceback" not in err


def test_examples_were_found():
    found = examples()
    assert len(found) > 60 and {tool for tool, _ in found} == {
        importlib.import_module(f"strokefmt_tools.{stem}").main.name for stem in TOOLS}
