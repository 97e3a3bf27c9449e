// A decoded painting (index.js) drawn on a Canvas 2D context, at any scale and over any region: the brushes a
// canvas can draw as shapes (circle, ellipse, rect, line, polygon, curve, points, fill and path strokes), the
// partitions pixel by pixel (partition.js), a texture brush as its image (textures.js; as its rectangle where its
// image is not given); flat colour, blended "over" on sRGB values, as a canvas blends.

import { css, toSrgb } from "./colour.js";
import { layoutOf, strokeWidth } from "./header.js";
import { PARTITION_BRUSHES, drawPartition } from "./partition.js";
import { drawTexture } from "./textures.js";

const POINTS_PER_STROKE = 9;

/** Columns of the records as Float64Arrays by name (every value a number). */
export function columnsOf(painting) {
  const { fields, size } = layoutOf(painting.columns);
  const view = new DataView(painting.records.buffer, painting.records.byteOffset, painting.records.byteLength);
  const out = {};
  for (const f of fields) {
    const col = new Float64Array(painting.count);
    for (let i = 0; i < painting.count; i++) col[i] = Number(view[f.getter](i * size + f.offset, true));
    out[f.name] = col;
  }
  return out;
}

/** The strokes in painter's order: [first record, records] of each stroke (a path is one), by layer, stable. */
export function strokeOrder(cols, count) {
  const strokes = [];
  for (let i = 0; i < count;) {
    let n = 1;
    if (cols.vertex) while (i + n < count && cols.vertex[i + n] !== 0) n++;
    strokes.push([i, n]);
    i += n;
  }
  if (cols.layer) strokes.sort((p, q) => cols.layer[p[0]] - cols.layer[q[0]] || p[0] - q[0]);
  return strokes;
}

/**
 * Draw `painting` on `ctx`: canvas point (x, y) at device pixel ((x - view.x) * view.scale, (y - view.y) *
 * view.scale); the context's canvas is cleared to the background first (`clear`), and partitions drawn
 * (`partitions`: a painting arriving piece by piece leaves them for its end); `brushes`, the images of its
 * texture brushes by brush-table index (textures.js, loadBrushes).
 */
export function drawPainting(ctx, painting, view = { x: 0, y: 0, scale: 1 }, prepared = null,
  { clear = true, partitions = true, brushes = [] } = {}) {
  const { header } = painting;
  const cols = prepared?.cols ?? columnsOf(painting);
  const order = prepared?.order ?? strokeOrder(cols, painting.count);
  const [bg, bgAlpha] = [toSrgb(header.colorspace, ...header.background.slice(0, 3)), header.background[3]];
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  if (clear) {
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    ctx.fillStyle = css(bg, bgAlpha);
    ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  }
  const scale = view.scale;
  ctx.setTransform(view.scale, 0, 0, view.scale, -view.x * view.scale, -view.y * view.scale);
  const names = header.brushes.map((b) => b.name);
  const isPartition = (first, n) => n === 1 && PARTITION_BRUSHES.includes(names[cols.shape[first]]);
  for (let start = 0; start < order.length;) {  // a layer at a time: its partition, then its stamps in order
    const layer = cols.layer ? cols.layer[order[start][0]] : 0;
    let end = start;
    while (end < order.length && (cols.layer ? cols.layer[order[end][0]] : 0) === layer) end++;
    const run = order.slice(start, end);
    const cells = run.filter(([first, n]) => isPartition(first, n)).map(([first]) => first);
    if (cells.length && partitions) drawPartition(ctx, cols, cells, names, view, header.colorspace);
    const styles = prepared?.styles ?? (prepared ? (prepared.styles = new Map()) : new Map());
    const [left, top] = [view.x, view.y];
    const [right, bottom] = [left + ctx.canvas.width / scale, top + ctx.canvas.height / scale];
    for (const [first, n] of run) {
      if (isPartition(first, n)) continue;
      if (n === 1) {  // a stamp wholly outside the view is not drawn (a zoom into a print draws few)
        const reach = cols.size[first];
        const [x, y] = [cols.x[first], cols.y[first]];
        if (x + reach < left || x - reach > right || y + reach < top || y - reach > bottom) continue;
      }
      const brush = names[cols.shape[first]] ?? "circle";
      let style = styles.get(first);
      if (style === undefined) {
        style = css(toSrgb(header.colorspace, cols.r[first], cols.g[first], cols.b[first]), cols.a[first]);
        styles.set(first, style);
      }
      ctx.fillStyle = style;
      if (n > 1 || brush === "curve") ctx.strokeStyle = style;  // (a second colour parse a stamp does not need)
      if (n > 1) {
        ctx.setTransform(scale, 0, 0, scale, -view.x * scale, -view.y * scale);
        drawPath(ctx, cols, first, n, brush, header.colorspace);
      } else if (brushes[cols.shape[first]]) {
        strokeFrame(ctx, cols, first, view);
        drawTexture(ctx, brushes[cols.shape[first]], toSrgb(header.colorspace, cols.r[first], cols.g[first],
          cols.b[first]), cols.a[first], cols.size[first], strokeWidth(cols, first));
      } else drawStamp(ctx, cols, first, brush, header.brushes[cols.shape[first]]?.params ?? {}, view);
    }
    start = end;
  }
  ctx.restore();
}

