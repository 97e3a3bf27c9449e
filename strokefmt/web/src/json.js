// A strict JSON parser for stroke headers (spec/FORMAT.md 1.6, 2.1, 7): a member name twice in an object, a
// number that is not a finite binary64, a lone surrogate, and nesting past a depth are errors, which
// JSON.parse lets through.  Integers of 2**53 and more are read as floats, as the spec's reader does.

import { FormatError } from "./errors.js";

const NUMBER = /-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?/y;
const WHITE = /[ \t\n\r]*/y;
const ESCAPES = { '"': '"', "\\": "\\", "/": "/", b: "\b", f: "\f", n: "\n", r: "\r", t: "\t" };

/** Parse `text` as one JSON value nested at most `depth` deep; throws FormatError("header", ...). */
export function parseJSON(text, depth) {
  const parser = { text, pos: 0 };
  skip(parser);
  const value = parseValue(parser, depth, 0);
  skip(parser);
  if (parser.pos !== text.length) fail(`not JSON: extra text at ${parser.pos}`);
  return value;
}

function fail(message) {
  throw new FormatError("header", message);
}

function skip(p) {
  WHITE.lastIndex = p.pos;
  WHITE.exec(p.text);
  p.pos = WHITE.lastIndex;
}

function parseValue(p, depth, level) {
  const c = p.text[p.pos];
  if (c === "{" || c === "[") {
    if (level + 1 > depth) fail(`JSON nested more than ${depth} deep`);
    return c === "{" ? parseObject(p, depth, level + 1) : parseArray(p, depth, level + 1);
  }
  if (c === '"') return parseString(p);
  for (const [word, value] of [["true", true], ["false", false], ["null", null]]) {
    if (p.text.startsWith(word, p.pos)) {
      p.pos += word.length;
      return value;
    }
  }
  NUMBER.lastIndex = p.pos;
  const m = NUMBER.exec(p.text);
  if (!m) fail(`not JSON at ${p.pos}`);
  p.pos = NUMBER.lastIndex;
  const value = Number(m[0]);
  if (!Number.isFinite(value)) fail(`${m[0]} is not a finite binary64 number`);
  return value;
}

function parseObject(p, depth, level) {
  p.pos++;
  const out = {};
  const seen = new Set();
  skip(p);
  if (p.text[p.pos] === "}") {
    p.pos++;
    return out;
  }
  for (;;) {
    skip(p);
    if (p.text[p.pos] !== '"') fail(`not JSON: a member name expected at ${p.pos}`);
    const key = parseString(p);
    if (seen.has(key)) fail("a member name appears twice in an object");
    seen.add(key);
    skip(p);
    if (p.text[p.pos] !== ":") fail(`not JSON: ':' expected at ${p.pos}`);
    p.pos++;
    skip(p);
    Object.defineProperty(out, key, { value: parseValue(p, depth, level), enumerable: true, writable: true });
    skip(p);
    const c = p.text[p.pos++];
    if (c === "}") return out;
    if (c !== ",") fail(`not JSON: ',' or '}' expected at ${p.pos - 1}`);
  }
}

function parseArray(p, depth, level) {
  p.pos++;
  const out = [];
  skip(p);
  if (p.text[p.pos] === "]") {
    p.pos++;
    return out;
  }
  for (;;) {
    skip(p);
    out.push(parseValue(p, depth, level));
    skip(p);
    const c = p.text[p.pos++];
    if (c === "]") return out;
    if (c !== ",") fail(`not JSON: ',' or ']' expected at ${p.pos - 1}`);
  }
}

function parseString(p) {
  const text = p.text;
  let i = p.pos + 1;
  let out = "";
  for (;;) {
    if (i >= text.length) fail("not JSON: a string does not end");
    const c = text.charCodeAt(i);
    if (c === 0x22) break;
    if (c < 0x20) fail("not JSON: a control character in a string");
    if (c === 0x5c) {
      const e = text[i + 1];
      if (e === "u") {
        const hex = text.slice(i + 2, i + 6);
        if (!/^[0-9a-fA-F]{4}$/.test(hex)) fail("not JSON: a bad \\u escape");
        out += String.fromCharCode(parseInt(hex, 16));
        i += 6;
      } else if (e in ESCAPES) {
        out += ESCAPES[e];
        i += 2;
      } else {
        fail("not JSON: a bad escape");
      }
      continue;
    }
    out += text[i];
    i++;
  }
  p.pos = i + 1;
  if (!out.isWellFormed()) fail("not JSON: a lone surrogate is no character");
  return out;
}
