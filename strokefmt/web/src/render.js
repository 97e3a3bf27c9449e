// A decoded painting (index.js) drawn on a Canvas 2D context, at any scale and over any region: the brushes a
// canvas can draw as shapes (circle, ellipse, rect, line, polygon, curve, points, fill and path strokes), the
// partitions pixel by pixel (partition.js), a texture brush as its image (textures.js; as its rectangle where its
// image is not given); flat colour, blended "over" on sRGB values, as a canvas blends, or in linear light on a
// float16 surface (surface.js).

import { css, css8, painter } from "./colour.js";
import { columnValues, layoutOf, strokeWidth } from "./header.js";
import { PARTITION_BRUSHES, drawPartition } from "./partition.js";
import { drawPath } from "./paths.js";
import { RASTER_BRUSHES, stampRaster, yScale } from "./raster.js";
import { isFloat } from "./surface.js";
import { CANVAS, RASTER, Target, rasterSteps } from "./target.js";
import { drawTexture } from "./textures.js";

const POINTS_PER_STROKE = 9;

/** Columns of the records as Float64Arrays by name (every value a number). */
export function columnsOf(painting) {
  const { fields, size } = layoutOf(painting.columns);
  const view = new DataView(painting.records.buffer, painting.records.byteOffset, painting.records.byteLength);
  const out = {};
  for (const f of fields) out[f.name] = columnValues(view, f, 0, painting.count, size);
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
 * view.scale * view.aspect) (`aspect`, 1 unless given: a canvas whose height is rounded to whole pixels maps a
 * unit down a little more or less than across, as strokes-render's does); the context's canvas is cleared to
 * the background first (`clear`), and partitions drawn (`partitions`: a painting arriving piece by piece leaves
 * them for its end); `brushes`, the images of its texture brushes by brush-table index (textures.js,
 * loadBrushes).
 */
export function drawPainting(ctx, painting, view = { x: 0, y: 0, scale: 1 }, prepared = null,
  { clear = true, partitions = true, brushes = [] } = {}) {
  const { header } = painting;
  const cols = prepared?.cols ?? columnsOf(painting);
  const order = prepared?.order ?? strokeOrder(cols, painting.count);
  const linear = isFloat(ctx);  // linear light on a float16 surface (surface.js)
  const paintOf = painter(header.colorspace, linear);
  const colourOf = linear ? css : css8;  // (a float surface keeps the decimals an 8-bit canvas rounds off)
  const [bg, bgAlpha] = [paintOf(...header.background.slice(0, 3)), header.background[3]];
  const target = new Target(ctx, linear, clear, [bg, bgAlpha, css(bg, bgAlpha)]);
  ctx.save();
  const [scale, sy] = [view.scale, yScale(view)];
  ctx.setTransform(scale, 0, 0, sy, -view.x * scale, -view.y * sy);
  const names = header.brushes.map((b) => b.name);
  const isPartition = (first, n) => n === 1 && PARTITION_BRUSHES.includes(names[cols.shape[first]]);
  const styles = prepared?.styles ?? (prepared ? (prepared.styles = new Map()) : new Map());
  const boxes = prepared?.boxes ?? (prepared ? (prepared.boxes = new Map()) : new Map());
  const [left, top] = [view.x, view.y];
  const [right, bottom] = [left + ctx.canvas.width / scale, top + ctx.canvas.height / sy];
  const inView = (box) => !(box[2] < left || box[0] > right || box[3] < top || box[1] > bottom);
  // a layer at a time: its partition (unless left out), then the strokes it draws, each with its box (a stroke
  // wholly outside the view is not drawn: a zoom into a print draws few)
  const drawn = (run) => {
    const out = [];
    for (const [first, n] of run) {
      if (isPartition(first, n)) continue;
      const box = n === 1 ? stampBox(cols, first) : pathBox(cols, first, n, boxes);
      if (inView(box)) out.push([first, n, box]);
    }
    return out;
  };
  const layers = layerRuns(order, cols, isPartition).map(([run, cells]) => [partitions ? cells : [], drawn(run)]);
  const rasterable = (first, n) => n === 1 && RASTER_BRUSHES.has(names[cols.shape[first]] ?? "circle") &&
    !brushes[cols.shape[first]];
  // what each step draws on, the raster or the canvas (target.js: long runs of stamps on the raster)
  const steps = [];
  for (const [cells, strokes] of layers) {
    if (cells.length) steps.push(RASTER);
    for (const [first, n] of strokes) steps.push(rasterable(first, n) ? RASTER : CANVAS);
  }
  const onRaster = rasterSteps(steps);
  let step = 0;
  for (const [cells, strokes] of layers) {
    if (cells.length) {
      drawPartition(target.raster(), cols, cells, names, view, paintOf);
      step++;
    }
    for (const [first, n, box] of strokes) {
      const brush = names[cols.shape[first]] ?? "circle";
      if (onRaster[step++]) {
        stampRaster(target.raster(), cols, first, brush, header.brushes[cols.shape[first]]?.params ?? {}, view,
          paintOf(cols.r[first], cols.g[first], cols.b[first]));
        continue;
      }
      target.context();
      let style = styles.get(first);
      if (style === undefined) {
        style = colourOf(paintOf(cols.r[first], cols.g[first], cols.b[first]), cols.a[first]);
        styles.set(first, style);
      }
      ctx.fillStyle = style;
      if (n > 1 || brush === "curve") ctx.strokeStyle = style;  // (a second colour parse a stamp does not need)
      if (n > 1) {
        ctx.setTransform(scale, 0, 0, sy, -view.x * scale, -view.y * sy);
        drawPath(ctx, cols, first, n, brush, paintOf, scale, box);
      } else if (brushes[cols.shape[first]]) {
        strokeFrame(ctx, cols, first, view);
        drawTexture(ctx, brushes[cols.shape[first]], paintOf(cols.r[first], cols.g[first], cols.b[first]),
          cols.a[first], cols.size[first], strokeWidth(cols, first));
      } else drawStamp(ctx, cols, first, brush, header.brushes[cols.shape[first]]?.params ?? {}, view);
    }
  }
  ctx.restore();
  target.finish();
}

/** The painter's order a layer at a time: [its strokes, the first records of its partition strokes]. */
function layerRuns(order, cols, isPartition) {
  const layers = [];
  for (let start = 0; start < order.length;) {
    const layer = cols.layer ? cols.layer[order[start][0]] : 0;
    let end = start;
    while (end < order.length && (cols.layer ? cols.layer[order[end][0]] : 0) === layer) end++;
    const run = order.slice(start, end);
    layers.push([run, run.filter(([first, n]) => isPartition(first, n)).map(([first]) => first)]);
    start = end;
  }
  return layers;
}

/** A stamp's box in canvas units (its size about its centre, as far as any brush reaches). */
function stampBox(cols, i) {
  const [x, y, reach] = [cols.x[i], cols.y[i], cols.size[i]];
  return [x - reach, y - reach, x + reach, y + reach];
}

/** A path's box in canvas units, kept in `boxes`: its points' box grown by its widest point and by half its
 * longest span (as far as a Catmull-Rom span strays from its points). */
function pathBox(cols, first, n, boxes) {
  let box = boxes.get(first);
  if (!box) {
    let [x0, y0, x1, y1, size, span] = [Infinity, Infinity, -Infinity, -Infinity, 0, 0];
    for (let i = first; i < first + n; i++) {
      [x0, x1] = [Math.min(x0, cols.x[i]), Math.max(x1, cols.x[i])];
      [y0, y1] = [Math.min(y0, cols.y[i]), Math.max(y1, cols.y[i])];
      size = Math.max(size, cols.size[i]);
      if (i > first) span = Math.max(span, Math.hypot(cols.x[i] - cols.x[i - 1], cols.y[i] - cols.y[i - 1]));
    }
    const reach = size + span / 2;
    box = [x0 - reach, y0 - reach, x1 + reach, y1 + reach];
    boxes.set(first, box);
  }
  return box;
}

/** The stroke's own frame: its centre, turned by -theta (the format's directions turn counter-clockwise as
 * displayed, y down), in one transform rather than save, translate, rotate and restore; theta returned. */
function strokeFrame(ctx, cols, i, view) {
  const [scale, sy] = [view.scale, yScale(view)];
  const theta = (cols.direction[i] * Math.PI) / 180;
  const [c, s] = [Math.cos(theta), Math.sin(theta)];
  ctx.setTransform(c * scale, -s * sy, s * scale, c * sy, (cols.x[i] - view.x) * scale, (cols.y[i] - view.y) * sy);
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
