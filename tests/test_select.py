"""strokes-select: keep strokes where an expression holds."""

from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt_tools.select import main as select_main


def run(main, args, painting):
    return CliRunner().invoke(main, args, input=encode(painting.header, painting.strokes))


def test_select_keeps_matching_strokes_in_order():
    p = make_painting(200, extra=("class",))
    result = run(select_main, ["class == 2 and size > 10"], p)
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    keep = (p.strokes["class"] == 2) & (p.strokes["size"] > 10)
    assert r.tobytes() == p.strokes[keep].tobytes()
    assert h.history[-1] == "strokes-select 'class == 2 and size > 10'"


def test_select_random_is_seeded():
    p = make_painting(500)
    a = run(select_main, ["--seed", "3", "rand() < 0.25"], p).stdout_bytes
    b = run(select_main, ["--seed", "3", "rand() < 0.25"], p).stdout_bytes
    c = run(select_main, ["--seed", "4", "rand() < 0.25"], p).stdout_bytes
    assert a == b != c
    assert 80 < len(decode(a)[1]) < 170
