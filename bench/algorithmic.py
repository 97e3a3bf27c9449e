"""The Algorithmic Painter's stages (img2strokes --method kasao), each beside
the segmentation library call alone, measured in the same run.

The paper: 393 s segmentation, 415 s merging, 432 s connection, 595 s rendering
for 449 x 581 pixels on a Mobile Pentium III 866 MHz.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from strokefmt.imaging.moments import vectorize  # noqa: E402
from strokefmt.methods.kasao.classify import classify  # noqa: E402
from strokefmt.methods.kasao.connect import connect  # noqa: E402
from strokefmt.methods.kasao.painter import paint  # noqa: E402
from strokefmt.methods.kasao.segmentation import MAX_SEGMENTS, PIXELS_PER_SEGMENT, segment  # noqa: E402
from strokefmt.render import render  # noqa: E402


def timed(f):
    t = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t


def stages(img, label):
    from skimage.segmentation import slic
    h, w = img.shape[:2]
    _, t_slic = timed(lambda: slic(img, n_segments=min(h * w // PIXELS_PER_SEGMENT, MAX_SEGMENTS), compactness=5,
                                   sigma=0.5,
                                   convert2lab=True, start_label=0, channel_axis=-1))
    (labels, lab), t_seg = timed(lambda: segment(img))
    (header, rec), t_vec = timed(lambda: vectorize(labels, lab))
    (klass, level, group), t_cls = timed(lambda: classify(labels, lab, rec))
    _, t_con = timed(lambda: connect(labels, rec, klass))
    p, t_all = timed(lambda: paint(img))
    _, t_ren = timed(lambda: render(p, w, h))
    print(f"{label} ({len(rec)} segments): slic alone {t_slic:.2f} s | segmentation {t_seg:.2f} s, vectorization "
          f"{t_vec:.2f} s, merging {t_cls:.2f} s, connection {t_con:.2f} s; whole analysis {t_all:.2f} s; "
          f"rendering {t_ren:.2f} s")
    return p


def main():
    from skimage import data, transform
    img = transform.resize(data.astronaut() / 255.0, (581, 449), anti_aliasing=True).astype(np.float32)
    p = stages(img, "449 x 581")
    _, t8 = timed(lambda: render(p, 8000, round(8000 * 581 / 449), brush="curved"))
    print(f"  rendering at 8000 px wide (curved): {t8:.2f} s")
    big = transform.resize(data.astronaut() / 255.0, (3000, 4000), order=1).astype(np.float32)
    stages(big, "4000 x 3000 (12 Mpixel)")


if __name__ == "__main__":
    main()
