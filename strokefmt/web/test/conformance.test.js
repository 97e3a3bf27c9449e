// The whole conformance suite (spec/conformance): every file's outcome as expected.json says (the error code,
// or the count, columns and SHA-256 of the records packed as EXPECTED.md says).

import assert from "node:assert/strict";
import { createHash } from "node:crypto";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { fileURLToPath } from "node:url";

import { FormatError, StrokeStream, decode } from "../src/index.js";

const SUITE = fileURLToPath(new URL("../../../spec/conformance/", import.meta.url));
const NUMPY = { f32: "<f4", f64: "<f8", i8: "|i1", i16: "<i2", i32: "<i4", i64: "<i8", u8: "|u1", u16: "<u2",
  u32: "<u4", u64: "<u8" };

function expectations() {
  const out = Object.entries(JSON.parse(readFileSync(join(SUITE, "expected.json"), "utf8")))
    .map(([name, exp]) => [join(SUITE, name), name, exp]);
  for (const folder of readdirSync(join(SUITE, "gold")).sort()) {
    const dir = join(SUITE, "gold", folder);
    for (const [name, exp] of Object.entries(JSON.parse(readFileSync(join(dir, "expected.json"), "utf8")))) {
      out.push([join(dir, name), `gold/${folder}/${name}`, exp]);
    }
  }
  return out;
}

export const outcome = (bytes) => outcomeOf(() => decode(bytes));

/** decode() as the stream reader gives it, the bytes in pieces of `sizes` (cycled). */
export function streamed(bytes, sizes) {
  const stream = new StrokeStream();
  const parts = [];
  for (let at = 0, k = 0; at < bytes.length; k++) {
    const n = sizes[k % sizes.length];
    parts.push(...stream.push(bytes.subarray(at, at + n)));
    at += n;
  }
  parts.push(...stream.end());
  const records = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    records.set(p, at);
    at += p.length;
  }
  return { header: stream.header, count: stream.count, columns: stream.header.columns, records };
}

function outcomeOf(read) {
  let painting;
  try {
    painting = read();
  } catch (err) {
    if (!(err instanceof FormatError)) throw err;
    return { outcome: "error", code: err.code };
  }
  return { outcome: "ok", count: painting.count, columns: painting.columns.map(([n, t]) => [n, NUMPY[t]]),
    records_sha256: createHash("sha256").update(painting.records).digest("hex") };
}

const cases = expectations();
// piece sizes from a fixed generator: single bytes, a few, and whole kilobytes, so pieces end everywhere
const SIZES = Array.from({ length: 97 }, (_, i) => [1, 2, 3, 7, 64, 500, 4096][(i * 7919) % 7] + (i % 5));

test("the suite holds the files it should", () => {
  assert.ok(cases.length > 200, `${cases.length} files`);
  assert.ok(cases.some(([, , e]) => e.outcome === "error") && cases.some(([, , e]) => e.outcome === "ok"));
});

for (const [path, name, expected] of cases) {
  test(name, () => {
    const bytes = readFileSync(path);
    assert.deepEqual(outcome(bytes), expected);
    assert.deepEqual(outcomeOf(() => streamed(bytes, SIZES)), expected, "read as a stream, piece by piece");
  });
}
