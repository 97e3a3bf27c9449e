"""img2strokes --method tong and the oil medium beside Im2Oil's own code, measured in the same run (issue 23).

Baseline: **Im2Oil** (github TZYSJTU/Im2Oil, plain numpy, OpenCV and PyTorch on the CPU) run as its README says,
``python Oil-Painting.py --f PHOTO --p 4`` (8x supersampled), when IM2OIL_SRC names a checkout; IM2OIL_PYTHON is
a Python with its dependencies (torch, opencv-python-headless, matplotlib, tqdm, scipy), else one is made in
out/bench-im2oil-venv with pip.  Its count is the anchors' strokes it prints ("Stoke number"); the few padding
strokes it adds after are not printed.

Ours, as whole processes: ``img2strokes --method tong --fineness 4`` then ``strokes-render --scale 8`` (the
painting's meta medium: oil).  For both, on each photo (skimage's astronaut, coffee, rocket; a portrait, a still
life, a landscape): the stroke count; PSNR and SSIM at 1x of the 8x render averaged down; the time and peak
memory of the processes; the paint texture at 8x (the mean absolute high-pass, luminance minus its 5 x 5 box
mean, over the photo's smoother half: pixels whose gradient is below the median, as issue 23 defines it).
Last, our count at P = 4, 9, 16, 25 and its fit to a line in 1/P.

Im2Oil's own landscape input (its input/L8.jpg, sunflowers in a vase) is painted too when IM2OIL_SRC is given.
Im2Oil takes about four minutes a photo here, so its results are kept in out/bench-im2oil-cache (named by a
hash of the photo's pixels and its command; delete the folder to run it again); ours are run every time.

    IM2OIL_SRC=path/to/Im2Oil python bench/tong.py [--quick]
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
PHOTOS = ("astronaut", "coffee", "rocket")
BIN = Path(sys.executable).parent


def photo(name: str) -> np.ndarray:
    from skimage import data
    return getattr(data, name)()[..., :3]


def timed(command, cwd=None) -> tuple[float, float, str]:
    """(seconds, peak GB, stdout) of a whole process, by GNU time."""
    result = subprocess.run(["/usr/bin/time", "-f", "%e %M", *command], cwd=cwd, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{command[:3]} failed: {result.stderr[-800:]}")
    seconds, kb = result.stderr.strip().splitlines()[-1].split()
    return float(seconds), int(kb) / 1e6, result.stdout


def measures(photo8: np.ndarray, render8x: np.ndarray) -> dict:
    """PSNR and SSIM of the 8x render averaged to 1x against the photo; paint texture at 8x."""
    from scipy import ndimage
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity

    h, w = photo8.shape[:2]
    big = render8x[: 8 * h, : 8 * w, :3].astype(np.float64) / 255.0
    down = big.reshape(h, 8, w, 8, 3).mean(axis=(1, 3))
    target = photo8 / 255.0
    lum_photo = target @ np.array([0.2126, 0.7152, 0.0722])
    grad = np.hypot(ndimage.sobel(lum_photo, 0), ndimage.sobel(lum_photo, 1))
    smooth = np.kron(grad < np.median(grad), np.ones((8, 8), bool))
    lum = big @ np.array([0.2126, 0.7152, 0.0722])
    texture = np.abs(lum - ndimage.uniform_filter(lum, 5))[smooth].mean()
    return {"psnr": peak_signal_noise_ratio(target, down, data_range=1.0),
            "ssim": structural_similarity(target, down, channel_axis=2, data_range=1.0), "texture": texture}


def im2oil_python(work: Path) -> str:
    given = os.environ.get("IM2OIL_PYTHON")
    if given:
        return given
    venv = ROOT / "out" / "bench-im2oil-venv"
    if not (venv / "bin" / "python").exists():
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run([str(venv / "bin" / "pip"), "install", "-q", "torch==2.13.0", "opencv-python-headless",
                        "matplotlib", "tqdm", "scipy"], check=True)
    return str(venv / "bin" / "python")


CACHE = ROOT / "out" / "bench-im2oil-cache"


def im2oil(source: Path, python: str, image: Path, work: Path) -> dict:
    """Im2Oil's run on ``image``, from the cache when it was run on these pixels before."""
    import hashlib
    key = hashlib.sha256(image.read_bytes() + b"--p 4").hexdigest()[:20]
    cached = CACHE / f"{key}.npz"
    if cached.exists():
        with np.load(cached) as kept:
            return {"count": int(kept["count"]), "seconds": float(kept["seconds"]), "peak": float(kept["peak"]),
                    "pixels": kept["pixels"]}
    run = _run_im2oil(source, python, image, work)
    CACHE.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(cached, **run)
    return run


