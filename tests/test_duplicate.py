"""strokes-duplicate: Renoir's duplicated strokes along the secondary axis (Kasao and Miyata 4.4.2)."""

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt import decode, encode
from strokefmt.format.painting import Painting
from strokefmt_tools.duplicate import main


def test_copies_sit_one_width_either_side_and_shrink():
    p = Painting.empty(100, 100, n=2, extra_columns=("thinness", "class"))
    s = p.strokes
    s["x"], s["y"], s["size"], s["thinness"], s["class"] = [10, 90], [10, 90], 10, 0.2, [2, 1]
    result = CliRunner().invoke(main, ["--copies", "2", "--shrink", "0.5"], input=encode(p.header, p.strokes))
    assert result.exit_code == 0, result.stderr
    header, d = decode(result.stdout_bytes)
    assert len(d) == 4 and d["x"][[0, 3]].tolist() == [10, 90]
    width = 10 * np.sqrt(0.8 / 1.2)
    assert sorted(d["y"][1:3].tolist()) == pytest.approx([10 - width, 10 + width])
    assert d["size"][1:3].tolist() == pytest.approx([5, 5])
    assert header.history[-1].startswith("strokes-duplicate")


def test_negative_copies_are_a_usage_error():
    p = Painting.empty(10, 10, n=1, extra_columns=("class",))
    result = CliRunner().invoke(main, ["--copies", "-1"], input=encode(p.header, p.strokes))
    assert result.exit_code == 2
