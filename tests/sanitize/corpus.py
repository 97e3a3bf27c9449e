"""Run the compiled kernels over hostile and conformance input, for `make sanitize` (the kernels built with
AddressSanitizer and UndefinedBehaviorSanitizer, loaded through STROKEFMT_NATIVE): any report aborts the
process, so a clean exit is the check.

Every file of the conformance suite and of the fuzzers' corpora (FOLDER arguments) that decodes is rendered
flat and in every medium, to PNG-sized pixels and in bands; strokes-relax's bindings get shapes, counts and
sizes at and past their limits.  StrokeError and ValueError are the refusals the bindings promise; anything
else is a bug and exits 1.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def files(folders):
    for folder in folders:
        for path in sorted(Path(folder).rglob("*")):
            if path.is_file() and path.stat().st_size < 2_000_000:
                yield path


def render_all(paths) -> int:
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.painting import Painting
    from strokefmt.format.stream import decode
    from strokefmt.render.compose import render, render_bands
    from strokefmt.render.medium import MEDIA

    drawn = 0
    for path in paths:
        try:
            header, strokes = decode(path.read_bytes())
        except (StrokeError, ValueError, UnicodeDecodeError):
            continue
        painting = Painting(header, strokes[:5000])
        for medium in (None, *MEDIA.values()):
            try:
                render(painting, 48, 32, max_pixels=100_000, medium=medium)
                render_bands(painting, 64, 40, lambda y, rows: None, band_rows=7,
                             window=(5, 3, 40, 30)) if medium is None else None
                drawn += 1
            except StrokeError:
                pass
    return drawn


def extreme_paintings():
    """Paintings of degenerate geometry: sizes and positions near the float limit, zero and needle sizes,
    thousands of strokes on one point, paths at their point limit, canvases of 1e-30 and 3e38."""
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Header
    from strokefmt.ops.grid import grid

    for shape in ("rect", "ellipse", "polygon", "curved", "circle"):
        for spacing, cols in ((5, {"size": 3e38}), (5, {"x": 3e38, "y": -3e38}), (5, {"size": 1e-38}),
                              (5, {"size": 0.0}), (5, {"direction": 3e38}), (1, {"x": 20.0, "y": 15.0}),
                              (5, {"size": 1e6})):  # spacing 1: 1,200 strokes on one point
            p = grid(40, 30, spacing, shape=shape)
            for name, value in cols.items():
                p.strokes[name] = value
            yield p
    for width, height in ((1e-30, 1e-30), (3e38, 3e38), (1e9, 1e-3)):
        p = grid(40, 30, 5)
        p.header.width, p.header.height = width, height
        yield p
    base = grid(40, 30, 5, shape="curved").header
    header = Header(columns=base.columns + [("vertex", "u16")], width=40, height=30, brushes=base.brushes)
    records = np.zeros(65536, header.dtype)
    t = np.linspace(0, 1, len(records))
    records["x"], records["y"], records["a"], records["size"] = 2 + 36 * t, 15 + 10 * np.sin(40 * t), 1, 2
    records["shape"] = [b.name for b in base.brushes].index("curved")
    records["vertex"] = np.arange(len(records))
    for cols in ({}, {"x": 20.0, "y": 15.0}, {"size": 3e38}, {"x": 3e38}):
        path = records.copy()
        for name, value in cols.items():
            path[name] = value
        yield Painting(header, path)


def render_extremes() -> int:
    from strokefmt.format.errors import StrokeError
    from strokefmt.render.compose import render, render_bands
    from strokefmt.render.medium import MEDIA

    drawn = 0
    for painting in extreme_paintings():
        for medium in (None, *MEDIA.values()):
            try:
                render(painting, 48, 32, max_pixels=100_000, medium=medium)
                render_bands(painting, 64, 40, lambda y, rows: None, band_rows=7, window=(5, 3, 40, 30))
                drawn += 1
            except StrokeError:
                pass
    return drawn


def relax_hostile() -> int:
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.schema import Brush
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate

    rng = np.random.default_rng(0)
    cases = 0
    for h, w in ((1, 1), (1, 300), (300, 1), (3, 5), (40, 60)):
        target = rng.random((h, w, 3))
        for shapes in (("triangle",), ("rotated-ellipse",), ("line",), ("bezier",), ("polygon",), ("all",)):
            for count in (1, 7):
                try:
                    approximate(target, RelaxOptions(count=count, shapes=shapes, seed=cases, iterations=3,
                                                     anneal=(0.0, 0.15, 1e6)[cases % 3]))
                    cases += 1
                except (StrokeError, ValueError):
                    pass
    bristle = Brush("texture:bristle", {"path": "bristle.png"})
    for h, w in ((1, 1), (1, 300), (300, 1), (3, 5), (40, 60)):
        for shapes in (("rotated-rectangle",), ("circle", "ellipse")):
            for count in (1, 7):
                approximate(rng.random((h, w, 3)), RelaxOptions(count=count, shapes=shapes, seed=cases, iterations=60,
                                                                alpha=None if count == 7 else 0.5, brush=bristle))
                cases += 1
    for painting in extreme_paintings():
        if "vertex" in painting.header.names:
            continue
        try:
            approximate(rng.random((12, 16, 3)), RelaxOptions(iterations=2, seed=cases), start=painting)
            cases += 1
        except (StrokeError, ValueError):
            pass
    return cases


def segment_hostile() -> int:
    """The photo analysis's kernels (Lab, SLIC, its blur, the segment moments) on images of 1 x 1 up, flat,
    NaN-free noise and extreme values, and more centres than pixels."""
    from strokefmt.imaging.flow import _ilk
    from strokefmt.imaging.gaussian import box_plane, gaussian_plane, resize_down
    from strokefmt.imaging.graph_segments import felzenszwalb
    from strokefmt.imaging.lab import image_lab
    from strokefmt.imaging.moments import vectorize
    from strokefmt.imaging.sampling import sample_bilinear, sample_rgb
    from strokefmt.imaging.slic import slic_lab

    rng = np.random.default_rng(1)
    cases = 0
    for h, w in ((1, 1), (1, 40), (40, 1), (2, 3), (17, 33), (50, 70)):
        for rgb in (np.zeros((h, w, 3)), rng.random((h, w, 3)), rng.uniform(-1e6, 1e6, (h, w, 3))):
            lab = image_lab(rgb)
            image_lab(rgb.astype(np.float32))
            for sigma, mode in ((0.5, "mirror"), ((7.0, 0.0), "reflect"), (30.0, "mirror")):
                gaussian_plane(rgb[..., 0].astype(np.float32), sigma, mode)
                gaussian_plane(rgb[..., 0].astype(np.float32), sigma, mode, rows=rng.random(h) < 0.3)
            resize_down(rgb[..., 1].astype(np.float32), (max(1, h // 3), max(1, w // 3)))
            box_plane(rgb[..., 2].astype(np.float32), 15)
            box_plane(rgb[..., 2], 40, "reflect")
            felzenszwalb(rgb, 30.0, 0.8, 3)
            if min(h, w) >= 2:  # (the flow's warps take planes of 2 x 2 up)
                plane = rgb[..., 0].astype(np.float32)
                _ilk(plane, plane[::-1].copy(), rng.uniform(-1e6, 1e6, (2, h, w)).astype(np.float32), 7, 2)
            points = rng.uniform(-1e6, 1e6, (2, 50))
            sample_rgb(rgb.astype(np.float32), *points)
            sample_bilinear(rgb[..., 0], *points)
            for n, sigma in ((1, 0.0), (max(1, h * w // 20), 0.5), (h * w * 4, 2.0)):
                labels = slic_lab(lab, n, compactness=5.0, sigma=sigma)
                vectorize(np.unique(labels, return_inverse=True)[1].reshape(h, w), lab)
                cases += 1
    return cases + guo_hostile()


def guo_hostile() -> int:
    """Guo's quilting, compass, direction synthesis and piece borders on samples of one block or cell,
    candidates at the sample's edges, one cell, one label."""
    from strokefmt.methods.guo.direction import compass, synthesize
    from strokefmt.methods.guo.quilt import quilt
    from strokefmt.methods.guo.segment import _compiled_neighbours

    rng = np.random.default_rng(2)
    cases = 0
    for size, h, w in ((4, 4, 4), (8, 1, 30), (9, 50, 3), (16, 40, 40)):
        quilt(rng.random((size, size, 3)), h, w, block=size, seed=cases, needed=rng.random((h, w)) > 0.5)
        cases += 1
    for cell in (4, 8):
        compass(rng.normal(50, 20, (cell * 2, cell * 3, 3)), (0, 0, cell * 3, cell * 2), cell, bins=3)
        cases += 1
    for shape, rows, cols in (((1, 1), 1, 1), ((1, 5), 9, 2), ((4, 4), 1, 40), ((6, 2), 30, 30)):
        synthesize(rng.random(shape) * 180, rows, cols, radius=2, seed=cases)
        cases += 1
    for labels in (np.zeros((1, 1), np.int64), rng.integers(0, 3, (1, 50)), rng.integers(0, 40, (30, 30))):
        _compiled_neighbours(labels, rng.random(int(labels.max()) + 1) < 0.5)
        cases += 1
    return cases


def main(folders) -> None:
    corpus = [ROOT / "spec" / "conformance", *map(Path, folders)]
    drawn = render_all(files(corpus)) + render_extremes()
    cases = relax_hostile()
    segmented = segment_hostile()
    print(f"sanitize: {drawn} renders of the corpora, {cases} relaxations, {segmented} photo analyses, no report")


if __name__ == "__main__":
    main(sys.argv[1:])