def _run_im2oil(source: Path, python: str, image: Path, work: Path) -> dict:
    from strokefmt.imaging.imageio import load_image
    checkout = work / "im2oil"
    if not checkout.exists():
        shutil.copytree(source, checkout, ignore=shutil.ignore_patterns("output", ".git"))
    seconds, peak, out = timed([python, "Oil-Painting.py", "--f", str(image), "--p", "4"], cwd=checkout)
    count = int(re.findall(r"Stoke number (\d+)", out)[-1])
    result = checkout / "output" / f"{image.stem}-p-4" / "Final_Result.png"
    pixels = np.round(load_image(str(result), 10**9)[..., :3] * 255)
    return {"count": count, "seconds": seconds, "peak": peak, "pixels": pixels}


def ours(image: Path, work: Path, fineness: float = 4.0) -> dict:
    from strokefmt.format.painting import read_painting
    from strokefmt.imaging.imageio import load_image
    strokes, png = work / f"{image.stem}.strokes", work / f"{image.stem}-8x.png"
    t1, m1, _ = timed([str(BIN / "img2strokes"), str(image), "--method", "tong", "--fineness", str(fineness),
                       "-o", str(strokes)])
    t2, m2, _ = timed([str(BIN / "strokes-render"), str(strokes), "-o", str(png), "--scale", "8"])
    painting = read_painting(str(strokes))
    pixels = np.round(load_image(str(png), 10**9)[..., :3] * 255)
    return {"count": len(painting.strokes), "seconds": t1 + t2, "peak": max(m1, m2), "pixels": pixels,
            "paint_seconds": t1, "render_seconds": t2}


def linearity(image: Path) -> str:
    from skimage import io

    from strokefmt.methods.tong.painter import TongOptions, paint
    photo01 = io.imread(image)[..., :3] / 255.0
    fineness = np.array([4.0, 9.0, 16.0, 25.0])
    counts = np.array([len(paint(photo01, TongOptions(fineness=f)).strokes) for f in fineness])
    x = 1 / fineness
    slope, intercept = np.polyfit(x, counts, 1)
    r2 = 1 - ((counts - (slope * x + intercept)) ** 2).sum() / ((counts - counts.mean()) ** 2).sum()
    return f"counts at P = 4, 9, 16, 25: {', '.join(map(str, counts))}; linear in 1/P with R^2 = {r2:.4f}"


def main() -> None:
    from skimage import io
    quick = "--quick" in sys.argv
    source = os.environ.get("IM2OIL_SRC")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        python = im2oil_python(work) if source else None
        print("| photo | program | strokes | PSNR / SSIM at 1x | time | peak memory | paint texture at 8x |")
        print("|---|---|---|---|---|---|---|")
        own = [("L8", Path(source) / "input" / "L8.jpg")] if source and not quick else []
        for name, given in [(n, None) for n in (PHOTOS[:1] if quick else PHOTOS)] + own:
            target = photo(name) if given is None else io.imread(given)[..., :3]
            image = work / f"{name}.png"
            io.imsave(image, target)
            runs = {"img2strokes --method tong": ours(image, work)}
            if source:
                runs["Im2Oil --p 4"] = im2oil(Path(source), python, image, work)
            for program, run in runs.items():
                m = measures(target, run.pop("pixels"))
                print(f"| {name} | {program} | {run['count']:,} | {m['psnr']:.2f} dB / {m['ssim']:.3f} | "
                      f"{run['seconds']:.1f} s | {run['peak']:.2f} GB | {m['texture']:.4f} |", flush=True)
            if name == PHOTOS[0]:
                print(f"\n{name}: {linearity(image)}\n", flush=True)


if __name__ == "__main__":
    main()
