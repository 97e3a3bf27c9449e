// Stamps drawn in script, as strokes-render draws them: each pixel's coverage clip(0.5 - d, 0, 1) of its signed
// distance d (device pixels) to the brush's outline (strokefmt/render/stamp_numpy.py, csrc/stamps.c), laid
// "over" the premultiplied values of a Float32Array in float32, as the kernel lays them.  It is both nearer
// strokes-render than a canvas's own anti-aliasing and faster: a canvas's fill costs 1.5-7 us a stamp however few
// its pixels, a row of a stamp here a few nanoseconds a pixel.  The values are the blend's (linear light or sRGB,
// surface.js); a raster is put on a canvas and read back from one where a stroke the canvas draws comes between
// (target.js).

import { strokeWidth } from "./header.js";

/** The brushes drawn here (the rest on the canvas: paths, textures, partitions have their own modules). */
export const RASTER_BRUSHES = new Set(["circle", "ellipse", "rect", "line", "polygon", "points", "curve"]);

const POINTS_PER_STROKE = 9;
const GOLDEN = Math.PI * (3 - Math.sqrt(5));
const CURVE_SEGMENTS = 16;  // the curve brush's Bezier as a polyline (strokefmt/render/stamp_compiled.py)
const LINE_WIDTH = 1 / 12;

/** A raster of w x h pixels: premultiplied values, four a pixel. */
export const rasterOf = (w, h) => ({ w, h, data: new Float32Array(w * h * 4) });

/** Fill `raster` with a colour of values `rgb` (the blend's) and alpha `a`, premultiplied. */
export function fillRaster(raster, [r, g, b], a) {
  const px = raster.data;
  const [pr, pg, pb, pa] = [Math.fround(r * a), Math.fround(g * a), Math.fround(b * a), Math.fround(a)];
  for (let o = 0; o < px.length; o += 4) {
    px[o] = pr;
    px[o + 1] = pg;
    px[o + 2] = pb;
    px[o + 3] = pa;
  }
}

/** Stamp i of `cols` (its brush `brush`, with its table `params`) on `raster` through `view`, in the colour
 * `rgb` (the blend's values). */
export function stampRaster(raster, cols, i, brush, params, view, rgb) {
  const s = stampGeometry(cols, i, brush, view, rgb);
  const { reach } = s;
  const distance = FAST.has(brush) ? null : distanceOf(s, params, i);
  const [x0, x1] = [clamp(Math.floor(s.cx - reach), 0, raster.w), clamp(Math.ceil(s.cx + reach), 0, raster.w)];
  const [y0, y1] = [clamp(Math.floor(s.cy - reach), 0, raster.h), clamp(Math.ceil(s.cy + reach), 0, raster.h)];
  for (let py = y0; py < y1; py++) {
    const dy = py + 0.5 - s.cy;
    span(s, dy);  // the row's columns the brush may reach: dx in [within.lo, within.hi]
    const from = Math.max(x0, Math.ceil(s.cx + within.lo - 0.5));
    const to = Math.min(x1, Math.floor(s.cx + within.hi - 0.5) + 1);
    if (from >= to) continue;
    if (distance) overRow(raster, s, py, from, to, dy, distance);
    else fastRow(raster, s, py, from, to, dy);
  }
}

const clamp = (v, lo, hi) => Math.min(Math.max(v, lo), hi);

/** A view's device pixels to a canvas unit down (its scale across times its aspect, 1 unless given). */
export const yScale = (view) => view.scale * (view.aspect ?? 1);

/** Stamp i's geometry in device pixels, as strokefmt/render/geometry.py's to_pixels gives it (centre, direction,
 * half length and width, colour and alpha in float32 as the kernel takes them, and how far it reaches). */
export function stampGeometry(cols, i, brush, view, rgb) {
  const [sx, sy] = [view.scale, yScale(view)];
  const scale = Math.sqrt(sx * sy);  // (a size's pixels, as geometry.py's)
  const theta = (cols.direction[i] * Math.PI) / 180;
  const length = cols.size[i] * scale;
  let width = brush === "circle" ? length : strokeWidth(cols, i) * scale;
  if (brush === "line") width = Math.max(length * LINE_WIDTH, 1.0);
  const bend = cols.bend ? cols.bend[i] : 1;
  const reach = 1.0 + (brush === "curve" ? 0.5 * length + 0.5 * width + 0.25 * length * Math.abs(bend)
    : 0.5 * Math.hypot(length, width));
  const [a, b] = [Math.max(length / 2, 1e-6), Math.max(width / 2, 1e-6)];
  return {
    cx: (cols.x[i] - view.x) * sx, cy: (cols.y[i] - view.y) * sy, ux: Math.cos(theta), uy: -Math.sin(theta),
    a, b, brush, bend, reach, round: roundReach(brush, a),
    colour: [Math.fround(rgb[0]), Math.fround(rgb[1]), Math.fround(rgb[2])], alpha: Math.fround(cols.a[i]),
  };
}

