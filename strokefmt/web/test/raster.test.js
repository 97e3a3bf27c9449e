// Stamps drawn in script (raster.js): each row narrowed to the columns a stamp may reach, and a circle's,
// ellipse's or rect's pixels covered whole laid with no distance worked out, must give the pixels of weighing
// every pixel of the canvas by its distance to the outline (distanceOf, csrc/stamps.c's signed_distance): for
// every brush, at any direction (square to the axes too), size (under a pixel to past the canvas) and alpha.

import assert from "node:assert/strict";
import { test } from "node:test";

import { RASTER_BRUSHES, distanceOf, fillRaster, rasterOf, stampGeometry, stampRaster } from "../src/raster.js";

const [W, H] = [96, 72];
const BRUSHES = [...RASTER_BRUSHES];

function random(seed) {
  let state = seed;
  return () => {
    state = (state * 1103515245 + 12345) >>> 0;
    return state / 2 ** 32;
  };
}

/** `n` random stamps on a 48 x 36 canvas (drawn at 2 px a unit), a fifth of them square to the axes. */
function stamps(n, seed) {
  const next = random(seed);
  const cols = { x: [], y: [], size: [], direction: [], thinness: [], bend: [], a: [] };
  for (let i = 0; i < n; i++) {
    cols.x.push(next() * 56 - 4);
    cols.y.push(next() * 44 - 4);
    cols.size.push(i % 17 === 0 ? 0.3 + next() : i % 23 === 0 ? 60 + next() * 40 : 1 + next() * 18);
    cols.direction.push(i % 5 === 0 ? 90 * Math.floor(next() * 4) : next() * 360);
    cols.thinness.push(next() * 0.95);
    cols.bend.push((next() - 0.5) * 3);
    cols.a.push(i % 3 === 0 ? 1 : next());
  }
  return Object.fromEntries(Object.entries(cols).map(([k, v]) => [k, Float64Array.from(v)]));
}

/** Stamp i over every pixel of `raster`, coverage clip(0.5 - d, 0, 1), "over" in float32. */
function everyPixel(raster, cols, i, brush, params, view, rgb) {
  const s = stampGeometry(cols, i, brush, view, rgb);
  const distance = distanceOf(s, params, i);
  const px = raster.data;
  for (let y = 0; y < raster.h; y++) {
    for (let x = 0; x < raster.w; x++) {
      const c = Math.min(Math.max(0.5 - distance(x + 0.5 - s.cx, y + 0.5 - s.cy), 0), 1);
      if (c <= 0) continue;
      const [a, o] = [c * s.alpha, 4 * (y * raster.w + x)];
      for (let k = 0; k < 3; k++) px[o + k] = s.colour[k] * a + px[o + k] * (1 - a);
      px[o + 3] = a + px[o + 3] * (1 - a);
    }
  }
}

for (const brush of BRUSHES) {
  test(`${brush} stamps drawn row by row are those of weighing every pixel`, () => {
    const cols = stamps(120, BRUSHES.indexOf(brush) + 1);
    const view = { x: 0, y: 0, scale: 2 };
    const params = { sides: 5 };
    const [drawn, expected] = [rasterOf(W, H), rasterOf(W, H)];
    [drawn, expected].forEach((r) => fillRaster(r, [0.9, 0.85, 0.8], 1));
    for (let i = 0; i < cols.x.length; i++) {
      const rgb = [(i * 37) % 100 / 100, (i * 53) % 100 / 100, (i * 71) % 100 / 100];
      stampRaster(drawn, cols, i, brush, params, view, rgb);
      everyPixel(expected, cols, i, brush, params, view, rgb);
    }
    let worst = 0;
    for (let k = 0; k < drawn.data.length; k++) worst = Math.max(worst, Math.abs(drawn.data[k] - expected.data[k]));
    assert.ok(worst < 1e-5, `${brush}: ${worst}`);
    let painted = 0;
    for (let k = 0; k < drawn.data.length; k += 4) painted += drawn.data[k] !== Math.fround(0.9);
    assert.ok(painted > W * H * 0.3, `${brush}: ${painted} pixels painted`);  // (the stamps did draw)
  });
}

test("a stamp through a view: shifted and scaled as the canvas maps onto device pixels", () => {
  const cols = { x: [10], y: [8], size: [6], direction: [0], thinness: [0], bend: [1], a: [1] };
  const raster = rasterOf(40, 40);
  stampRaster(raster, cols, 0, "rect", {}, { x: 5, y: 4, scale: 4 }, [1, 0, 0]);
  // centre (20, 16) device pixels, 24 px square: columns 8..31 and rows 4..27 covered whole
  const at = (x, y) => raster.data[4 * (y * 40 + x)];
  assert.deepEqual([at(8, 4), at(31, 27), at(7, 16), at(32, 16), at(20, 3), at(20, 28)], [1, 1, 0, 0, 0, 0]);
});
