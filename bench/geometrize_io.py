"""Geometrize's JSON drawn as its SVG (issue 37, item 2): Geometrize's own library (GEOMETRIZE_SRC names a
checkout, the folder holding ``geometrize/``; built here by g++ with bench/geometrize_export.cpp) paints 150
shapes on photos of scikit-image, writing its raster, its JSON and its SVG; both are imported and rendered at the
photo's size, and each is measured against Geometrize's raster (RMSE on 0..1).  The two imports must agree; the
round trip JSON -> strokes -> JSON must keep every shape (the background first).

    GEOMETRIZE_SRC=path/to/geometrize-lib python bench/geometrize_io.py
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
sys.path.insert(0, str(ROOT))

from strokefmt.imaging.imageio import load_image  # noqa: E402

#: Geometrize's shape flags: rotated rectangles, rotated ellipses, lines, all nine kinds.
TYPES = {"rotated rectangles": 2, "rotated ellipses": 16, "lines": 64, "all kinds": 511}
PHOTOS = ("astronaut", "coffee", "chelsea")


def build(work: Path) -> Path:
    root = Path(os.environ["GEOMETRIZE_SRC"])
    units = sorted(str(p) for p in (root / "geometrize").rglob("*.cpp"))
    driver = work / "geometrize_export"
    subprocess.run(["g++", "-O2", "-std=c++17", "-pthread", "-I", str(root / "geometrize"),
                    str(Path(__file__).with_name("geometrize_export.cpp")), *units, "-o", str(driver)], check=True)
    return driver


def photo(name: str) -> np.ndarray:
    import skimage.data
    import skimage.transform
    image = getattr(skimage.data, name)()
    return (skimage.transform.resize(image, (300, 256), anti_aliasing=True) * 255).round().astype(np.uint8)


def imported_rmse(source: Path, reference: np.ndarray) -> float:
    strokes = source.with_suffix(source.suffix + ".strokes")
    subprocess.run([str(BIN / "strokes-import"), str(source), "-o", str(strokes)], check=True)
    png = strokes.with_suffix(".png")
    subprocess.run([str(BIN / "strokes-render"), str(strokes), "-o", str(png), "--width", str(reference.shape[1])],
                   check=True)
    return float(np.sqrt(((load_image(str(png), 10**8)[..., :3] - reference) ** 2).mean()))


def round_trip_count(source: Path) -> int:
    strokes = source.with_suffix(".trip.strokes")
    back = source.with_suffix(".back.json")
    subprocess.run([str(BIN / "strokes-import"), str(source), "-o", str(strokes)], check=True)
    subprocess.run([str(BIN / "strokes-export"), str(strokes), "-o", str(back)], check=True, capture_output=True)
    return len(json.loads(back.read_text())["shapes"])


def main() -> None:
    if not os.environ.get("GEOMETRIZE_SRC"):
        sys.exit("set GEOMETRIZE_SRC to a checkout of github.com/Tw1ddle/geometrize-lib")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        driver = build(work)
        print("photo | shapes | Geometrize's shapes | from its SVG | from its JSON | JSON -> strokes -> JSON")
        for name in PHOTOS:
            target = photo(name)
            h, w = target.shape[:2]
            raw = work / "in.rgba"
            np.dstack([target, np.full((h, w), 255, np.uint8)]).tofile(raw)
            for label, flags in TYPES.items():
                out, doc, svg = (work / f"{name}-{flags}.{ext}" for ext in ("rgba", "json", "svg"))
                count = subprocess.run([str(driver), str(raw), str(w), str(h), str(flags), "150", "9001", str(out),
                                        str(doc), str(svg)], check=True, capture_output=True, text=True).stdout.strip()
                reference = np.fromfile(out, np.uint8).reshape(h, w, 4)[..., :3] / 255.0
                print(f"{name} | {label} | {count} | {imported_rmse(svg, reference):.4f} | "
                      f"{imported_rmse(doc, reference):.4f} | {round_trip_count(doc)}")


if __name__ == "__main__":
    main()
