// The header's rules (spec/FORMAT.md 1.2-1.6, 7) and the value rules of a run of records (1.2-1.4, 1.7).

import { FormatError } from "./errors.js";

export const TYPES = {
  f32: [4, "Float32"], f64: [8, "Float64"], i8: [1, "Int8"], i16: [2, "Int16"], i32: [4, "Int32"],
  i64: [8, "BigInt64"], u8: [1, "Uint8"], u16: [2, "Uint16"], u32: [4, "Uint32"], u64: [8, "BigUint64"],
};
export const INT_RANGE = {
  i8: [-(2n ** 7n), 2n ** 7n - 1n], i16: [-(2n ** 15n), 2n ** 15n - 1n], i32: [-(2n ** 31n), 2n ** 31n - 1n],
  i64: [-(2n ** 63n), 2n ** 63n - 1n], u8: [0n, 2n ** 8n - 1n], u16: [0n, 2n ** 16n - 1n],
  u32: [0n, 2n ** 32n - 1n], u64: [0n, 2n ** 64n - 1n],
};
export const CORE = [["x", "f32"], ["y", "f32"], ["r", "f32"], ["g", "f32"], ["b", "f32"], ["a", "f32"],
  ["size", "f32"], ["direction", "f32"], ["shape", "u16"]];
// name: [type, low, high] (a range only where the spec gives one; null: unbounded on that side)
export const STANDARD = {
  thinness: ["f32", 0, 1], lambda1: ["f32", 0, null], lambda2: ["f32", 0, null], xa: ["f32"], ya: ["f32"],
  xb: ["f32"], yb: ["f32"], xc: ["f32"], yc: ["f32"], na: ["u32"], nb: ["u32"], nc: ["u32"], area: ["u32"],
  class: ["u8", 0, 3], level: ["u16"], group: ["i32"], pair: ["i32"], layer: ["i32"], id: ["i64"],
  bend: ["f32", 0, null], unit: ["u8", 0, 2], vertex: ["u16", 0, 65535], shade: ["u8", 0, 4],
};
export const COLOUR = {
  srgb: [[0, 1], [0, 1], [0, 1]], "linear-srgb": [[0, null], [0, null], [0, null]],
  lab: [[0, 100], [null, null], [null, null]],
};
export const UNITS = ["px", "mm", "cm", "in", "pt", "1"];
export const DEFAULT_BRUSHES = ["circle", "ellipse", "rect", "line", "points", "polygon", "curve", "cone",
  "legacy", "curved"];
export const MIB = 1 << 20;
export const LIMITS = { header: 16 * MIB, line: MIB, chunk: 16 * MIB, columns: 1024, brushes: 65536, depth: 64 };
const COLUMN_NAME = /^[a-z_][a-z0-9_]{0,31}$/;
const BRUSH_NAME = /^[a-z][a-z0-9_-]*(:[A-Za-z0-9_.+-][A-Za-z0-9_.+/-]*)?$/;
const META_KEY = /^[a-z][a-z0-9_-]{0,63}$/;
const CONTROL = /[\x00-\x1f\x7f]/;

/** Record `i`'s width from its length and thinness F (spec 1.3: size * sqrt((1 - F) / (1 + F)); without a
 * thinness column F = 0.8, a 1:3 stroke), read from columns by name (render.js's columnsOf). */
export function strokeWidth(cols, i) {
  const thin = Math.min(Math.max(cols.thinness ? cols.thinness[i] : 0.8, 0), 0.999);
  return cols.size[i] * Math.sqrt((1 - thin) / (1 + thin));
}

export const isObject = (v) => typeof v === "object" && v !== null && !Array.isArray(v);
const finite = (v) => typeof v === "number" && Number.isFinite(v);
const own = (o, k) => Object.prototype.hasOwnProperty.call(o, k);

/** Every header rule; returns the header with `columns` as [name, type] pairs and its record `layout`. */
export function checkHeader(h) {
  if (!(finite(h.width) && finite(h.height) && h.width > 0 && h.height > 0)) {
    throw new FormatError("header", "the canvas needs a positive width and height");
  }
  if (!UNITS.includes(h.units)) throw new FormatError("header", `unknown units ${JSON.stringify(h.units)}`);
  if (typeof h.colorspace !== "string" || !own(COLOUR, h.colorspace)) {
    throw new FormatError("header", `unknown colour space ${JSON.stringify(h.colorspace)}`);
  }
  const bg = h.background;
  if (!Array.isArray(bg) || bg.length !== 4 || !bg.every(finite)) {
    throw new FormatError("header", "the background is four finite numbers");
  }
  [...COLOUR[h.colorspace], [0, 1]].forEach(([lo, hi], i) => {
    if ((lo !== null && bg[i] < lo) || (hi !== null && bg[i] > hi)) {
      throw new FormatError("value", `background value ${bg[i]} is out of range`);
    }
  });
  const names = h.brushes.map((b) => b.name);
  for (const b of h.brushes) {
    if (typeof b.name !== "string" || b.name.length > 255 || !BRUSH_NAME.test(b.name)) {
      throw new FormatError("header", `bad brush name ${JSON.stringify(b.name)}`);
    }
    if (b.name.startsWith("texture:") && typeof b.params.path !== "string") {
      throw new FormatError("header", "a texture brush needs a path");
    }
  }
  if (new Set(names).size !== names.length) throw new FormatError("header", "a brush name appears twice");
  if (!isObject(h.meta) || !Object.keys(h.meta).every((k) => META_KEY.test(k))) {
    throw new FormatError("header", "bad meta key");
  }
  if (!Array.isArray(h.history) || !h.history.every((x) => typeof x === "string" && !CONTROL.test(x))) {
    throw new FormatError("header", "history is strings without control characters");
  }
  checkColumns(h.columns, names.length);
  h.layout = layoutOf(h.columns);
  return h;
}

