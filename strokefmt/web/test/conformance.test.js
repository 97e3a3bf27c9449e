// The whole conformance suite (spec/conformance): every file's outcome as expected.json says (the error code,
// or the count, columns and SHA-256 of the records packed as EXPECTED.md says).

import assert from "node:assert/strict";
import { createHash } from "node:crypto";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { fileURLToPath } from "node:url";

import { FormatError, decode } from "../src/index.js";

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

export function outcome(bytes) {
  let painting;
  try {
    painting = decode(bytes);
  } catch (err) {
    if (!(err instanceof FormatError)) throw err;
    return { outcome: "error", code: err.code };
  }
  return { outcome: "ok", count: painting.count, columns: painting.columns.map(([n, t]) => [n, NUMPY[t]]),
    records_sha256: createHash("sha256").update(painting.records).digest("hex") };
}

const cases = expectations();

test("the suite holds the files it should", () => {
  assert.ok(cases.length > 200, `${cases.length} files`);
  assert.ok(cases.some(([, , e]) => e.outcome === "error") && cases.some(([, , e]) => e.outcome === "ok"));
});

for (const [path, name, expected] of cases) {
  test(name, () => {
    assert.deepEqual(outcome(readFileSync(path)), expected);
  });
}