/** The brushes whose rows are laid by fastRow: their distances inline, stepped along the row. */
const FAST = new Set(["circle", "ellipse", "rect", "line"]);

/** A row's offsets from the stamp's centre it may cover (span's, inner's), kept here rather than made a row. */
const within = { lo: 0, hi: 0 };

/** Lay the row `py`'s pixels [from, to) of a circle, ellipse, rect or line `s` over the raster: csrc/stamps.c's
 * cover_row and over_row, along and across stepping by ux and uy from pixel to pixel; the pixels a circle or
 * rect covers whole (its outline half a pixel away or more) laid with no distance worked out. */
function fastRow(raster, s, py, from, to, dy) {
  const row = py * raster.w;
  const kind = s.brush === "circle" ? 0 : s.brush === "ellipse" ? 1 : 2;
  inner(s, dy);
  const first = Math.min(Math.max(from, Math.ceil(s.cx + within.lo - 0.5)), to);
  const end = Math.max(Math.min(to, Math.floor(s.cx + within.hi - 0.5) + 1), first);
  edgeRow(raster.data, s, kind, row, from, first, dy);
  wholeRow(raster.data, s, row, first, end);
  edgeRow(raster.data, s, kind, row, end, to, dy);
}

/** The offsets dx of a row dy below circle, ellipse or rect `s`'s centre it covers whole, into `within`. */
function inner(s, dy) {
  const { ux, uy, a, b } = s;
  if (b <= 0.5 || a <= 0.5) {  // (none: every pixel's outline is under half a pixel away)
    within.lo = 1;
    within.hi = -1;
    return;
  }
  if (s.brush === "ellipse") {
    ellipseInner(s, dy);
    return;
  }
  if (s.brush === "circle") {
    const d2 = (a - 0.5) ** 2 - dy * dy;
    within.hi = d2 > 0 ? Math.sqrt(d2) : -1;
    within.lo = d2 > 0 ? -within.hi : 1;
    return;
  }
  within.lo = -Infinity;
  within.hi = Infinity;
  narrowSpan(within, ux, dy * uy, a - 0.5);
  narrowSpan(within, uy, -dy * ux, b - 0.5);
}

/** An ellipse's distance estimate d = (k - 1) k / |g| (k its level, (al / a)^2 + (ac / b)^2 = k^2, g the
 * level's gradient, |g| <= k / min(a, b)) is at most -(1 - k) min(a, b): at k <= 1 - 0.5 / min(a, b) a pixel is
 * covered whole.  That inner ellipse's chord on the row dy, a quadratic's roots in dx. */
function ellipseInner({ ux, uy, a, b }, dy) {
  const level = 1 - 0.5 / Math.min(a, b);  // (> 0: inner asks only of a and b over half a pixel)
  [within.lo, within.hi] = [1, -1];
  const [ia2, ib2] = [1 / (a * a), 1 / (b * b)];
  const qa = ux * ux * ia2 + uy * uy * ib2;
  const qb = 2 * dy * ux * uy * (ia2 - ib2);
  const qc = dy * dy * (uy * uy * ia2 + ux * ux * ib2) - level * level;
  const disc = qb * qb - 4 * qa * qc;
  if (disc <= 0) return;
  const root = Math.sqrt(disc);
  within.lo = (-qb - root) / (2 * qa) + 1e-9;  // (inside by a hair: the roots' rounding)
  within.hi = (-qb + root) / (2 * qa) - 1e-9;
}

/** The pixels [from, to) of a row covered whole: the stamp's colour at its alpha. */
function wholeRow(px, s, row, from, to) {
  const [r, g, b] = s.colour;
  const a = s.alpha;
  const keep = 1 - a;
  const end = (row + to) * 4;
  if (a >= 1) {
    for (let o = (row + from) * 4; o < end; o += 4) {
      px[o] = r;
      px[o + 1] = g;
      px[o + 2] = b;
      px[o + 3] = 1;
    }
    return;
  }
  for (let o = (row + from) * 4; o < end; o += 4) {
    px[o] = r * a + px[o] * keep;
    px[o + 1] = g * a + px[o + 1] * keep;
    px[o + 2] = b * a + px[o + 2] * keep;
    px[o + 3] = a + px[o + 3] * keep;
  }
}

