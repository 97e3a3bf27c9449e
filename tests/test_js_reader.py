"""The JavaScript reader (strokefmt/web, written from spec/FORMAT.md) reads what the Python tools write: records byte for byte,
past one chunk, in both encodings, with path strokes and columns of every type (its conformance run is in
``make test``: node --test strokefmt/web/test/)."""

import hashlib
import json
import shutil
import subprocess

import numpy as np
import pytest
from conftest import ROOT, make_painting

from strokefmt import encode

NODE = shutil.which("node") or "node"  # (Node 20 is on every machine; make test runs it before pytest)
DECODE = """
import { readFileSync } from "node:fs";
import { createHash } from "node:crypto";
import { decode, FormatError } from "%s";
try {
  const p = decode(readFileSync(process.argv[1]));
  console.log(JSON.stringify({count: p.count, columns: p.columns, meta: p.header.meta, brushes: p.header.brushes,
    sha256: createHash("sha256").update(p.records).digest("hex")}));
} catch (err) {
  if (!(err instanceof FormatError)) throw err;
  console.log(JSON.stringify({code: err.code}));
}
""" % (ROOT / "strokefmt" / "web" / "src" / "index.js").as_uri()


def js_decode(path):
    result = subprocess.run([NODE, "--input-type=module", "-e", DECODE, str(path)], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


@pytest.fixture(scope="module")
def big_painting():
    # every integer type and both floats beside the core; 70,000 records of 58 bytes: four 1 MiB chunks
    extra = ["thinness", "layer", "id", "class", "level", "na"]
    p = make_painting(70_000, seed=4, extra=extra)
    p.header.columns = p.header.columns + [("weight", "f64"), ("tag", "u64"), ("small", "i8"), ("mid", "i16")]
    s = np.zeros(len(p.strokes), p.header.dtype)
    for name in p.strokes.dtype.names:
        s[name] = p.strokes[name]
    rng = np.random.default_rng(1)
    s["weight"], s["tag"] = rng.normal(0, 1e300, len(s)), rng.integers(0, 2**63, len(s), dtype=np.uint64) * 2 + 1
    s["small"], s["mid"] = rng.integers(-128, 128, len(s)), rng.integers(-2**15, 2**15, len(s))
    s["id"] = rng.integers(-2**62, 2**62, len(s))
    p.strokes = s
    p.header.meta["note"] = {"nested": [1, 2.5, "three"]}
    return p


@pytest.mark.parametrize("text", [False, True])
def test_the_js_reader_gives_the_python_records_byte_for_byte(tmp_path, big_painting, text):
    path = tmp_path / ("p.txt" if text else "p.strokes")
    path.write_bytes(encode(big_painting.header, big_painting.strokes, text=text))
    got = js_decode(path)
    assert got["count"] == 70_000
    assert got["columns"] == [list(c) for c in big_painting.header.columns]
    assert got["sha256"] == hashlib.sha256(big_painting.strokes.tobytes()).hexdigest()
    assert got["meta"] == {"note": {"nested": [1, 2.5, "three"]}}


def test_the_js_reader_reads_path_strokes_and_reports_a_cut_stream_by_its_code(tmp_path):
    from test_paths import path_painting
    p = path_painting(n_paths=30, points=7)
    data = encode(p.header, p.strokes)
    (tmp_path / "paths.strokes").write_bytes(data)
    got = js_decode(tmp_path / "paths.strokes")
    assert got["count"] == len(p.strokes) and got["sha256"] == hashlib.sha256(p.strokes.tobytes()).hexdigest()
    for cut in (len(data) - 1, len(data) - 13, 40):
        (tmp_path / "cut.strokes").write_bytes(data[:cut])
        assert js_decode(tmp_path / "cut.strokes") == {"code": "truncated"}, cut
