"""Segmentations kept in the user's cache, so the steps of Guo's pipeline segment each image once.

strokes-brushes segments the example painting, and so does img2strokes --method guo when it reads the
example's classes; img2strokes segments the photo, and strokes-render --fuse clusters the same photo again.
Each result is kept under the cache folder (strokefmt.format.cache) in ``segments/``, named by a hash of
the image's pixels, the options and :data:`SEGMENT_VERSION`, and read back only when it has the image's
shape and holds labels; anything else there is recomputed.  The newest :data:`KEEP` entries are kept.
"""

from __future__ import annotations

import hashlib
import io
import os
import zipfile

import numpy as np

#: Changes when the segmentation would give other labels for the same image and options.
SEGMENT_VERSION = "guo-segment-1"
#: Entries kept (a 1-megapixel photo's labels take tens of kilobytes).
KEEP = 64


def segments_folder() -> str:
    """Where kept segmentations live.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation" (what is kept).
    """
    from strokefmt.format.cache import cache_root
    return os.path.join(cache_root(), "segments")


def cached_labels(kind: str, image: np.ndarray, options, compute):
    """``compute()``'s label images (a tuple of (h, w) int32 arrays), or the ones kept for this image and
    options, of kind ``kind`` ("clusters", "regions"); what is computed is kept.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation" (the mean-shift clusters C_j and the regions R_i kept).
    """
    path = os.path.join(segments_folder(), _key(kind, image, options) + ".npz")
    kept = _read(path, image.shape[:2])
    if kept is not None:
        return kept
    labels = compute()
    _write(path, labels)
    return labels


def _key(kind: str, image: np.ndarray, options) -> str:
    digest = hashlib.blake2b(f"{SEGMENT_VERSION} {kind} {options!r} {image.shape} {image.dtype}\n".encode(),
                             digest_size=16)
    digest.update(np.ascontiguousarray(image).data)
    return digest.hexdigest()


def _read(path: str, shape):
    try:
        with np.load(path, allow_pickle=False) as data:
            labels = tuple(data[f"labels{k}"] for k in range(len(data.files)))
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):  # (a truncated entry is a broken zip)
        return None
    if not labels or any(a.dtype != np.int32 or a.shape != tuple(shape) or (a.size and a.min() < 0)
                         for a in labels):
        return None
    return labels


def _write(path: str, labels) -> None:
    """Keep ``labels`` (atomically; a cache that cannot be written is only slower)."""
    from strokefmt.format.atomic import AtomicOutput
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        buffer = io.BytesIO()
        np.savez_compressed(buffer, **{f"labels{k}": np.asarray(a, np.int32) for k, a in enumerate(labels)})
        with AtomicOutput(path) as out:
            out.write(buffer.getvalue())
        _prune(os.path.dirname(path))
    except OSError:
        pass


def _prune(folder: str) -> None:
    entries = sorted((e for e in os.scandir(folder) if e.name.endswith(".npz")), key=lambda e: e.stat().st_mtime)
    for entry in entries[:-KEEP]:
        try:
            os.unlink(entry.path)
        except OSError:
            pass
