// Path strokes (spec/FORMAT.md 1.7) on a Canvas 2D context: the Catmull-Rom spline through the points, its
// width going from each point's size to the next's.  A span of constant width and paint is one Bezier of the
// canvas's own round line; a span whose width or paint changes is cut into the pieces strokes-render cuts it into
// (strokefmt/render/path_strokes.py: as many as keep the polyline within half a device pixel of the curve), each
// piece the hull of its two end discs, so the outline tapers as the renderer's segments of varying radius do.

import { css } from "./colour.js";
import { contextLike, isFloat } from "./surface.js";

/** Largest distance, in device pixels, of a piece from its span of the curve; most pieces to a span. */
const TOLERANCE = 0.5;
const MAX_PIECES = 64;

/** Draw the path stroke of records [first, first + n) on `ctx` (its transform the view's, `scale` device pixels
 * a canvas unit; `paintOf(r, g, b)` the values a colour is painted with, colour.js painter; `box` [x0, y0, x1,
 * y1], canvas units, holds all it paints): a `fill` stroke the polygon through its points, even-odd; else the
 * spline.  A translucent path is drawn on a layer of its own (cleared and laid on within its box only), each
 * piece at its alpha (linear from point to point, as its colour) replacing what lies under it there (a pixel
 * takes one piece's paint: pathPieces), then laid on: its Bezier pieces end square, and a disc at each
 * joint and end gives the round joins and caps, so no piece's cap reaches over its neighbour. */
export function drawPath(ctx, cols, first, n, brush, paintOf, scale, box) {
  const p = (k) => [cols.x[first + k], cols.y[first + k]];
  ctx.beginPath();
  if (brush === "fill") {
    for (let k = 0; k < n; k++) ctx.lineTo(...p(k));
    ctx.closePath();
    ctx.fill("evenodd");
    return;
  }
  let opaque = true;
  for (let k = 0; k < n; k++) opaque &&= cols.a[first + k] >= 1;
  const runs = pathRuns(pathPieces(cols, first, n, paintOf, opaque, scale));
  if (runs.length === 0) return;
  const pixels = opaque ? null : devicePixels(ctx, box);
  if (pixels && (pixels[2] === 0 || pixels[3] === 0)) return;
  const target = opaque ? ctx : pathLayer(ctx, pixels);
  target.lineJoin = "round";
  target.lineCap = opaque ? "round" : "butt";
  if (!opaque) jointDiscs(target, runs);
  for (const run of [...runs].reverse()) {  // the first piece on top: see pathPieces
    target.beginPath();
    if (run[0].capsule) {
      for (const { capsule } of run) hull(target, ...capsule);
      target.fillStyle = run[0].style ?? gradient(target, run[0]);
      paintOver(target, opaque, () => target.fill());
      continue;
    }
    target.moveTo(...spline(...run[0].segment, 0));
    for (const { segment: [a, b, c, d] } of run) {
      target.bezierCurveTo(b[0] + (c[0] - a[0]) / 6, b[1] + (c[1] - a[1]) / 6, c[0] - (d[0] - b[0]) / 6,
        c[1] - (d[1] - b[1]) / 6, c[0], c[1]);
    }
    target.strokeStyle = run[0].style;
    target.lineWidth = run[0].width;
    paintOver(target, opaque, () => target.stroke());
  }
  if (!opaque) layPathLayer(ctx, target, pixels);
}

/** A path's pieces, drawn from the last back to the first, each replacing what lies under it: where pieces
 * overlap, a pixel keeps the first one's paint, as the renderer's kernel gives a pixel covered whole by several
 * the first of them (and one at the rim the one that covers it most).  A span of constant width and paint is
 * one Bezier ({segment, width, style}); any other span is cut into the renderer's pieces ({capsule: [x0, y0, r0,
 * x1, y1, r1], ends: the paint at its ends, style: its paint where that is constant}), x, y and the radius along
 * the spline, the paint linear from point to point. */
