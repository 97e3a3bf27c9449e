"""Run the second reader (strokes_reader.py, written from spec/FORMAT.md alone) over every file of the
conformance suite and say where it disagrees with expected.json: ``python spec/reader/run_suite.py``."""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SUITE = HERE.parent / "conformance"
sys.path.insert(0, str(HERE))

from strokes_reader import FormatError, read  # noqa: E402


def expectations():
    yield from ((SUITE / name, exp) for name, exp in json.loads((SUITE / "expected.json").read_text()).items())
    for folder in sorted((SUITE / "gold").iterdir()):
        for name, exp in json.loads((folder / "expected.json").read_text()).items():
            yield folder / name, exp


def outcome(path: Path) -> dict:
    try:
        _header, records = read(path.read_bytes())
    except FormatError as exc:
        return {"outcome": "error", "code": exc.code}
    return {"outcome": "ok", "count": int(len(records)),
            "columns": [[n, records.dtype[n].str] for n in records.dtype.names],
            "records_sha256": hashlib.sha256(records.tobytes()).hexdigest()}


def disagreements() -> list:
    return [f"{path.relative_to(SUITE)}: expected {exp}, got {got}" for path, exp in expectations()
            if (got := outcome(path)) != exp]


if __name__ == "__main__":
    wrong = disagreements()
    print("\n".join(wrong) or f"the second reader agrees with all {sum(1 for _ in expectations())} files")
    sys.exit(1 if wrong else 0)
