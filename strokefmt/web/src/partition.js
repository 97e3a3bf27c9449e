// The partition brushes (cone, legacy, curved: spec/FORMAT.md 1.5, strokefmt/render/partition.py): every pixel
// of the layer goes to the stroke of least distance, as csrc/partition.c weighs it; a pixel no stroke reaches
// within DEPTH goes to the least distant of the strokes whose centres are nearest it.

import { strokeWidth } from "./header.js";
import { isFloat } from "./surface.js";

const DEPTH = 2.5;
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

function distance2(q, dx, dy) {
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

/** Composite the partition of the records `strokes` over the whole of `ctx`'s canvas (device pixels), each
 * stroke's colour painted as `paintOf(r, g, b)` gives it (colour.js painter). */
export function drawPartition(ctx, cols, strokes, names, view, paintOf) {
  const { width: w, height: h } = ctx.canvas;
  const qs = geometry(cols, strokes, names, view.scale);
  const zbuf = new Float64Array(w * h).fill(Infinity);
  const owner = new Int32Array(w * h).fill(-1);
  const toPx = (x, y) => [(x - view.x) * view.scale, (y - view.y) * view.scale];
  qs.forEach((q, k) => {
    const reach = DEPTH * Math.max(q.a, q.b) + (q.kind === 2 ? Math.abs(q.curv) * (DEPTH * q.a) ** 2 : 0);
    const [x0, y0] = toPx(q.ox - reach, q.oy - reach);
    const [x1, y1] = toPx(q.ox + reach, q.oy + reach);
    for (let py = Math.max(0, Math.floor(y0)); py < Math.min(h, Math.ceil(y1)); py++) {
      const dy = view.y + (py + 0.5) / view.scale - q.oy;
      for (let px = Math.max(0, Math.floor(x0)); px < Math.min(w, Math.ceil(x1)); px++) {
        const d = distance2(q, view.x + (px + 0.5) / view.scale - q.ox, dy);
        const at = py * w + px;
        if (d <= DEPTH * DEPTH && d < zbuf[at]) [zbuf[at], owner[at]] = [d, k];
      }
    }
  });
  fillUnreached(owner, qs, w, h, view);
  const linear = isFloat(ctx);  // float16 values in 0..1 (surface.js), else bytes
  const image = linear ? ctx.getImageData(0, 0, w, h, { pixelFormat: "rgba-float16" }) : ctx.getImageData(0, 0, w, h);
  const [px, unit] = [image.data, linear ? 1 : 255];
  const colours = qs.map((q) => [...paintOf(cols.r[q.i], cols.g[q.i], cols.b[q.i]).map((v) => v * unit), cols.a[q.i]]);
  for (let at = 0; at < w * h; at++) {
    const [r, g, b, a] = colours[owner[at]];
    px[4 * at] = px[4 * at] * (1 - a) + r * a;
    px[4 * at + 1] = px[4 * at + 1] * (1 - a) + g * a;
    px[4 * at + 2] = px[4 * at + 2] * (1 - a) + b * a;
    px[4 * at + 3] = unit * (1 - (1 - px[4 * at + 3] / unit) * (1 - a));
  }
  ctx.putImageData(image, 0, 0);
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
    const [x, y] = [view.x + ((at % w) + 0.5) / view.scale, view.y + (Math.floor(at / w) + 0.5) / view.scale];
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
