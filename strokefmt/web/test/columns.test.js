// A column's values read out of packed records (header.js columnValues, which the reader's value checks and the
// renderer's columns use): every type at every offset of a record, against DataView's own reading.

import assert from "node:assert/strict";
import { test } from "node:test";

import { TYPES, columnValues, layoutOf } from "../src/header.js";

/** Records of one column of each type (in an order that puts each at an odd offset somewhere), filled with
 * random bytes: [layout, view, count]. */
function packed(order, count, seed) {
  const layout = layoutOf(order.map((type, k) => [`c${k}`, type]));
  const bytes = new Uint8Array(layout.size * count + 3);
  let state = seed;
  for (let i = 0; i < bytes.length; i++) {
    state = (state * 1103515245 + 12345) >>> 0;
    bytes[i] = state >>> 24;
  }
  return [layout, new DataView(bytes.buffer, 3, layout.size * count), count];
}

test("every type's values are DataView's, at any offset, from any record on", () => {
  const types = Object.keys(TYPES);
  for (const order of [types, [...types].reverse(), ["u8", ...types]]) {
    const [layout, view, count] = packed(order, 37, order.length);
    for (const field of layout.fields) {
      for (const start of [0, 5]) {
        const n = count - start;
        const got = columnValues(view, field, start * layout.size, n, layout.size);
        const want = Array.from({ length: n }, (_, i) =>
          Number(view[field.getter]((start + i) * layout.size + field.offset, true)));
        assert.deepEqual(Array.from(got), want, `${field.type} at offset ${field.offset}, from record ${start}`);
      }
    }
  }
});

test("the values go into the array given, and past its count it is left alone", () => {
  const [layout, view] = packed(["f32", "u16"], 10, 7);
  const out = new Float64Array(12).fill(-1);
  assert.equal(columnValues(view, layout.fields[1], 0, 10, layout.size, out), out);
  assert.deepEqual(Array.from(out.subarray(10)), [-1, -1]);
  assert.equal(out[3], view.getUint16(3 * layout.size + 4, true));
});
