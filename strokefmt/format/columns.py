"""The columns of the data model (spec 1.2-1.3): column types, the core columns, and the standard optional
columns with their units, meanings, ranges and the minor version that defined them.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Column type name -> little-endian numpy dtype string.
TYPES = {
    "f32": "<f4", "f64": "<f8",
    "i8": "i1", "i16": "<i2", "i32": "<i4", "i64": "<i8",
    "u8": "u1", "u16": "<u2", "u32": "<u4", "u64": "<u8",
}
FLOAT_TYPES = frozenset({"f32", "f64"})
UNSIGNED_TYPES = frozenset({"u8", "u16", "u32", "u64"})
#: The largest finite f32 (FLT_MAX): a value past it does not fit the core columns.
FLOAT32_MAX = 3.4028234663852886e38

#: The columns every stroke has, in their canonical order.
CORE_COLUMNS = ("x", "y", "r", "g", "b", "a", "size", "direction", "shape")


@dataclass(frozen=True)
class ColumnSpec:
    """Meaning of a standard column: its default type, unit and allowed range."""

    type: str
    unit: str
    meaning: str
    low: float | None = None
    high: float | None = None


#: Standard columns: meaning fixed by the spec (see spec/FORMAT.md, "Columns").
STANDARD_COLUMNS: dict[str, ColumnSpec] = {
    "x": ColumnSpec("f32", "canvas", "horizontal position of the stroke's centre, from the left edge"),
    "y": ColumnSpec("f32", "canvas", "vertical position of the stroke's centre, from the top edge"),
    "r": ColumnSpec("f32", "colour", "first colour component (red; L* in lab)"),
    "g": ColumnSpec("f32", "colour", "second colour component (green; a* in lab)"),
    "b": ColumnSpec("f32", "colour", "third colour component (blue; b* in lab)"),
    "a": ColumnSpec("f32", "1", "opacity, 0 transparent to 1 opaque", 0.0, 1.0),
    "size": ColumnSpec("f32", "canvas", "length of the stroke along its direction (a circle's diameter)", 0.0),
    "direction": ColumnSpec("f32", "degree", "angle of the stroke's long axis, counter-clockwise on the displayed image from +x"),
    "shape": ColumnSpec("u16", "index", "index into the header's brush table"),
    "thinness": ColumnSpec("f32", "1", "F_j = (l1 - l2) / (l1 + l2), Kasao Equation 1; 0 round, towards 1 thin", 0.0, 1.0),
    "lambda1": ColumnSpec("f32", "canvas^2", "variance of the segment's pixels along the primary axis", 0.0),
    "lambda2": ColumnSpec("f32", "canvas^2", "variance of the segment's pixels along the secondary axis", 0.0),
    "xa": ColumnSpec("f32", "canvas", "x of the centroid of curvature part A"),
    "ya": ColumnSpec("f32", "canvas", "y of the centroid of curvature part A"),
    "xb": ColumnSpec("f32", "canvas", "x of the centroid of curvature part B"),
    "yb": ColumnSpec("f32", "canvas", "y of the centroid of curvature part B"),
    "xc": ColumnSpec("f32", "canvas", "x of the centroid of curvature part C"),
    "yc": ColumnSpec("f32", "canvas", "y of the centroid of curvature part C"),
    "na": ColumnSpec("u32", "pixel", "number of pixels in part A"),
    "nb": ColumnSpec("u32", "pixel", "number of pixels in part B"),
    "nc": ColumnSpec("u32", "pixel", "number of pixels in part C"),
    "area": ColumnSpec("u32", "pixel", "N_j, number of pixels in the segment"),
    "class": ColumnSpec("u8", "enum", "0 none, 1 edge, 2 homogeneous, 3 high contrast", 0, 3),
    "level": ColumnSpec("u16", "count", "merging iteration n at which a type-2 area was fixed (0: not merged)"),
    "group": ColumnSpec("i32", "id", "merged area the stroke belongs to (-1: none)"),
    "pair": ColumnSpec("i32", "id", "connected pair the stroke belongs to (-1: none)"),
    "layer": ColumnSpec("i32", "index", "layer the stroke is painted in; lower layers first"),
    "id": ColumnSpec("i64", "id", "identity of the stroke across paintings (animation)"),
    "bend": ColumnSpec("f32", "1", "A_user, curvature control of curved strokes (Kasao Eq. 7-8); 1 follows the segment", 0.0),
    "shade": ColumnSpec("u8", "enum", "shading of the stroke: 0 flat, 1 rim, 2 relief, 3 fade, 4 centre line", 0, 4),
    "unit": ColumnSpec("u8", "enum", "Algorithmic Painter unit: 0 unconnected segment, 1 merged, 2 connected", 0, 2),
    "vertex": ColumnSpec("u16", "index", "control point of a path stroke: 0 starts a stroke, k > 0 is the k-th "
                                         "point of the stroke the record before belongs to (at most 65,536 points, "
                                         "whatever the column's type: spec 7)", 0, 65535),
}

#: The minor version that defined each standard column (1.0 unless listed).
COLUMN_SINCE = {"shade": 1, "unit": 1, "vertex": 2}
