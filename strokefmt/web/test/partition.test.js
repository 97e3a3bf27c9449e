// The partition brushes' owners (partition.js): each stroke weighs only the pixels of its own box, row by row;
// the owners must be those of weighing every pixel against every stroke (distance2, within DEPTH), for every
// kind, at any direction, bend and view.

import assert from "node:assert/strict";
import { test } from "node:test";

import { distance2, partitionOwners } from "../src/partition.js";

const NAMES = ["circle", "cone", "legacy", "curved"];
const DEPTH = 2.5;

/** `n` random strokes of the partition brushes on a 100 x 80 canvas, as render.js's columns. */
function strokes(n, seed) {
  let state = seed;
  const random = () => {
    state = (state * 1103515245 + 12345) >>> 0;
    return state / 2 ** 32;
  };
  const cols = { x: [], y: [], size: [], direction: [], shape: [], thinness: [], bend: [] };
  for (let i = 0; i < n; i++) {
    cols.x.push(random() * 100);
    cols.y.push(random() * 80);
    cols.size.push(2 + random() * 14);
    cols.direction.push(random() * 360);
    cols.shape.push(1 + (i % 3));
    cols.thinness.push(random() * 0.9);
    cols.bend.push((random() - 0.5) * 4);
  }
  return Object.fromEntries(Object.entries(cols).map(([k, v]) => [k, Float64Array.from(v)]));
}

/** Each pixel's owner by weighing it against every stroke, nearest first, ties to the earlier. */
function bruteForce(qs, view, w, h) {
  const owner = new Int32Array(w * h).fill(-1);
  for (let py = 0; py < h; py++) {
    for (let px = 0; px < w; px++) {
      let best = Infinity;
      qs.forEach((q, k) => {
        const d = distance2(q, view.x + (px + 0.5) / view.scale - q.ox, view.y + (py + 0.5) / view.scale - q.oy);
        if (d <= DEPTH * DEPTH && d < best) [best, owner[py * w + px]] = [d, k];
      });
    }
  }
  return owner;
}

for (const [label, view] of [["the whole canvas", { x: 0, y: 0, scale: 1.5 }],
  ["zoomed in off the origin", { x: 31.7, y: 22.1, scale: 6.3 }]]) {
  test(`every kind's owners are those of weighing every pixel, ${label}`, () => {
    const cols = strokes(60, 11);
    const records = Array.from({ length: 60 }, (_, i) => i);
    const [w, h] = [150, 120];
    const [qs, owner] = partitionOwners(cols, records, NAMES, view, w, h, true);
    const want = bruteForce(qs, view, w, h);
    let differ = 0;
    for (let i = 0; i < w * h; i++) differ += owner[i] !== want[i];
    assert.equal(differ, 0);
    assert.ok(owner.filter((k) => k >= 0).length > w * h * 0.3);  // (a test of something: a third reached)
  });
}