function pathPieces(cols, first, n, paintOf, opaque, scale) {
  const point = (k) => {
    const i = first + Math.min(Math.max(k, 0), n - 1);
    return [cols.x[i], cols.y[i], cols.size[i] / 2];
  };
  const paintAt = (k) => [...paintOf(cols.r[first + k], cols.g[first + k], cols.b[first + k]),
    opaque ? 1 : cols.a[first + k]];
  const out = [];
  for (let k = 0; k + 1 < n; k++) {
    const segment = [point(k - 1), point(k), point(k + 1), point(k + 2)];
    const [from, to] = [paintAt(k), paintAt(k + 1)];
    const samePaint = from.every((v, i) => v === to[i]);
    if (samePaint && segment.every((v) => v[2] === segment[0][2])) {
      out.push({ segment, width: Math.max(2 * segment[0][2], 1e-3), style: css(from, from[3]) });
      continue;
    }
    const pieces = piecesOf(segment, scale);
    const along = (t) => from.map((v, i) => v + (to[i] - v) * t);
    const constant = samePaint ? css(from, from[3]) : null;
    let last = spline(...segment, 0);
    for (let j = 1; j <= pieces; j++) {
      const next = spline(...segment, j / pieces);
      const capsule = [last[0], last[1], Math.max(last[2], 0), next[0], next[1], Math.max(next[2], 0)];
      const ends = [along((j - 1) / pieces), along(j / pieces)];
      // (a gradient of no length paints nothing)
      const still = Math.hypot(next[0] - last[0], next[1] - last[1]) < 1e-9;
      out.push({ capsule, ends, style: constant ?? (still ? css(ends[1], ends[1][3]) : undefined) });
      last = next;
    }
  }
  return out;
}

/** A piece's paint along it, as the renderer's kernel gives a pixel the paint at its nearest point of the piece:
 * a linear gradient from one end to the other, padded past them with the ends' paint. */
function gradient(target, { capsule: [x0, y0, , x1, y1], ends: [from, to] }) {
  const paint = target.createLinearGradient(x0, y0, x1, y1);
  paint.addColorStop(0, css(from, from[3]));
  paint.addColorStop(1, css(to, to[3]));
  return paint;
}

/** Pieces for a span b -> c of the spline through a, b, c, d ([x, y, radius] in canvas units): a Hermite span strays
 * from its chord by about a quarter of its tangents' difference from the chord, and n pieces divide that by n
 * squared (path_strokes._pieces, in device pixels). */
function piecesOf([a, b, c, d], scale) {
  let stray = 0;
  for (const [from, to] of [[a, c], [b, d]]) {
    let sum = 0;
    for (let i = 0; i < 3; i++) sum += ((to[i] - from[i]) / 2 - (c[i] - b[i])) ** 2;
    stray = Math.max(stray, Math.sqrt(sum) * scale);
  }
  return Math.min(Math.max(Math.ceil(Math.sqrt(stray / 4 / TOLERANCE)), 1), MAX_PIECES);
}

/** The hull of the discs (x0, y0, r0) and (x1, y1, r1) as a closed subpath, always turning the same way, so
 * that a run of them filled nonzero is their union: the far arc of the first disc, the near arc of the second,
 * joined by their outer tangents (at the angle phi from the axis, cos phi = (r0 - r1) / distance). */
function hull(target, x0, y0, r0, x1, y1, r1) {
  const distance = Math.hypot(x1 - x0, y1 - y0);
  if (distance <= Math.abs(r0 - r1)) {  // one disc holds the other
    const [x, y, r] = r0 >= r1 ? [x0, y0, r0] : [x1, y1, r1];
    target.moveTo(x + r, y);
    target.arc(x, y, r, 0, 2 * Math.PI);
    return;
  }
  const axis = Math.atan2(y1 - y0, x1 - x0);
  const phi = Math.acos((r0 - r1) / distance);
  target.moveTo(x0 + r0 * Math.cos(axis + phi), y0 + r0 * Math.sin(axis + phi));
  target.arc(x0, y0, r0, axis + phi, axis - phi + 2 * Math.PI);
  target.arc(x1, y1, r1, axis - phi, axis + phi);
  target.closePath();
}

/** Consecutive pieces alike (both Beziers of one style and width, or both hulls of one style) are drawn as one. */
function pathRuns(pieces) {
  const runs = [];
  for (const piece of pieces) {
    const last = runs[runs.length - 1]?.[0];
    if (last && last.style !== undefined && last.style === piece.style && !last.capsule === !piece.capsule &&
      last.width === piece.width) {
      runs[runs.length - 1].push(piece);
    } else runs.push([piece]);
  }
  return runs;
}

