// The binary encoding (spec/FORMAT.md 2): magic, version, the JSON header, DATA chunks, DONE.

import { FormatError } from "./errors.js";
import { DEFAULT_BRUSHES, LIMITS, checkHeader, checkValues, isObject } from "./header.js";
import { parseJSON } from "./json.js";

const HEADER_MEMBER = /^[a-z][a-z0-9_-]*$/;
const utf8 = new TextDecoder("utf-8", { fatal: true });

function take(data, pos, n) {
  if (pos + n > data.length) throw new FormatError("truncated", "the stream ends before its end marker");
  return data.subarray(pos, pos + n);
}

const tag = (bytes) => String.fromCharCode(...bytes);

/** A binary member's header, its magic ending at `pos`: [header, position of its first chunk]. */
export function readBinaryHeader(data, pos) {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  take(data, pos, 6);
  const major = data[pos];
  const headerLength = view.getUint32(pos + 2, true);
  if (major !== 1) throw new FormatError("version", `major version ${major}; this reader reads 1`);
  if (headerLength > LIMITS.header) throw new FormatError("limit", "a header over 16 MiB");
  if (headerLength < 2) throw new FormatError("header", "a header of fewer than 2 bytes");
  let text;
  try {
    text = utf8.decode(take(data, pos + 6, headerLength));
  } catch (err) {
    if (err instanceof FormatError) throw err;
    throw new FormatError("header", "the header is not UTF-8");
  }
  return [headerOf(parseJSON(text, LIMITS.depth)), pos + 6 + headerLength];
}

/**
 * The chunk at `pos`: {records, n, next, vertex} for DATA (its values checked, the path continuing from
 * `vertex`), {done: true, next} for DONE (its count checked against `total`).
 */
export function readChunk(h, data, pos, vertex, total) {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const size = h.layout.size;
  const name = tag(take(data, pos, 4));
  if (name === "DONE") {
    take(data, pos + 4, 8);
    const declared = view.getBigUint64(pos + 4, true);
    if (declared !== BigInt(total)) {
      throw new FormatError("count", `DONE says ${declared} strokes, the chunks hold ${total}`);
    }
    return { done: true, next: pos + 12 };
  }
  if (name !== "DATA") throw new FormatError("corrupt", `chunk tag ${JSON.stringify(name)}`);
  take(data, pos + 4, 4);
  const n = view.getUint32(pos + 4, true);
  if (n === 0) throw new FormatError("corrupt", "an empty chunk");
  if (n * size > LIMITS.chunk) throw new FormatError("limit", "a chunk over 16 MiB");
  const records = take(data, pos + 8, n * size);
  return { records, n, next: pos + 8 + n * size, vertex: checkValues(h, view, pos + 8, n, vertex) };
}

/** One binary member whose magic ends at `pos`: [header, records (Uint8Array), count, position after it]. */
export function readBinary(data, pos) {
  const [h, first] = readBinaryHeader(data, pos);
  const parts = [];
  let total = 0;
  let vertex = null;
  for (let at = first; ;) {
    const chunk = readChunk(h, data, at, vertex, total);
    if (chunk.done) return [h, concat(parts, total * h.layout.size), total, chunk.next];
    parts.push(chunk.records);
    total += chunk.n;
    vertex = chunk.vertex;
    at = chunk.next;
  }
}

function headerOf(obj) {
  if (!isObject(obj) || !isObject(obj.canvas) || !Object.hasOwn(obj, "columns")) {
    throw new FormatError("header", "the header is an object with canvas and columns");
  }
  for (const key of Object.keys(obj)) {  // a newer minor version's members are ignored, but well named
    if (!HEADER_MEMBER.test(key)) throw new FormatError("header", `header member name ${JSON.stringify(key)}`);
  }
  const { canvas, columns } = obj;
  if (!Array.isArray(columns) || !columns.every((c) => Array.isArray(c) && c.length === 2)) {
    throw new FormatError("header", "columns are [name, type] pairs");
  }
  if (Object.keys(canvas).some((k) => !["width", "height", "units"].includes(k))) {
    throw new FormatError("header", "the canvas has width, height and units only");
  }
  const brushes = Object.hasOwn(obj, "brushes") ? obj.brushes : DEFAULT_BRUSHES.map((name) => ({ name }));
  if (!Array.isArray(brushes) || !brushes.every((b) => isObject(b) && Object.hasOwn(b, "name"))) {
    throw new FormatError("header", "brushes are objects with a name");
  }
  const get = (o, k, d) => (Object.hasOwn(o, k) ? o[k] : d);
  return checkHeader({
    width: get(canvas, "width"), height: get(canvas, "height"), units: get(canvas, "units", "px"),
    colorspace: get(obj, "colorspace", "srgb"), background: get(obj, "background", [1, 1, 1, 1]),
    brushes: brushes.map(({ name, ...params }) => ({ name, params })),
    columns: columns.map((c) => [c[0], c[1]]), meta: get(obj, "meta", {}), history: get(obj, "history", []),
  });
}

export function concat(parts, length) {
  if (parts.length === 1) return parts[0].slice();
  const out = new Uint8Array(length);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
