"""Where the faces of a photo are: the "important parts" a painter draws in detail (Kasao and Miyata 4.4.2).

scikit-image's LBP cascade for frontal faces (skimage.feature.Cascade, the cascade shipped with
skimage.data); faces smaller than MIN_FACE of the photo's short side are not looked for (on the photos
tried, the cascade's false hits were all small).
"""

from __future__ import annotations

import numpy as np

MIN_FACE = 0.08


def face_boxes(rgb: np.ndarray) -> list:
    """The faces of ``rgb`` (h, w, 3 in [0, 1]) as (x0, y0, x1, y1) pixel boxes, slightly enlarged (hair and
    chin), in the order found."""
    from skimage import data
    from skimage.feature import Cascade

    h, w = rgb.shape[:2]
    least = max(24, int(MIN_FACE * min(h, w)))
    if least > min(h, w):
        return []
    found = Cascade(data.lbp_frontal_face_cascade_filename()).detect_multi_scale(
        img=np.clip(rgb[..., :3], 0, 1), scale_factor=1.2, step_ratio=1, min_size=(least, least),
        max_size=(min(h, w), min(h, w)))
    boxes = []
    for f in found:
        grow = 0.2 * f["width"]
        boxes.append((f["c"] - grow, f["r"] - grow, f["c"] + f["width"] + grow, f["r"] + f["height"] + grow))
    return boxes


def in_boxes(boxes: list, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Which points (x, y) lie in any of ``boxes``."""
    inside = np.zeros(np.shape(x), bool)
    for x0, y0, x1, y1 in boxes:
        inside |= (x >= x0) & (x < x1) & (y >= y0) & (y < y1)
    return inside