/** The pixels [from, to) of a row by their distance to the outline of a circle (kind 0), ellipse (1) or rect
 * (2), a loop of its own for each (each then compiled for its one formula). */
function edgeRow(px, s, kind, row, from, to, dy) {
  if (from >= to) return;
  const dx0 = from + 0.5 - s.cx;
  const [along, across] = [dx0 * s.ux + dy * s.uy, dx0 * s.uy - dy * s.ux];
  const [o, end] = [(row + from) * 4, (row + to) * 4];
  if (kind === 0) circleEdge(px, s, o, end, along, across);
  else if (kind === 1) ellipseEdge(px, s, o, end, along, across);
  else boxEdge(px, s, o, end, along, across);
}

/** Lay coverage c (0.5 - d) of a stamp of colour (r, g, b) and alpha over the pixel at o. */
export function lay(px, o, c, r, g, b, alpha) {
  if (c <= 0) return;
  const w = (c < 1 ? c : 1) * alpha;
  const keep = 1 - w;
  px[o] = r * w + px[o] * keep;
  px[o + 1] = g * w + px[o + 1] * keep;
  px[o + 2] = b * w + px[o + 2] * keep;
  px[o + 3] = w + px[o + 3] * keep;
}

function circleEdge(px, s, o, end, along, across) {
  const { ux, uy, a, alpha } = s;
  const [r, g, b] = s.colour;
  for (; o < end; o += 4, along += ux, across += uy) {
    lay(px, o, 0.5 - (Math.sqrt(along * along + across * across) - a), r, g, b, alpha);
  }
}

function ellipseEdge(px, s, o, end, along, across) {
  const { ux, uy, a, b, alpha } = s;
  const [r, g, bl] = s.colour;
  const [ia, ib] = [1 / a, 1 / b];
  const [ia2, ib2, floor] = [ia * ia, ib * ib, a < b ? -a : -b];
  for (; o < end; o += 4, along += ux, across += uy) {
    const k = Math.sqrt(along * ia * (along * ia) + across * ib * (across * ib));
    const q = Math.sqrt(along * ia2 * (along * ia2) + across * ib2 * (across * ib2));
    lay(px, o, 0.5 - (k > 0 ? ((k - 1) * k) / (q > 1e-12 ? q : 1e-12) : floor), r, g, bl, alpha);
  }
}

function boxEdge(px, s, o, end, along, across) {
  const { ux, uy, a, b, alpha } = s;
  const [r, g, bl] = s.colour;
  for (; o < end; o += 4, along += ux, across += uy) {
    const qx = Math.abs(along) - a;
    const qy = Math.abs(across) - b;
    const ox = qx > 0 ? qx : 0;
    const oy = qy > 0 ? qy : 0;
    const most = qx > qy ? qx : qy;
    lay(px, o, 0.5 - (Math.sqrt(ox * ox + oy * oy) + (most < 0 ? most : 0)), r, g, bl, alpha);
  }
}

/** Lay the row `py`'s pixels [from, to) of stamp `s` over the raster, by its brush's `distance`. */
function overRow(raster, s, py, from, to, dy, distance) {
  const [r, g, b] = s.colour;
  for (let x = from, o = (py * raster.w + from) * 4; x < to; x++, o += 4) {
    lay(raster.data, o, 0.5 - distance(x + 0.5 - s.cx, dy), r, g, b, s.alpha);
  }
}

/** The signed distance (dx, dy) -> d of stamp `s`'s brush, its outline as csrc/stamps.c's signed_distance. */
export function distanceOf(s, params, i) {
  const { ux, uy, a, b } = s;
  switch (s.brush) {
    case "circle":
      return (dx, dy) => Math.hypot(dx * ux + dy * uy, dx * uy - dy * ux) - a;
    case "ellipse": {
      const [ia, ib, floor] = [1 / a, 1 / b, -Math.min(a, b)];
      return (dx, dy) => {
        const [al, ac] = [dx * ux + dy * uy, dx * uy - dy * ux];
        const k = Math.sqrt((al * ia) ** 2 + (ac * ib) ** 2);
        if (k <= 0) return floor;
        return ((k - 1) * k) / Math.max(Math.sqrt((al * ia * ia) ** 2 + (ac * ib * ib) ** 2), 1e-12);
      };
    }
    case "polygon": {
      const n = Math.max(3, Math.trunc(params.sides ?? 6));
      const [sector, half] = [(2 * Math.PI) / n, Math.PI / n];
      const apothem = a * Math.cos(half);
      return (dx, dy) => {
        const [al, ac] = [dx * ux + dy * uy, dx * uy - dy * ux];
        let local = (Math.atan2(ac, al) + half) % sector;
        if (local < 0) local += sector;  // (a floored modulo, as Python's)
        return Math.hypot(al, ac) * Math.cos(local - half) - apothem;
      };
    }
    case "points":
      return pointsDistance(s, i);
    case "curve":
      return curveDistance(s);
    default:  // rect, line
      return (dx, dy) => {
        const qx = Math.abs(dx * ux + dy * uy) - a;
        const qy = Math.abs(dx * uy - dy * ux) - b;
        const [ox, oy] = [qx > 0 ? qx : 0, qy > 0 ? qy : 0];
        const inner = qx > qy ? qx : qy;
        return Math.sqrt(ox * ox + oy * oy) + (inner < 0 ? inner : 0);
      };
  }
}

