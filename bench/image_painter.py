"""Image Painter (Cheng 2026, github jameschengcs/ip) beside us, measured in the same run (issue 36).

For each photo (skimage's, 256 px wide) and stroke count, Image Painter paints it with its ``oilbrush2`` brush and
writes its JSON (``ip.py PHOTO OUT.png --m=M --b=oilbrush2 -j``): minutes a photo on a CPU, so its PNG, JSON and
time are cached in out/bench-ip-cache (delete a file to run it again).  Then:

- **its JSON, ours**: ``strokes-import Q.json --ip-brush oilbrush2`` rendered by ``strokes-render --brushes
  IP/brush`` at its size, RMSE (0..1) against its own render of the same strokes; and exported back
  (``strokes-export --to image-painter``), the largest change of any value of any row;
- **strokes-relax at the same count**: PSNR and SSIM against the photo, beside Image Painter's, and the times:
  with its defaults (flat rotated rectangles), and with Image Painter's own brush (``--brush oilbrush2 --brushes
  IP/brush --ink grey-tint``, so its marks are the same brush image's) in ``--seconds`` of a tenth of a second a
  stroke, at most 1/25 of Image Painter's time.

    IP_DIR=path/to/ip IP_PYTHON=path/to/its/venv/bin/python python bench/image_painter.py [--counts 50,100]

IP_PYTHON is a Python with Image Painter's requirements (torch, torchvision, numpy < 2, connected-components-3d,
opencv-python-headless, scikit-learn, scikit-image, matplotlib); without IP_DIR only cached runs are shown.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BIN = Path(sys.executable).parent
CACHE = ROOT / "out" / "bench-ip-cache"
PHOTOS = ("astronaut", "coffee", "chelsea")
BRUSH = "oilbrush2"


def photo(name: str, width: int = 256) -> np.ndarray:
    from skimage import data, transform
    img = getattr(data, name)()[..., :3]
    h, w = img.shape[:2]
    return np.round(transform.resize(img, (round(h * width / w), width), anti_aliasing=True) * 255).astype(np.uint8)


def image_painter(name: str, count: int, photo_path: Path):
    """(its PNG, its JSON, its seconds), from the cache or from a run of ip.py."""
    stem = CACHE / f"{name}-{count}-{BRUSH}"
    png, doc, seconds = stem.with_suffix(".png"), stem.with_suffix(".json"), stem.with_suffix(".seconds")
    if not (png.exists() and doc.exists() and seconds.exists()):
        ip_dir, ip_python = os.environ.get("IP_DIR"), os.environ.get("IP_PYTHON")
        if not ip_dir or not ip_python:
            return None
        CACHE.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        subprocess.run([ip_python, "ip.py", str(photo_path), str(png), f"--m={count}", f"--b={BRUSH}", "-j"],
                       cwd=ip_dir, check=True, capture_output=True)
        seconds.write_text(f"{time.perf_counter() - start:.1f}\n")
    return png, doc, float(seconds.read_text())


def psnr_ssim(image8: np.ndarray, target8: np.ndarray):
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity
    return (peak_signal_noise_ratio(target8, image8, data_range=255),
            structural_similarity(target8, image8, channel_axis=-1, data_range=255))


def read8(path: Path) -> np.ndarray:
    from strokefmt.imaging.imageio import load_image
    return np.round(load_image(str(path), 10**8)[..., :3] * 255).astype(np.uint8)


def json_fidelity(doc: Path, its_png: Path, tmp: Path):
    """(RMSE of our render of its JSON against its render, the largest change of a row after a round trip)."""
    painting, ours = tmp / "ip.strokes", tmp / "ours.png"
    subprocess.run([BIN / "strokes-import", doc, "--ip-brush", BRUSH, "-o", painting], check=True)
    subprocess.run([BIN / "strokes-render", painting, "-o", ours, "--brushes", ip_brushes()], check=True)
    rmse = float(np.sqrt(((read8(ours) / 255.0 - read8(its_png) / 255.0) ** 2).mean()))
    back = tmp / "back.json"
    subprocess.run([BIN / "strokes-export", painting, "--to", "image-painter", "-o", back], check=True)
    rows, kept = np.array(json.loads(doc.read_text())["Q"]), np.array(json.loads(back.read_text())["Q"])
    change = float(np.abs(rows - kept).max()) if rows.shape == kept.shape else float("inf")
    return rmse, change


def relax(photo_path: Path, count: int, tmp: Path, budget: float | None = None):
    """strokes-relax with its defaults (rotated rectangles), or, with a ``budget`` of seconds, with Image
    Painter's brush: its render at the photo's size, and its seconds."""
    painting, out = tmp / "relax.strokes", tmp / "relax.png"
    textured = budget is not None
    brush = ["--brush", BRUSH, "--brushes", ip_brushes(), "--ink", "grey-tint", "--seconds", f"{budget or 0:.2f}"]
    start = time.perf_counter()
    subprocess.run([BIN / "strokes-relax", photo_path, "--count", str(count), "-o", painting,
                    *(brush if textured else [])], check=True)
    seconds = time.perf_counter() - start
    subprocess.run([BIN / "strokes-render", painting, "-o", out, *(["--brushes", ip_brushes()] if textured else [])],
                   check=True)
    return read8(out), seconds


def ip_brushes() -> str:
    return str(Path(os.environ.get("IP_DIR", ROOT)) / "brush")


def kernel_speed(count: int = 250, rounds: int = 600) -> None:
    """Rounds a second of the textured relaxation (strokes-relax --brush) at ``count`` strokes on astronaut,
    compiled (csrc/texture_relax.c) and with its numpy reference, the same rounds kept by both."""
    from strokefmt.format.schema import Brush
    from strokefmt.methods.haeberli import relax_brush, relax_textured
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate

    target = photo("astronaut") / 255.0
    flat = approximate(target, RelaxOptions(count=count, iterations=count * 10, alpha=None, seed=1))
    entries = [Brush("texture:bristle", {"path": "bristle.png"})]
    if os.environ.get("IP_DIR"):
        entries.append(Brush(f"texture:{BRUSH}", {"path": f"{BRUSH}.png", "ink": "grey-tint"}))
    print(f"Textured relaxation, {count} strokes on astronaut (256 px), {rounds} rounds:\n")
    print("| brush | compiled rounds/s | numpy rounds/s | speed-up | same painting |")
    print("|---|---|---|---|---|")
    for entry in entries:
        image = relax_brush.brush_image(entry, (ip_brushes(),))
        speeds, made = [], []
        for numpy in (False, True):
            saved = relax_textured.Canvas.composite, relax_brush.Marks.coverage
            if numpy:
                relax_textured.Canvas.composite = relax_textured.Canvas.composite_numpy
                relax_brush.Marks.coverage = relax_brush.Marks.coverage_numpy
            try:
                start = time.perf_counter()
                made.append(relax_textured.texture_painting(target, flat, entry, image, alpha_free=True, rounds=rounds,
                                                            deadline=None, seed=0))
                speeds.append(rounds / (time.perf_counter() - start))
            finally:
                relax_textured.Canvas.composite, relax_brush.Marks.coverage = saved
        same = made[0].strokes.tobytes() == made[1].strokes.tobytes()
        print(f"| {entry.name} | {speeds[0]:.0f} | {speeds[1]:.0f} | {speeds[0] / speeds[1]:.1f}x | {same} |")
    print()


def main() -> None:
    import skimage.io

    kernel_speed()

    counts = [100]
    if "--counts" in sys.argv:
        counts = [int(c) for c in sys.argv[sys.argv.index("--counts") + 1].split(",")]
    print(f"Image Painter ({BRUSH}) beside strokes-import of its JSON and strokes-relax, 256 px photos.\n")
    print("| photo | strokes | its PSNR / SSIM | its s | its JSON ours: RMSE | round trip: max change | "
          "relax PSNR / SSIM | relax s | relax --brush PSNR / SSIM | relax --brush s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name in PHOTOS:
            target = photo(name)
            photo_path = tmp / f"{name}.png"
            skimage.io.imsave(photo_path, target, check_contrast=False)
            for count in counts:
                theirs = image_painter(name, count, photo_path)
                relaxed, relax_s = relax(photo_path, count, tmp)
                ours = "%.2f / %.3f | %.1f" % (*psnr_ssim(relaxed, target), relax_s)
                # a tenth of a second a stroke, and at most 1/25 of Image Painter's time
                brushed, brushed_s = relax(photo_path, count, tmp, min(count / 10, theirs[2] / 25)) if theirs \
                    else (None, 0)
                if theirs is None:
                    print(f"| {name} | {count} | (not run) | | | | {ours} | | |", flush=True)
                    continue
                ours += " | %.2f / %.3f | %.1f" % (*psnr_ssim(brushed, target), brushed_s)
                png, doc, its_s = theirs
                rmse, change = json_fidelity(doc, png, tmp)
                its_q = "%.2f / %.3f" % psnr_ssim(read8(png), target)
                print(f"| {name} | {count} | {its_q} | {its_s:.0f} | {rmse:.4f} | {change:.1e} | {ours} |", flush=True)


if __name__ == "__main__":
    main()
