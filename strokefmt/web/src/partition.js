// The partition brushes (cone, legacy, curved: spec/FORMAT.md 1.5, strokefmt/render/partition.py): every pixel
// of the layer goes to the stroke of least distance, as csrc/partition.c weighs it; a pixel no stroke reaches
// within DEPTH goes to the least distant of the strokes whose centres are nearest it.

import { strokeWidth } from "./header.js";
import { lay, narrowSpan, yScale } from "./raster.js";

const DEPTH = 2.5;
const span = { lo: 0, hi: 0 };  // (rowSpan's, reused)
const NEAREST = 8;
const KIND = { cone: 0, legacy: 1, curved: 2 };
export const PARTITION_BRUSHES = Object.keys(KIND);

function geometry(cols, strokes, names, scale) {
  return strokes.map((i) => {
    const kind = KIND[names[cols.shape[i]]];
    const theta = (cols.direction[i] * Math.PI) / 180;
    const [ux, uy] = [Math.cos(theta), -Math.sin(theta)];
    const length = cols.size[i];
    const a = Math.max(length / 2, 0.5 / scale);
    const b = kind === 0 ? a : Math.max(strokeWidth(cols, i) / 2, 0.5 / scale);
    const parts = cols.xb && kind === 2;
    const [ox, oy] = parts ? [cols.xb[i], cols.yb[i]] : [cols.x[i], cols.y[i]];
    const curv = kind === 2 ? (cols.bend ? cols.bend[i] : 1) * curvature(cols, i, ux, uy, length, scale) : 0;
    return { i, kind, ux, uy, a, b, ox, oy, curv };
  });
}

function curvature(cols, i, ux, uy, length, scale) {
  const k = 1 / Math.max(length, 1e-9);
  if (!cols.xa) return k;
  const fits = [];
  for (const [px, py] of [[cols.xa[i], cols.ya[i]], [cols.xc[i], cols.yc[i]]]) {
    const [dx, dy] = [px - cols.xb[i], py - cols.yb[i]];
    const along = dx * ux + dy * uy;
    const across = dx * uy - dy * ux;
    if (Math.abs(along) > 0.5 / scale) fits.push(across / Math.max(along * along, 1e-9));
  }
  return fits.length ? fits.reduce((s, v) => s + v, 0) / fits.length : k;
}

export function distance2(q, dx, dy) {
  const along = dx * q.ux + dy * q.uy;
  const across = dx * q.uy - dy * q.ux;
  if (q.kind === 0) return (dx * dx + dy * dy) / (q.a * q.a);
  if (q.kind === 1) {
    const ratio = q.b / q.a;
    const [aa, cc] = [Math.abs(along), Math.abs(across)];
    const w = (ratio + (1 - ratio) * cc / (aa + cc + 1e-12)) / q.b;
    return (dx * dx + dy * dy) * w * w;
  }
  const bent = across - q.curv * along * along;
  return (along / q.a) ** 2 + (bent / q.b) ** 2;
}

/** Each pixel of stroke q's box (device pixels, within the w x h canvas) that it is nearer than the strokes before
 * (zbuf, within DEPTH), given to it (owner = k).  One loop a kind, so that the engine compiles each without the
 * kind's branches; the same arithmetic as distance2, pixel by pixel. */
function weigh(q, k, view, w, h, zbuf, owner) {
  const reach = DEPTH * Math.max(q.a, q.b) + (q.kind === 2 ? Math.abs(q.curv) * (DEPTH * q.a) ** 2 : 0);
  const [x0, x1] = [Math.max(0, Math.floor((q.ox - reach - view.x) * view.scale)),
    Math.min(w, Math.ceil((q.ox + reach - view.x) * view.scale))];
  const sy = yScale(view);
  const [y0, y1] = [Math.max(0, Math.floor((q.oy - reach - view.y) * sy)),
    Math.min(h, Math.ceil((q.oy + reach - view.y) * sy))];
  const { ux, uy, kind } = q;
  const [ia, ib, ratio, curv, most] = [1 / q.a, 1 / q.b, q.b / q.a, q.curv, DEPTH * DEPTH];
  // the stroke's own box: d <= DEPTH^2 puts |along| within DEPTH a (every kind: its weight is 1 / a at least)
  // and |across| within DEPTH a (cone), sqrt 2 DEPTH b (legacy: its weight times the distance is at least
  // |across| / (sqrt 2 b)) or DEPTH b plus the bend at the box's end (curved)
  const across = [DEPTH * q.a, Math.SQRT2 * DEPTH * q.b, DEPTH * q.b + Math.abs(curv) * (DEPTH * q.a) ** 2][kind];
  const along = DEPTH * q.a;
  for (let py = y0; py < y1; py++) {
    const dy = view.y + (py + 0.5) / sy - q.oy;
    if (!rowSpan(ux, uy, along, across, dy, span)) continue;  // the row's part of that box (1 px spare)
    const from = Math.max(x0, Math.floor((q.ox + span.lo - view.x) * view.scale - 0.5) - 1);
    const to = Math.min(x1, Math.ceil((q.ox + span.hi - view.x) * view.scale - 0.5) + 2);
    for (let px = from, at = py * w + from; px < to; px++, at++) {
      const dx = view.x + (px + 0.5) / view.scale - q.ox;
      let d;
      if (kind === 0) d = (dx * dx + dy * dy) * ia * ia;
      else {
        const along = dx * ux + dy * uy;
        const across = dx * uy - dy * ux;
        if (kind === 1) {
          const [aa, cc] = [Math.abs(along), Math.abs(across)];
          const scale = (ratio + (1 - ratio) * cc / (aa + cc + 1e-12)) * ib;
          d = (dx * dx + dy * dy) * scale * scale;
        } else {
          const bent = across - curv * along * along;
          d = (along * ia) ** 2 + (bent * ib) ** 2;
        }
      }
      if (d <= most && d < zbuf[at]) {
        zbuf[at] = d;
        owner[at] = k;
      }
    }
  }
}