/** The stroke's own frame: its centre, turned by -theta (the format's directions turn counter-clockwise as
 * displayed, y down), in one transform rather than save, translate, rotate and restore; theta returned. */
function strokeFrame(ctx, cols, i, view) {
  const scale = view.scale;
  const theta = (cols.direction[i] * Math.PI) / 180;
  const [c, s] = [Math.cos(theta) * scale, Math.sin(theta) * scale];
  ctx.setTransform(c, -s, s, c, (cols.x[i] - view.x) * scale, (cols.y[i] - view.y) * scale);
  return theta;
}

function drawStamp(ctx, cols, i, brush, params, view) {
  const scale = view.scale;
  const length = cols.size[i];
  let width = strokeWidth(cols, i);
  const theta = strokeFrame(ctx, cols, i, view);
  ctx.beginPath();
  if (brush === "circle" || brush === "cone") {
    ctx.arc(0, 0, length / 2, 0, 2 * Math.PI);
  } else if (brush === "ellipse" || brush === "legacy" || brush === "curved") {
    ctx.ellipse(0, 0, Math.max(length / 2, 1e-6), Math.max(width / 2, 1e-6), 0, 0, 2 * Math.PI);
  } else if (brush === "polygon") {
    const sides = Math.max(3, Math.trunc(params.sides ?? 6));
    for (let k = 0; k < sides; k++) {
      const angle = ((k + 0.5) * 2 * Math.PI) / sides; // vertices between the faces, a face across the axis
      ctx.lineTo((length / 2) * Math.cos(angle), -(length / 2) * Math.sin(angle));
    }
    ctx.closePath();
  } else if (brush === "curve") {
    const bend = cols.bend ? cols.bend[i] : 1;
    ctx.moveTo(-length / 2, 0);
    ctx.quadraticCurveTo(0, -bend * length / 2, length / 2, 0);
    ctx.lineWidth = width;
    ctx.lineCap = "round";
    ctx.stroke();
    return;
  } else if (brush === "points") {
    ctx.rotate(theta);
    drawPoints(ctx, cols.shape.length ? i : 0, length / 2, scale);
  } else {
    if (brush === "line") width = Math.max(length / 12, 1 / scale);
    ctx.rect(-length / 2, -width / 2, length, width);
  }
  ctx.fill();
}

function drawPoints(ctx, index, radius, scale) {
  const golden = Math.PI * (3 - Math.sqrt(5));
  const dot = Math.max(radius / 5, 0.6 / scale);
  for (let k = 0; k < POINTS_PER_STROKE; k++) {
    const rho = Math.sqrt((k + 0.5) / POINTS_PER_STROKE);
    const angle = k * golden + index * 2.399963;
    const x = Math.cos(angle) * rho * radius * 0.85;
    const y = Math.sin(angle) * rho * radius * 0.85;
    ctx.moveTo(x + dot, y);
    ctx.arc(x, y, dot, 0, 2 * Math.PI);
  }
}

/** A path stroke (spec 1.7): the Catmull-Rom spline through its points, its width going from each point's size to
 * the next's, each piece in the colour of the point it leaves, round; a `fill` stroke the polygon through its
 * points, even-odd.  A translucent path is drawn on a layer of its own, each piece at its alpha (linear from
 * point to point, as its colour) replacing what lies under it there (a pixel takes one piece's paint, as
 * strokes-render's kernel gives it its nearest segment's), then laid on: its pieces end square, and a disc at
 * each joint and end gives the round joins and caps, so no piece's cap reaches over its neighbour. */
function drawPath(ctx, cols, first, n, brush, colorspace) {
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
  const runs = pathRuns(pathPieces(cols, first, n, colorspace, opaque));
  if (runs.length === 0) return;
  const target = opaque ? ctx : pathLayer(ctx);
  target.lineJoin = "round";
  target.lineCap = opaque ? "round" : "butt";
  if (!opaque) jointDiscs(target, runs);
  for (const run of runs) {
    target.beginPath();
    target.moveTo(...spline(...run[0].segment, run[0].t0));
    for (const { segment: [a, b, c, d], t1, curve } of run) {
      if (curve) {
        target.bezierCurveTo(b[0] + (c[0] - a[0]) / 6, b[1] + (c[1] - a[1]) / 6, c[0] - (d[0] - b[0]) / 6,
          c[1] - (d[1] - b[1]) / 6, ...c);
      } else {
        target.lineTo(...spline(a, b, c, d, t1));
      }
    }
    target.strokeStyle = run[0].style;
    target.lineWidth = run[0].width;
    paintOver(target, opaque, () => target.stroke());
  }
  if (!opaque) layPathLayer(ctx, target);
}

