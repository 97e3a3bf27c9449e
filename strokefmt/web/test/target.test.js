// Which steps of a painting go on the raster (target.js rasterSteps): all of a painting of stamps alone, else
// only runs of RASTER_RUN stamps or more, each putting the raster on the canvas and reading it back costing
// more than a few thousand of the canvas's own stamps.

import assert from "node:assert/strict";
import { test } from "node:test";

import { CANVAS, RASTER, RASTER_RUN, rasterSteps } from "../src/target.js";

test("a painting of stamps alone is all drawn on the raster", () => {
  assert.deepEqual([...rasterSteps([RASTER, RASTER, RASTER])], [1, 1, 1]);
  assert.deepEqual([...rasterSteps([])], []);
});

test("stamps a few at a time between paths stay on the canvas, a long run of them goes on the raster", () => {
  const few = [CANVAS, RASTER, RASTER, CANVAS, RASTER, CANVAS];
  assert.deepEqual([...rasterSteps(few)], [0, 0, 0, 0, 0, 0]);
  const long = [CANVAS, ...Array(RASTER_RUN).fill(RASTER), CANVAS, ...Array(RASTER_RUN - 1).fill(RASTER)];
  const got = rasterSteps(long);
  assert.equal(got[0], 0);
  assert.ok(got.subarray(1, RASTER_RUN + 1).every((v) => v === 1));
  assert.ok(got.subarray(RASTER_RUN + 1).every((v) => v === 0));
});
