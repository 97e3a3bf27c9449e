"""The README's shell examples run, as written, in an empty folder."""

import re
import subprocess

import pytest
from conftest import ROOT

BLOCKS = re.findall(r"```sh\n(.*?)```", (ROOT / "README.md").read_text(), re.S)


def test_there_are_examples():
    assert len(BLOCKS) >= 4


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_example(index, tmp_path, env):
    proc = subprocess.run(["bash", "-eu", "-c", BLOCKS[index]], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    expected = {
        0: ["coloured.strokes: strokefmt 1.0 binary, 4000 strokes", "4000"],
        1: ["100", "<stdin>: ok (200 strokes, format 1.0 binary)"],
        2: ["256 256"],
        3: ["200", "#strokes 1.0", "#canvas 200 200 px", "#colorspace srgb"],
        4: ["<stdin>: ok (4 strokes, format 1.0 text)"],
    }[index]
    assert proc.stdout.splitlines() == expected
