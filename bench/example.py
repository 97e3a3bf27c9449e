"""Speed of example-based painting (issue 6): a 1-megapixel photo in three layers, each stage
beside the time of its library call alone, measured in the same run.

    python bench/example.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
PAINTING = ROOT.parent / "shared" / "data" / "paintings" / "starry_night.jpg"


def clock(func, *args, **kwargs):
    t = time.perf_counter()
    out = func(*args, **kwargs)
    return time.perf_counter() - t, out


def main():
    from skimage import color, data, segmentation, transform
    t_import = time.perf_counter()
    from sklearn.cluster import MeanShift
    t_import = time.perf_counter() - t_import

    from strokefmt.imaging.imageio import encode_pixels, load_image
    from strokefmt.methods.guo import brushes, direction, segment
    from strokefmt.methods.guo.fusion import Fusion
    from strokefmt.methods.guo.library_files import write_library
    from strokefmt.methods.guo.painter import ExampleOptions, paint
    from strokefmt.render import render

    photo = transform.resize(data.astronaut() / 255, (1000, 1000), anti_aliasing=True).astype(np.float32)
    example = load_image(str(PAINTING), 10 ** 8)[..., :3] if PAINTING.exists() else \
        transform.resize(data.coffee() / 255, (640, 960)).astype(np.float32)
    print(f"## Example-based painting of a {photo.shape[1]} x {photo.shape[0]} photo, three layers")

    t_lib, library = clock(brushes.extract, example)
    t_felz, _ = clock(segmentation.felzenszwalb, example, scale=30, sigma=0.8, min_size=40)
    print(f"- brush library from the example ({len(library.brushes)} brushes): {t_lib:.2f} s; "
          f"its felzenszwalb call alone: {t_felz:.2f} s")

    o = segment.SegmentOptions()
    t_seg, (regions, clusters, lab) = clock(segment.segment, photo, o)
    small = color.rgb2lab(transform.resize(photo, (96, 96), anti_aliasing=True))
    yy, xx = np.mgrid[0:96, 0:96]
    feats = np.column_stack([small.reshape(-1, 3) / o.colour, xx.ravel() / 12, yy.ravel() / 12])
    seeds = np.unique(np.round(feats / 2) * 2, axis=0)
    t_ms, _ = clock(MeanShift(bandwidth=1.0, seeds=seeds).fit, feats)
    from strokefmt.methods.guo.meanshift import mean_shift_modes
    t_ours, _ = clock(mean_shift_modes, feats, seeds, 1.0)
    print(f"- segmentation ({clusters.max() + 1} clusters, {regions.max() + 1} regions): {t_seg:.2f} s; "
          f"its compiled mean shift {t_ours:.2f} s, scikit-learn's MeanShift fit of the same seeds {t_ms:.2f} s "
          f"(and {t_import:.2f} s to import it)")

    lab_ex = color.rgb2lab(example)
    t_compass, (angles, _) = clock(direction.compass, lab_ex, (0, 0, 160, 160), 16)
    t_synth, _ = clock(direction.synthesize, angles, 60, 60)
    print(f"- compass operator on a 10 x 10 cell rectangle: {t_compass:.2f} s; synthesis of a 60 x 60 grid: "
          f"{t_synth:.2f} s")

    t_paint, (painting, ground, _) = clock(paint, photo, library, example=example,
                                            options=ExampleOptions(layers=3))
    print(f"- painting (segmentation, ground, fields, seeds; {len(painting.strokes)} strokes): {t_paint:.2f} s")

    import tempfile
    with tempfile.TemporaryDirectory() as d:
        write_library(d, library)
        t_render, pixels = clock(render, painting, 1000, 1000, brush_folders=(d,), ground=ground)
        t_numpy, slow = clock(render, painting, 1000, 1000, brush_folders=(d,), ground=ground, backend="numpy")
    t_plain, _ = clock(render, painting, 1000, 1000, brush="ellipse")
    print(f"- render of the textured brushes (compiled texture kernel): {t_render:.2f} s; the numpy path: "
          f"{t_numpy:.2f} s (largest difference {np.abs(pixels - slow).max():.1e}); the same strokes as plain "
          f"ellipses: {t_plain:.2f} s")
    rgb = encode_pixels(pixels, "linear", "uint8")[..., :3]
    t_fuse, _ = clock(lambda: Fusion(photo, clusters, rgb).apply(rgb, 0, 0, 1000, 1000))
    print(f"- fusion: {t_fuse:.2f} s")
    total = t_paint + t_render + t_fuse
    print(f"- the photo painted (paint + render + fuse, the library made beforehand): {total:.1f} s "
          f"(target: under 20 s)")


if __name__ == "__main__":
    main()