function checkColumns(cols, brushes) {
  if (cols.length > LIMITS.columns) throw new FormatError("limit", "more than 1024 columns");
  const types = new Map();
  for (const [name, type] of cols) {
    if (typeof name !== "string" || !COLUMN_NAME.test(name) || types.has(name)) {
      throw new FormatError("column", `bad or repeated column name ${JSON.stringify(name)}`);
    }
    if (typeof type !== "string" || !own(TYPES, type)) {
      throw new FormatError("column", `unknown type ${JSON.stringify(type)}`);
    }
    types.set(name, type);
  }
  if (CORE.some(([name]) => !types.has(name))) throw new FormatError("column", "a core column is missing");
  if (!types.get("shape").startsWith("u")) throw new FormatError("column", "shape must be unsigned");
  if (brushes > LIMITS.brushes) throw new FormatError("limit", "more than 65536 brushes");
  if (BigInt(brushes - 1) > INT_RANGE[types.get("shape")][1]) {
    throw new FormatError("column", "more brushes than the shape column can index");
  }
}

/** Each column's offset and size in a packed little-endian record, and the record's size. */
export function layoutOf(columns) {
  let offset = 0;
  const fields = columns.map(([name, type]) => {
    const field = { name, type, offset, size: TYPES[type][0], getter: `get${TYPES[type][1]}` };
    offset += field.size;
    return field;
  });
  return { fields, size: offset };
}

function bounds(h, name) {
  if (name === "a") return [0, 1];
  if (name === "size") return [0, null];
  if (name === "r" || name === "g" || name === "b") return COLOUR[h.colorspace]["rgb".indexOf(name)];
  const standard = STANDARD[name];
  return standard && standard.length === 3 ? standard.slice(1) : [null, null];
}

/** The value rules on `count` records packed in `bytes` from `start`; returns the last vertex (or the one given). */
export function checkValues(h, view, start, count, previousVertex) {
  const { fields, size } = h.layout;
  const values = new Float64Array(count);
  let vertex = previousVertex;
  for (const f of fields) {
    columnValues(view, f, start, count, size, values);
    const float = f.type === "f32" || f.type === "f64";
    const [lo, hi] = bounds(h, f.name);
    for (let i = 0; i < count && float; i++) {
      if (!Number.isFinite(values[i])) throw new FormatError("value", `${f.name} is not finite`);
    }
    for (let i = 0; i < count && (lo !== null || hi !== null); i++) {
      const v = values[i];
      if ((lo !== null && v < lo) || (hi !== null && v > hi)) {
        throw new FormatError("value", `${f.name} is out of range`);
      }
    }
    if (f.name === "shape") {
      for (let i = 0; i < count; i++) {
        if (values[i] >= h.brushes.length) throw new FormatError("shape", "a shape index outside the brush table");
      }
    }
    if (f.name === "vertex" && count) vertex = checkVertices(values, previousVertex);
  }
  return vertex;
}

function checkVertices(values, previousVertex) {
  let before = previousVertex === null ? -1 : previousVertex;
  for (const v of values) {
    if (v !== 0 && v !== before + 1) throw new FormatError("value", "a vertex does not continue the path before it");
    before = v;
  }
  return before;
}

/** The values of column `field` of `count` records of `size` bytes packed from byte `start` of `view`, as
 * numbers (a 64-bit integer's the nearest double), into `out`: a loop of one DataView method a type, which
 * the engine compiles to a plain load (a method looked up by name a value costs ten times as much). */
export function columnValues(view, field, start, count, size, out = new Float64Array(count)) {
  const first = start + field.offset;
  const end = first + count * size;
  let i = 0;
  switch (field.type) {
    case "f32": for (let at = first; at < end; at += size) out[i++] = view.getFloat32(at, true); break;
    case "f64": for (let at = first; at < end; at += size) out[i++] = view.getFloat64(at, true); break;
    case "u8": for (let at = first; at < end; at += size) out[i++] = view.getUint8(at); break;
    case "u16": for (let at = first; at < end; at += size) out[i++] = view.getUint16(at, true); break;
    case "u32": for (let at = first; at < end; at += size) out[i++] = view.getUint32(at, true); break;
    case "i8": for (let at = first; at < end; at += size) out[i++] = view.getInt8(at); break;
    case "i16": for (let at = first; at < end; at += size) out[i++] = view.getInt16(at, true); break;
    case "i32": for (let at = first; at < end; at += size) out[i++] = view.getInt32(at, true); break;
    default: for (let at = first; at < end; at += size) out[i++] = Number(view[field.getter](at, true));  // 64-bit ints
  }
  return out;
}
