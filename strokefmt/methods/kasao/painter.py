"""The Algorithmic Painter's analysis end to end: segments, Table 1, classes,
connections, and the three units as one stroke stream."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.imaging.moments import COLUMNS, vectorize
from strokefmt.methods.kasao.classify import HOMOGENEOUS, ClassifyOptions, classify
from strokefmt.methods.kasao.connect import CONNECTED, MERGED, UNCONNECTED, connect, vectorize_units
from strokefmt.methods.kasao.options import AlgorithmicOptions
from strokefmt.methods.kasao.segmentation import segment
from strokefmt.methods.kasao.split import split_areas

#: Which units a painting holds (img2strokes --units); the default is Figure 11's: with Figure 10's,
#: a merged area that surrounds others (the background around a head) is drawn as one stroke and
#: swallows them.
SELECTIONS = {
    "figure10": "fine segments for edges and contrast, merged segments for the homogeneous areas (Figure 10)",
    "figure11": "fine segments for edges and contrast, connected segments for the homogeneous areas (Figure 11c)",
    "unconnected": "every segment on its own",
    "merged": "the merged areas only",
    "connected": "the connected segments only",
    "all": "all three units, for strokes-select (unit, class, level)",
}
EXTRA = (*COLUMNS, "class", "level", "group", "pair", "unit", "bend")


@dataclass
class Analysis:
    """What the Algorithmic Painter found: the strokes, and the segments they come from (``labels`` (h, w),
    the image in L*a*b*, each segment's class and merged ``group``), for the styles that need the areas.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.2-3.4.
    """
    painting: Painting
    labels: np.ndarray
    lab: np.ndarray
    klass: np.ndarray
    group: np.ndarray


def paint(rgb: np.ndarray, o: AlgorithmicOptions | None = None) -> Painting:
    """Segment, vectorize, classify and connect ``rgb`` (h, w, 3 in [0, 1]) into strokes.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.1-3.6.
    """
    o = AlgorithmicOptions() if o is None else o
    return analyse(rgb, o).painting


def analyse(rgb: np.ndarray, o: AlgorithmicOptions | None = None) -> Analysis:
    """:func:`paint`, with the segments the strokes come from.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.1-3.6.
    """
    o = AlgorithmicOptions() if o is None else o
    if o.units not in SELECTIONS:
        raise StrokeError("usage", f"units {o.units!r}: use one of {', '.join(SELECTIONS)}")
    labels, lab = segment(rgb, n_segments=o.segments, compactness=o.compactness)
    base_header, base = vectorize(labels, lab)
    klass, level, group = classify(labels, lab, base, ClassifyOptions(ta=o.ta, adaptive=o.adaptive))
    pair = connect(labels, base, klass)
    header = Header(columns=default_columns(EXTRA), width=base_header.width, height=base_header.height,
                    colorspace="lab", background=base_header.background)
    header.validate()
    homogeneous = klass == HOMOGENEOUS
    parts = [_unit(header, base, UNCONNECTED, klass, level, group, pair)]
    # merged: one stroke per type-2 area, or per piece of an area that fills its stroke poorly
    mapping = np.where(homogeneous, group, -1)
    if homogeneous.any():
        if o.min_fill > 0:
            mapping = split_areas(labels, lab, mapping, base, o.min_fill)
        _, rec, ids = vectorize_units(labels, lab, mapping)
        first = _first_member(mapping, ids)
        parts.append(_unit(header, rec, MERGED, klass[first], level[first], group[first], np.full(len(ids), -1)))
    # connected: one stroke per pair, unpaired type-2 segments alone
    if homogeneous.any():
        single = homogeneous & (pair < 0)
        mapping = np.full(len(base), -1, np.int64)
        npairs = int(pair.max()) + 1 if (pair >= 0).any() else 0
        mapping[pair >= 0] = pair[pair >= 0]
        mapping[single] = npairs + np.arange(single.sum())
        _, rec, ids = vectorize_units(labels, lab, mapping)
        first = _first_member(mapping, ids)
        parts.append(_unit(header, rec, CONNECTED, klass[first], level[first], group[first],
                           np.where(ids < npairs, ids, -1)))
    strokes = np.concatenate(parts)
    unit = strokes["unit"]
    chosen = {
        "figure10": ((unit == UNCONNECTED) & (strokes["class"] != HOMOGENEOUS)) | (unit == MERGED),
        "figure11": ((unit == UNCONNECTED) & (strokes["class"] != HOMOGENEOUS)) | (unit == CONNECTED),
        "unconnected": unit == UNCONNECTED,
        "merged": unit == MERGED,
        "connected": unit == CONNECTED,
        "all": np.ones(len(strokes), bool),
    }[o.units]
    strokes = strokes[chosen]
    strokes["bend"] = o.bend
    # big strokes first: with partition brushes order only breaks ties, with stamps it matters
    strokes = strokes[np.argsort(-strokes["area"].astype(np.int64), kind="stable")]
    return Analysis(Painting(header, strokes), labels, lab, klass, group)


def _first_member(mapping, ids):
    """For each unit id, the first segment mapped to it."""
    first = np.full(int(ids.max()) + 1 if len(ids) else 0, -1, np.int64)
    segs = np.flatnonzero(mapping >= 0)
    first[mapping[segs][::-1]] = segs[::-1]
    return first[ids]


def _unit(header, rec, unit, klass, level, group, pair):
    out = np.zeros(len(rec), header.dtype)
    for name in rec.dtype.names:
        if name in header.names:
            out[name] = rec[name]
    out["shape"] = header.brush_index("legacy")
    out["class"], out["level"], out["group"], out["pair"] = klass, level, group, pair
    out["unit"] = unit
    return out