/** The dx (canvas units) at which the point (dx, dy) from a stroke's centre lies within `along` of it along its
 * axis (ux, uy) and within `across` across it, into span as {lo, hi}; false when none. */
function rowSpan(ux, uy, along, across, dy, span) {
  span.lo = -Infinity;
  span.hi = Infinity;
  return narrowSpan(span, ux, dy * uy, along) && narrowSpan(span, uy, -dy * ux, across);
}

/** The partition of the records `strokes` over a w x h canvas of device pixels: [the strokes' geometry, the index
 * into `strokes` of each pixel's owner]; with `reachedOnly`, the pixels no stroke reaches within DEPTH are -1. */
export function partitionOwners(cols, strokes, names, view, w, h, reachedOnly = false) {
  const qs = geometry(cols, strokes, names, view.scale);
  const zbuf = new Float64Array(w * h).fill(Infinity);
  const owner = new Int32Array(w * h).fill(-1);
  qs.forEach((q, k) => weigh(q, k, view, w, h, zbuf, owner));
  if (!reachedOnly) fillUnreached(owner, qs, w, h, view);
  return [qs, owner];
}

/** Composite the partition of the records `strokes` over the whole of a raster (raster.js: premultiplied float32
 * values, device pixels), each stroke's colour painted as `paintOf(r, g, b)` gives it (colour.js painter), "over"
 * as strokefmt/render/partition.py lays it. */
export function drawPartition(raster, cols, strokes, names, view, paintOf) {
  const { w, h, data: px } = raster;
  const [qs, owner] = partitionOwners(cols, strokes, names, view, w, h);
  const colours = qs.map((q) => [...paintOf(cols.r[q.i], cols.g[q.i], cols.b[q.i]).map(Math.fround),
    Math.fround(cols.a[q.i])]);
  for (let at = 0; at < w * h; at++) {
    const [r, g, b, a] = colours[owner[at]];
    lay(px, 4 * at, 1, r, g, b, a);
  }
}

function fillUnreached(owner, qs, w, h, view) {
  const missing = [];
  for (let at = 0; at < w * h; at++) if (owner[at] < 0) missing.push(at);
  if (!missing.length) return;
  const cell = Math.max(8 / view.scale, Math.sqrt((w * h) / view.scale ** 2 / qs.length) * 2);
  const grid = new Map();
  qs.forEach((q, k) => {
    const key = `${Math.floor(q.ox / cell)},${Math.floor(q.oy / cell)}`;
    if (!grid.has(key)) grid.set(key, []);
    grid.get(key).push(k);
  });
  for (const at of missing) {
    const [x, y] = [view.x + ((at % w) + 0.5) / view.scale, view.y + (Math.floor(at / w) + 0.5) / yScale(view)];
    const [gx, gy] = [Math.floor(x / cell), Math.floor(y / cell)];
    const found = [];
    for (let ring = 0; found.length < NEAREST && ring <= 2 + (w + h) / (view.scale * cell); ring++) {
      for (let i = -ring; i <= ring; i++) {
        for (let j = -ring; j <= ring; j++) {
          if (Math.max(Math.abs(i), Math.abs(j)) === ring) found.push(...(grid.get(`${gx + i},${gy + j}`) ?? []));
        }
      }
    }
    let best = Infinity;
    for (const k of found) {
      const d = distance2(qs[k], x - qs[k].ox, y - qs[k].oy);
      if (d < best || (d === best && k < owner[at])) [best, owner[at]] = [d, k];
    }
  }
}
