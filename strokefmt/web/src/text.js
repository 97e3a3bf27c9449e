// The text encoding (spec/FORMAT.md 3): '#strokes 1.MINOR', '#key value' header lines, the column line, data
// lines of whitespace-separated values, '#end [COUNT]'.

import { FormatError } from "./errors.js";
import { CORE, DEFAULT_BRUSHES, INT_RANGE, LIMITS, STANDARD, checkHeader, checkValues, isObject } from "./header.js";
import { parseJSON } from "./json.js";

const FLOAT_TOKEN = /^[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?$/;
const NONFINITE_TOKEN = /^[+-]?(?:nan|inf|infinity)$/i;
const INT_TOKEN = /^[+-]?[0-9]+$/;
const END_LINE = /^#end(?:[ \t]+([0-9]+))?[ \t\r]*$/;
// the characters a header line's fields are split on and stripped of: what Python's str.split() takes for
// whitespace, as the spec's words 'whitespace-separated' are read by the reference and the second reader
const SPACE = "\\t\\n\\x0b\\x0c\\r\\x1c-\\x1f \\x85\\xa0\\u1680\\u2000-\\u200a\\u2028\\u2029\\u202f\\u205f\\u3000";
const SPLIT = new RegExp(`[${SPACE}]+`);
const STRIP = new RegExp(`^[${SPACE}]+|[${SPACE}]+$`, "g");
const split = (s) => s.split(SPLIT).filter((x) => x !== "");
const strip = (s) => s.replace(STRIP, "");
const utf8 = new TextDecoder("utf-8", { fatal: true });
const latin1 = (bytes) => {
  let s = "";
  for (let i = 0; i < bytes.length; i += 8192) s += String.fromCharCode(...bytes.subarray(i, i + 8192));
  return s;
};

/** The lines from `pos`: [line without its LF and one CR before it (Latin-1 text of its bytes), next position]. */
function* lines(data, pos) {
  for (;;) {
    const end = data.indexOf(0x0a, pos);
    if (end < 0) throw new FormatError("truncated", "the stream ends inside a line");
    if (end - pos > LIMITS.line) throw new FormatError("limit", "a line over 1 MiB");
    let stop = end;
    if (stop > pos && data[stop - 1] === 0x0d) stop--;
    yield [data.subarray(pos, stop), end + 1];
    pos = end + 1;
  }
}

/** A text member's header starting at `pos`: [header, position of its first data line]. */
export function readTextHeader(data, pos) {
  const it = lines(data, pos);
  let [first, next] = it.next().value;
  const m = /^#strokes ([0-9]+)\.([0-9]+)[ \t]*$/.exec(latin1(first));
  if (!m) throw new FormatError("header", "the first line is '#strokes MAJOR.MINOR'");
  if (BigInt(m[1]) !== 1n) throw new FormatError("version", `major version ${m[1]}; this reader reads 1`);
  const headerLines = [];
  let size = first.length + 1;
  for (;;) {
    if (next >= data.length) throw new FormatError("truncated", "the stream ends inside the header");
    const lf = data.indexOf(0x0a, next);
    const ahead = latin1(data.subarray(next, lf < 0 ? data.length - 1 : lf)).replace(/\r+$/, "");
    if (data[next] !== 0x23 || END_LINE.test(ahead)) break;
    const [line, after] = it.next().value;
    next = after;
    size += line.length + 1;
    if (size > LIMITS.header) throw new FormatError("limit", "a text header over 16 MiB");
    if (/^#end(?:[ \t]|$)/.test(latin1(line))) throw new FormatError("syntax", "a malformed #end line");
    try {
      headerLines.push(utf8.decode(line));
    } catch {
      throw new FormatError("header", "a header line is not UTF-8");
    }
  }
  return [checkHeader(textHeader(headerLines)), next];
}

/** One text member starting at `pos`: [header, records (Uint8Array), count, position after it]. */
export function readText(data, pos) {
  const [h, next] = readTextHeader(data, pos);
  return readData(h, data, next);
}

function textHeader(headerLines) {
  const last = headerLines[headerLines.length - 1];
  if (!headerLines.length || !last.startsWith("# ")) {
    throw new FormatError("header", "the last header line names the columns");
  }
  const names = split(last.slice(2));
  const h = { units: "px", colorspace: "srgb", background: [1, 1, 1, 1], meta: {}, history: [] };
  const brushes = [];
  const seen = new Set();
  let types = null;
  for (const line of headerLines.slice(0, -1)) {
    if (line === "#" || line.startsWith("# ")) continue;
    const m = /^#([a-z][a-z0-9_-]*)(?:[ \t](.*))?$/s.exec(line);
    if (!m || m[2] === undefined) throw new FormatError("header", `not a header line: ${line.slice(0, 40)}`);
    const [, key, value] = m;
    if (!["brush", "meta", "history"].includes(key) && seen.has(key)) {
      throw new FormatError("header", `#${key} appears twice`);
    }
    seen.add(key);
    if (key === "canvas") {
      const parts = split(value);
      if (parts.length !== 2 && parts.length !== 3) throw new FormatError("header", "#canvas W H [UNITS]");
      [h.width, h.height] = parts.slice(0, 2).map((p) => parseJSON(p, 0));
      h.units = parts.length === 3 ? parts[2] : "px";
    } else if (key === "colorspace") {
      h.colorspace = strip(value);
    } else if (key === "background") {
      h.background = split(value).map((p) => parseJSON(p, 0));
    } else if (key === "brush") {
      brushes.push(brushLine(value));
    } else if (key === "meta") {
      const space = value.indexOf(" ");
      const [mkey, mvalue] = space < 0 ? [value, ""] : [value.slice(0, space), value.slice(space + 1)];
      if (Object.hasOwn(h.meta, mkey)) throw new FormatError("header", `meta key ${mkey} appears twice`);
      Object.defineProperty(h.meta, mkey, { value: parseJSON(mvalue, LIMITS.depth - 2), enumerable: true });
    } else if (key === "history") {
      h.history.push(value);
    } else if (key === "types") {
      types = split(value);
    } else if (key === "strokes" || key === "end") {
      throw new FormatError("header", `#${key} inside a header`);
    } else {
      parseJSON(value, LIMITS.depth - 1);  // a field of a newer minor version: ignored, but JSON
    }
  }
  if (!Object.hasOwn(h, "width")) throw new FormatError("header", "no #canvas line");
  if (types !== null && types.length !== names.length) {
    throw new FormatError("header", "#types and the column line differ in length");
  }
  const known = new Map([...CORE, ...Object.entries(STANDARD).map(([n, s]) => [n, s[0]])]);
  h.columns = names.map((n, i) => [n, types ? types[i] : known.get(n) ?? "f32"]);
  h.brushes = brushes.length ? brushes : DEFAULT_BRUSHES.map((name) => ({ name, params: {} }));
  return h;
}

function brushLine(value) {
  const text = strip(value);
  const space = text.indexOf(" ");
  const [name, rest] = space < 0 ? [text, ""] : [text.slice(0, space), text.slice(space + 1)];
  const params = strip(rest) ? parseJSON(rest, LIMITS.depth - 2) : {};
  if (!isObject(params) || Object.hasOwn(params, "name")) {
    throw new FormatError("header", "brush parameters are a JSON object without a name");
  }
  return { name, params };
}

function readData(h, data, pos) {
  const rows = [];
  for (const [line, after] of lines(data, pos)) {
    if (line[0] === 0x23) {
      const declared = endLine(line);
      const records = packRows(h, rows);
      checkValues(h, new DataView(records.buffer), 0, rows.length, null);
      if (declared !== undefined && BigInt(declared) !== BigInt(rows.length)) {
        throw new FormatError("count", `#end ${declared}, the data hold ${rows.length} strokes`);
      }
      return [h, records, rows.length, after];
    }
    const fields = dataFields(h, line);
    if (fields) rows.push(fields);
  }
  throw new FormatError("truncated", "no #end");
}

/** A data line's values (null for a blank line); throws for a line of the wrong length. */
export function dataFields(h, line) {
  const fields = latin1(line).split(/[ \t\n\r\x0b\x0c]+/).filter((f) => f !== "");  // (ASCII space only)
  if (!fields.length) return null;
  if (fields.length !== h.columns.length) {
    throw new FormatError("syntax", `${fields.length} values for ${h.columns.length} columns`);
  }
  return fields;
}

/** The end line's declared count (undefined without one), or throws for any other '#' line after the data. */
export function endLine(line) {
  const m = END_LINE.exec(latin1(line));
  if (!m) throw new FormatError("syntax", "only '#end' may follow the data");
  return m[1];
}

export function packRows(h, rows) {
  const { fields, size } = h.layout;
  const out = new Uint8Array(rows.length * size);
  const view = new DataView(out.buffer);
  const names = h.brushes.map((b) => b.name);
  fields.forEach((f, k) => {
    const tokens = rows.map((row) => row[k]);
    const put = (i, v) => view[f.getter.replace("get", "set")](i * size + f.offset, v, true);
    if (f.name === "shape") {
      tokens.forEach((t, i) => {
        let name = null;
        try {
          name = utf8.decode(Uint8Array.from(t, (c) => c.charCodeAt(0)));
        } catch {
          // not UTF-8: no brush has this name
        }
        const index = names.indexOf(name);
        if (index < 0) throw new FormatError("shape", "a brush name not in the table");
        put(i, typeof INT_RANGE[f.type][0] === "bigint" && f.size === 8 ? BigInt(index) : index);
      });
    } else if (f.type === "f32" || f.type === "f64") {
      for (const t of tokens) {
        if (!FLOAT_TOKEN.test(t) && !NONFINITE_TOKEN.test(t)) throw new FormatError("syntax", `${t} is not a number`);
      }
      tokens.forEach((t, i) => put(i, nonfinite(t) ?? Number(t)));
    } else {
      const [lo, hi] = INT_RANGE[f.type];
      tokens.forEach((t, i) => {
        if (!INT_TOKEN.test(t)) throw new FormatError("syntax", `${t} is not an integer`);
        const v = BigInt(t.replace(/^\+/, ""));
        if (v < lo || v > hi) throw new FormatError("value", `${t} does not fit ${f.type}`);
        put(i, f.size === 8 ? v : Number(v));
      });
    }
  });
  return out;
}

function nonfinite(token) {
  if (!NONFINITE_TOKEN.test(token)) return null;
  if (/nan/i.test(token)) return NaN;
  return token.startsWith("-") ? -Infinity : Infinity;
}