/** The points brush: POINTS_PER_STROKE dots scattered in its disc, the same at every size (geometry.py's
 * points_offsets, by the stroke's index), each max(a / 5, 0.6) pixels in radius. */
function pointsDistance(s, index) {
  const dot = Math.max(s.a / 5, 0.6);
  const offsets = [];
  for (let k = 0; k < POINTS_PER_STROKE; k++) {
    const rho = Math.sqrt((k + 0.5) / POINTS_PER_STROKE);
    const angle = k * GOLDEN + index * 2.399963;
    offsets.push([Math.cos(angle) * rho * s.a * 0.85, Math.sin(angle) * rho * s.a * 0.85]);
  }
  return (dx, dy) => {
    let best = Infinity;
    for (const [ox, oy] of offsets) best = Math.min(best, Math.hypot(dx - ox, dy - oy) - dot);
    return best;
  };
}

/** The curve brush: the distance to its Bezier's polyline, x = L/2 (2t - 1), y = 2 t (1 - t) bend L/2 in its
 * own frame, less half its width. */
function curveDistance(s) {
  const { ux, uy, a, b, bend } = s;
  const pts = [];
  for (let m = 0; m <= CURVE_SEGMENTS; m++) {
    const t = m / CURVE_SEGMENTS;
    pts.push([a * (2 * t - 1), 2 * t * (1 - t) * bend * a]);
  }
  return (dx, dy) => {
    const [al, ac] = [dx * ux + dy * uy, dx * uy - dy * ux];
    let best = Infinity;
    for (let m = 0; m + 1 < pts.length; m++) {
      const [[ax, ay], [bx, by]] = [pts[m], pts[m + 1]];
      const [vx, vy] = [bx - ax, by - ay];
      const h = Math.min(Math.max(((al - ax) * vx + (ac - ay) * vy) / Math.max(vx * vx + vy * vy, 1e-12), 0), 1);
      best = Math.min(best, Math.hypot(al - ax - h * vx, ac - ay - h * vy));
    }
    return best - b;
  };
}

/** The offsets dx from the centre of a row dy below it that stamp `s` may cover, into `within` (every other dx
 * lies outside its reach, as csrc/spans.h's row_span narrows a row): within a radius of the centre (circle,
 * polygon, points), or of its frame's box, |dx ux + dy uy| <= a + grow and |dx uy - dy ux| <= b + grow. */
function span(s, dy) {
  if (s.round > 0) {
    const d2 = s.round * s.round - dy * dy;
    within.hi = d2 < 0 ? -1 : Math.sqrt(d2);
    within.lo = d2 < 0 ? 1 : -within.hi;
    return;
  }
  within.lo = -Infinity;
  within.hi = Infinity;
  if (s.brush === "curve") return;
  const grow = s.brush === "ellipse" ? 1.5 : 0.5;
  narrowSpan(within, s.ux, dy * s.uy, s.a + grow);
  narrowSpan(within, s.uy, -dy * s.ux, s.b + grow);
}

/** How far from its centre a circle, polygon or points stamp reaches (0 for the others). */
function roundReach(brush, a) {
  if (brush === "circle") return a + 0.5;
  if (brush === "polygon") return a + 1.0;
  return brush === "points" ? a + Math.max(a / 5, 0.6) + 0.5 : 0;
}

/** Narrow `span` ({lo, hi}, empty when lo > hi) to the dx with |dx k + offset| <= limit; whether any is left.
 * (No allocation: it runs once a row of every stroke, here and in partition.js.) */
export function narrowSpan(span, k, offset, limit) {
  if (Math.abs(k) < 1e-12) {
    if (Math.abs(offset) > limit) {
      span.lo = 1;
      span.hi = -1;
    }
  } else {
    const [p, q] = [(-limit - offset) / k, (limit - offset) / k];
    span.lo = Math.max(span.lo, p < q ? p : q);
    span.hi = Math.min(span.hi, p < q ? q : p);
  }
  return span.lo <= span.hi;
}