/** A translucent path's round joins and caps where its Beziers end square: a disc at each run's start, in its
 * paint, and one at the path's end (a run of hulls has its own). */
function jointDiscs(target, runs) {
  const end = runs[runs.length - 1][runs[runs.length - 1].length - 1];
  const discs = runs.filter((run) => !run[0].capsule).map((run) => [spline(...run[0].segment, 0), run[0]]);
  if (!end.capsule) discs.push([spline(...end.segment, 1), end]);
  for (const [[x, y], { width, style }] of discs) {
    target.beginPath();
    target.arc(x, y, width / 2, 0, 2 * Math.PI);
    target.fillStyle = style;
    paintOver(target, false, () => target.fill());
  }
}

/** Paint the current path; on a translucent path's layer, its paint replaces what lies under it rather than
 * lying over it: what it covers is cleared first, then its paint added ("lighter"), so a pixel it covers in
 * part, by c, is the mix (1 - c) old + c new of premultiplied values and no seam shows where pieces meet. */
function paintOver(target, opaque, paint) {
  if (opaque) {
    paint();
    return;
  }
  const [stroke, fill] = [target.strokeStyle, target.fillStyle];
  target.globalCompositeOperation = "destination-out";
  target.strokeStyle = target.fillStyle = "#000";  // cleared whole, whatever the paint's alpha
  paint();
  [target.strokeStyle, target.fillStyle] = [stroke, fill];
  target.globalCompositeOperation = "lighter";
  paint();
  target.globalCompositeOperation = "source-over";
}

/** The Catmull-Rom span b -> c at t, every coordinate of the points (x, y and the radius). */
function spline(a, b, c, d, t) {
  const t2 = t * t;
  const t3 = t2 * t;
  return b.map((_, i) => 0.5 * (2 * b[i] + (c[i] - a[i]) * t + (2 * a[i] - 5 * b[i] + 4 * c[i] - d[i]) * t2 +
    (3 * b[i] - a[i] - 3 * c[i] + d[i]) * t3));
}

const layers = new WeakMap();  // a canvas -> its paths' layers, by size class and kind

/** The layer a translucent path is drawn on, for its device pixels `[x, y, w, h]` (its box): a canvas of ctx's
 * kind at least w x h (a power of two, 16 or more, each way), kept from path to path, its first w x h pixels
 * cleared, in ctx's transform shifted to the box.  A layer the size of the box, not of the canvas: a canvas
 * drawn on after it was laid on another is copied whole first (Chromium's copy on write), which made a layer
 * of the canvas's size cost 0.8 ms a path at 640 x 427 (30 times a 64 px one). */
function pathLayer(ctx, [x, y, w, h]) {
  const size = (v) => 2 ** Math.max(4, Math.ceil(Math.log2(v)));
  let kept = layers.get(ctx.canvas);
  if (!kept) layers.set(ctx.canvas, (kept = new Map()));
  const key = `${size(w)} ${size(h)} ${isFloat(ctx)}`;
  let layer = kept.get(key);
  if (!layer) kept.set(key, (layer = contextLike(ctx, size(w), size(h))));
  layer.setTransform(1, 0, 0, 1, 0, 0);
  layer.clearRect(0, 0, w, h);
  const m = ctx.getTransform();
  layer.setTransform(m.a, m.b, m.c, m.d, m.e - x, m.f - y);
  return layer;
}

/** The layer's first w x h pixels laid on ctx's device pixels `[x, y, w, h]`. */
function layPathLayer(ctx, layer, [x, y, w, h]) {
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(layer.canvas, 0, 0, w, h, x, y, w, h);
  ctx.restore();
}

/** A box [x0, y0, x1, y1] of canvas units in ctx's transform (a scale and a shift) as whole device pixels
 * [x, y, w, h] within its canvas, a pixel spare. */
function devicePixels(ctx, [x0, y0, x1, y1]) {
  const m = ctx.getTransform();
  const [left, top] = [Math.max(0, Math.floor(m.a * x0 + m.e) - 1), Math.max(0, Math.floor(m.d * y0 + m.f) - 1)];
  const right = Math.min(ctx.canvas.width, Math.ceil(m.a * x1 + m.e) + 1);
  const bottom = Math.min(ctx.canvas.height, Math.ceil(m.d * y1 + m.f) + 1);
  return [left, top, Math.max(right - left, 0), Math.max(bottom - top, 0)];
}
