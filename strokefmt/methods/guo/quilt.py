"""Image quilting (Efros and Freeman 2001), compiled: the grounding layer's texture synthesis (ground.py).

Blocks are laid in raster order, each the best of some random candidates over its overlap with what is laid,
joined along the minimum-error boundary cut.  The candidates are drawn in Python (numpy's generator, in the
order the blocks are laid); everything per block runs in our kernels (kernels/csrc/quilt.c), in the arithmetic
numpy and scipy did it in before (numpy's pairwise sum for the overlap error, scipy's running mean for the
softened seam), so the ground keeps its bytes.
"""

from __future__ import annotations

import numpy as np


def quilt(sample, h: int, w: int, *, block: int | None = None, candidates: int = 24, seed: int = 0,
          needed=None):
    """An (h, w, 3) texture grown from ``sample`` by image quilting with minimum-error boundary cuts.

    The sample's mean colour is laid flat and only its detail (the sample less its blur at a quarter of a
    block) is quilted: a nearly flat ground still has slow shading across a patch, and blocks of it side by
    side showed their rectangles in flat skies, whatever the seams.  Each block is the best of ``candidates``
    over its overlap with what is laid, and meets it along the cut of least squared difference (Efros and
    Freeman's dynamic programme), softened by a pixel.  With ``needed`` (h, w bool), blocks that cover none
    of it are not laid (a region's bounding box is mostly other regions).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Grounding layer
    synthesis"; Efros and Freeman, "Image Quilting", SIGGRAPH 2001, section 2.1.
    """
    from scipy import ndimage

    from strokefmt.kernels import _native

    rng = np.random.default_rng(seed)
    sample = np.asarray(sample, np.float64)
    sh, sw = sample.shape[:2]
    block = min(int(block or max(4, min(sh, sw) // 2)), sh, sw)
    overlap = max(2, block // 4)
    mean = sample.reshape(-1, 3).mean(axis=0)
    detail = sample - ndimage.gaussian_filter(sample, (block / 4, block / 4, 0), mode="reflect")
    step = block - overlap
    origins = [(y, x) for y in range(0, h, step) for x in range(0, w, step)
               if needed is None or needed[y:y + block, x:x + block].any()]
    draws = np.zeros((len(origins), 2, candidates), np.int64)
    for b in range(len(origins)):
        draws[b, 0] = rng.integers(0, sh - block + 1, candidates)
        draws[b, 1] = rng.integers(0, sw - block + 1, candidates)
    out = np.zeros((h + block, w + block, 3))
    origins = np.array(origins, np.int64).reshape(-1, 2)
    _native.quilt(np.ascontiguousarray(detail), sh, sw, origins, len(origins), draws, candidates, out, h + block,
                  w + block, block, overlap)
    return mean + out[:h, :w]

