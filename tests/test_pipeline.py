"""Tools through real pipes and file descriptors (the click runner has neither)."""

import os
import signal
import subprocess
import time

from conftest import make_painting, tool_path

from strokefmt import decode, encode
from strokefmt.ops.noise import NoiseAmounts, Noiser
from strokefmt.ops.order import sort_strokes


def pipeline(commands, data, env):
    procs = []
    stdin = subprocess.PIPE
    for i, cmd in enumerate(commands):
        proc = subprocess.Popen([tool_path(cmd[0]), *cmd[1:]], stdin=stdin, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, env=env)
        if i == 0:
            first = proc
        else:
            procs[-1].stdout.close()
        stdin = proc.stdout
        procs.append(proc)
    import threading
    feeder = threading.Thread(target=lambda: (first.stdin.write(data), first.stdin.close()))
    feeder.start()
    out = procs[-1].stdout.read()
    feeder.join()
    codes = [p.wait(timeout=120) for p in procs]
    errors = [p.stderr.read() for p in procs]
    return out, codes, errors


def test_four_stage_pipeline_matches_the_library(env):
    p = make_painting(200_000, seed=11)
    data = encode(p.header, p.strokes)
    out, codes, errors = pipeline([["strokes-cat"], ["strokes-noise", "--position", "2", "--seed", "3"],
                                   ["strokes-sort", "--by", "size"], ["strokes-cat", "--text"]], data, env)
    assert codes == [0, 0, 0, 0], errors
    h, r = decode(out)
    noisy = p.strokes
    noisy = Noiser(p.header, NoiseAmounts(position=2), seed=3)(noisy)
    from strokefmt import Painting
    expected = sort_strokes(Painting(p.header, noisy), ["size"]).strokes
    assert r.tobytes() == expected.tobytes()
    assert h.history[-2:] == ["strokes-noise --position 2 --seed 3", "strokes-sort --by size"]


def test_closed_pipe_ends_quietly(env):
    producer = subprocess.Popen([tool_path("strokes-grid"), "--canvas", "3000x3000", "--spacing", "1"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    cat = subprocess.Popen([tool_path("strokes-cat"), "--text"], stdin=producer.stdout, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, env=env)
    producer.stdout.close()
    head = cat.stdout.read(100)
    cat.stdout.close()
    assert head.startswith(b"#strokes 1.0\n")
    assert cat.wait(timeout=60) == 141
    assert cat.stderr.read() == b""
    assert producer.wait(timeout=60) == 141
    assert producer.stderr.read() == b""


def test_killed_writer_leaves_no_target(tmp_path, env):
    target = tmp_path / "out.strokes"
    p = make_painting(50_000)
    data = encode(p.header, p.strokes)
    proc = subprocess.Popen([tool_path("strokes-noise"), "--position", "1", "-o", str(target)],
                            stdin=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    proc.stdin.write(data[: len(data) // 2])
    proc.stdin.flush()
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=60) == 128 + signal.SIGTERM
    assert os.listdir(tmp_path) == []


def test_failed_producer_is_noticed_downstream(env):
    p = make_painting(10)
    data = encode(p.header, p.strokes)
    out, codes, errors = pipeline([["strokes-map", "size = size - 1000"], ["strokes-info"]], data, env)
    assert codes == [1, 1]
    assert errors[0].startswith(b"strokes-map: error: stroke 0: size is ")
    assert b"without its end marker" in errors[1]


def test_text_pipeline_and_awk_friendliness(env, tmp_path):
    out, codes, errors = pipeline([["strokes-cat", "--text"]], encode(*_grid()), env)
    lines = out.decode().splitlines()
    assert lines[-1] == "#end 6"
    rows = [line.split() for line in lines if not line.startswith("#")]
    assert all(len(r) == 9 for r in rows) and rows[0][-1] == "circle"


def _grid():
    p = make_painting(6)
    return p.header, p.strokes
