"""Every conformance file gives its expected outcome (spec/FORMAT.md, 8.1)."""

import hashlib
import io
import json
from pathlib import Path

import pytest

from strokefmt import StrokeError, decode, encode
from strokefmt.format.stream import StrokeReader

SUITE = Path(__file__).resolve().parents[1] / "spec" / "conformance"
EXPECTED = json.loads((SUITE / "expected.json").read_text())
GOLD = {f"gold/{d.name}/{name}": exp for d in sorted((SUITE / "gold").iterdir())
        for name, exp in json.loads((d / "expected.json").read_text()).items()}


class Trickle(io.RawIOBase):
    """A pipe-like file that returns at most ``step`` bytes a read."""

    def __init__(self, data, step):
        self.data, self.pos, self.step = data, 0, step

    def readable(self):
        return True

    def readinto(self, b):
        n = min(len(b), self.step, len(self.data) - self.pos)
        b[:n] = self.data[self.pos:self.pos + n]
        self.pos += n
        return n


def read(data, step=None):
    f = io.BytesIO(data) if step is None else Trickle(data, step)
    reader = StrokeReader(f, "case")
    return reader.header, reader.read_all()


def test_suite_is_complete():
    files = {f"{p.parent.name}/{p.name}" for p in SUITE.glob("*/*") if p.parent.name in ("valid", "invalid")}
    assert files == set(EXPECTED)
    codes = {e["code"] for e in EXPECTED.values() if e["outcome"] == "error"}
    assert codes == {"empty", "bad-magic", "truncated", "version", "header", "column", "limit", "corrupt",
                     "shape", "value", "syntax", "count", "member"}
    assert len(GOLD) >= 20


@pytest.mark.parametrize("name", sorted(EXPECTED) + sorted(GOLD))
@pytest.mark.parametrize("step", [None, 7])
def test_conformance_file(name, step):
    expected = EXPECTED.get(name) or GOLD[name]
    data = (SUITE / name).read_bytes()
    if expected["outcome"] == "ok":
        header, records = read(data, step)
        assert len(records) == expected["count"]
        assert [[n, records.dtype[n].str] for n in records.dtype.names] == expected["columns"]
        assert hashlib.sha256(records.tobytes()).hexdigest() == expected["records_sha256"]
    else:
        with pytest.raises(StrokeError) as info:
            read(data, step)
        assert info.value.code == expected["code"], str(info.value)
        assert info.value.source == "case"


@pytest.mark.parametrize("name", [n for n in sorted(EXPECTED) if EXPECTED[n]["outcome"] == "ok"])
def test_valid_files_round_trip(name):
    data = (SUITE / name).read_bytes()
    header, records = decode(data)
    as_binary = encode(header, records)
    as_text = encode(header, records, text=True)
    # binary -> text -> binary is byte-identical, and text -> binary -> text for canonical text
    assert encode(*decode(as_text)) == as_binary
    assert encode(*decode(as_binary), text=True) == as_text
    canonical_single_member = not any(k in name for k in ("handwritten", "crlf", "concatenated", "mixed",
                                                          "multichunk", "number-forms", "default-units",
                                                          "same-by-value", "longest-line"))
    if canonical_single_member:
        assert data == (as_text if name.endswith(".txt") else as_binary)


def test_handwritten_file_values():
    header, records = decode((SUITE / "valid" / "v-handwritten.txt").read_bytes())
    assert header.width == 100 and header.units == "px"
    assert [header.brush_names[s] for s in records["shape"]] == ["circle", "rect", "cone"]
    assert records["size"].tolist() == [20.0, 30.5, 10.0]
    assert records["a"].tolist() == [1.0, 0.5, 1.0]


def test_future_minor_field_is_kept():
    header, records = decode((SUITE / "valid" / "v-future-minor.strokes").read_bytes())
    assert header.minor == 7
    assert header.extra == {"future-field": {"anything": [1, 2, 3]}}


def test_newer_major_message_names_both_versions():
    with pytest.raises(StrokeError, match=r"version 2\.0; this reader reads 1\.x"):
        decode((SUITE / "invalid" / "x-version-newer-major.strokes").read_bytes())


def test_absurd_sizes_are_not_allocated():
    import tracemalloc
    data = (SUITE / "invalid" / "x-limit-absurd-chunk.strokes").read_bytes()
    tracemalloc.start()
    with pytest.raises(StrokeError):
        decode(data)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 1 << 20
    data = (SUITE / "invalid" / "x-truncated-lying-header-length.strokes").read_bytes()
    tracemalloc.start()
    with pytest.raises(StrokeError) as info:
        decode(data)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert info.value.code == "truncated" and peak < 1 << 20
