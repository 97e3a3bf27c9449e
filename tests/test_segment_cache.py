"""The segmentation cache of Guo's pipeline (strokefmt/methods/guo/segment_cache.py)."""

import os

import numpy as np

from strokefmt.methods.guo import segment_cache
from strokefmt.methods.guo.segment import SegmentOptions, segment


def photo():
    from skimage import data, transform
    return transform.resize(data.astronaut() / 255, (120, 120), anti_aliasing=True).astype(np.float32)


def test_a_kept_segmentation_is_the_one_computed(tmp_path, monkeypatch):
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path))
    image = photo()
    first = segment(image, SegmentOptions())
    kept = sorted(os.listdir(tmp_path / "segments"))
    assert len(kept) == 2  # the clusters and the regions
    calls = []
    monkeypatch.setattr("strokefmt.methods.guo.segment.merge_clusters", lambda *a: calls.append(1))
    again = segment(image, SegmentOptions())
    assert calls == [] and all(np.array_equal(a, b) for a, b in zip(first, again))
    # another image is another entry
    other = image.copy()
    other[0, 0] = 1 - other[0, 0]
    monkeypatch.undo()
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path))
    segment(other, SegmentOptions())
    assert len(os.listdir(tmp_path / "segments")) == 4


def test_a_damaged_or_foreign_entry_is_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path))
    image = photo()
    expected = segment(image, SegmentOptions())
    for path in (tmp_path / "segments").iterdir():
        path.write_bytes(path.read_bytes()[:40])  # cut short: a zip without its directory
    assert all(np.array_equal(a, b) for a, b in zip(expected, segment(image, SegmentOptions())))
    for path in (tmp_path / "segments").iterdir():
        path.write_bytes(b"not an npz")
    assert all(np.array_equal(a, b) for a, b in zip(expected, segment(image, SegmentOptions())))
    wrong = np.full((3, 3), 7, np.int32)  # labels of another shape under the same name
    for path in (tmp_path / "segments").iterdir():
        np.savez(path, labels0=wrong)
    assert all(np.array_equal(a, b) for a, b in zip(expected, segment(image, SegmentOptions())))


def test_the_cache_keeps_its_newest_entries(tmp_path, monkeypatch):
    monkeypatch.setenv("STROKEFMT_CACHE", str(tmp_path))
    monkeypatch.setattr(segment_cache, "KEEP", 3)
    image = np.zeros((4, 4, 3), np.float32)
    for k in range(5):
        segment_cache.cached_labels("clusters", image, k, lambda: (np.zeros((4, 4), np.int32),))
    assert len(os.listdir(tmp_path / "segments")) == 3