/** A path's pieces: a span between two points is one Bezier when its width and paint are constant, else PIECES
 * straight pieces, each of the width (along the spline) and paint (linear from point to point) at its middle,
 * as strokes-render has them. */
function pathPieces(cols, first, n, colorspace, opaque) {
  const p = (k) => [cols.x[first + k], cols.y[first + k]];
  const size = (k) => cols.size[first + Math.min(Math.max(k, 0), n - 1)];
  const paintOf = (k) => [...toSrgb(colorspace, cols.r[first + k], cols.g[first + k], cols.b[first + k]),
    opaque ? 1 : cols.a[first + k]];
  const out = [];
  for (let k = 0; k + 1 < n; k++) {
    const segment = [p(Math.max(k - 1, 0)), p(k), p(k + 1), p(Math.min(k + 2, n - 1))];
    const widths = [size(k - 1), size(k), size(k + 1), size(k + 2)];
    const [from, to] = [paintOf(k), paintOf(k + 1)];
    const curve = widths.every((v) => v === widths[0]) && from.every((v, i) => v === to[i]);
    const pieces = curve ? 1 : PIECES;
    for (let j = 0; j < pieces; j++) {
      const [t0, t1] = [j / pieces, (j + 1) / pieces];
      const tm = (t0 + t1) / 2;
      const width = Math.max(spline(...widths.map((v) => [v, 0]), tm)[0], 1e-3);
      const paint = from.map((v, i) => v + (to[i] - v) * tm);
      out.push({ segment, t0, t1, curve, width, style: css(paint, paint[3]) });
    }
  }
  return out;
}

/** Consecutive pieces alike (style and width): each run is one stroke of the canvas. */
function pathRuns(pieces) {
  const runs = [];
  for (const piece of pieces) {
    const last = runs[runs.length - 1];
    if (last && last[0].style === piece.style && last[0].width === piece.width) last.push(piece);
    else runs.push([piece]);
  }
  return runs;
}

/** A translucent path's round joins and caps: a disc at each run's start, in its paint, and one at the end. */
function jointDiscs(target, runs) {
  const end = runs[runs.length - 1][runs[runs.length - 1].length - 1];
  const discs = runs.map((run) => [spline(...run[0].segment, run[0].t0), run[0]]);
  discs.push([spline(...end.segment, end.t1), end]);
  for (const [[x, y], { width, style }] of discs) {
    target.beginPath();
    target.arc(x, y, width / 2, 0, 2 * Math.PI);
    target.fillStyle = style;
    paintOver(target, false, () => target.fill());
  }
}

/** Paint the current path; on a translucent path's layer, first clear what it covers, so its paint replaces
 * what lies under it rather than lying over it. */
function paintOver(target, opaque, paint) {
  if (!opaque) {
    const [stroke, fill] = [target.strokeStyle, target.fillStyle];
    target.globalCompositeOperation = "destination-out";
    target.strokeStyle = target.fillStyle = "#000";  // cleared whole, whatever the paint's alpha
    paint();
    [target.strokeStyle, target.fillStyle] = [stroke, fill];
    target.globalCompositeOperation = "source-over";
  }
  paint();
}

const PIECES = 6;

function spline(a, b, c, d, t) {
  const t2 = t * t;
  const t3 = t2 * t;
  const f = (i) => 0.5 * (2 * b[i] + (c[i] - a[i]) * t + (2 * a[i] - 5 * b[i] + 4 * c[i] - d[i]) * t2 +
    (3 * b[i] - a[i] - 3 * c[i] + d[i]) * t3);
  return [f(0), f(1)];
}

const layers = new WeakMap();

function pathLayer(ctx) {
  let layer = layers.get(ctx.canvas);
  if (!layer || layer.canvas.width !== ctx.canvas.width || layer.canvas.height !== ctx.canvas.height) {
    const canvas = typeof OffscreenCanvas !== "undefined" ? new OffscreenCanvas(ctx.canvas.width, ctx.canvas.height)
      : Object.assign(document.createElement("canvas"), { width: ctx.canvas.width, height: ctx.canvas.height });
    layer = canvas.getContext("2d");
    layers.set(ctx.canvas, layer);
  }
  layer.setTransform(1, 0, 0, 1, 0, 0);
  layer.clearRect(0, 0, layer.canvas.width, layer.canvas.height);
  layer.setTransform(ctx.getTransform());
  return layer;
}

function layPathLayer(ctx, layer) {
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(layer.canvas, 0, 0);
  ctx.restore();
}
