// Where drawPainting draws: on the canvas, for what a canvas draws (paths, textures), or on a raster of it
// (raster.js) for the stamps, each put on the canvas, or read back from it, only where the other comes next.
// A painting of stamps alone is drawn on the raster and put on the canvas once.

import { fillRaster, rasterOf } from "./raster.js";

/** By context, the raster the last drawPainting on it left, {raster, shown}: `shown` whether its canvas holds it
 * too (a linear-light surface's raster is encoded for the page straight from the raster, surface.js; a painting
 * arriving in pieces draws each on the same raster, with nothing read back).  drawPainting must be all that
 * draws on the context. */
const kept = new WeakMap();

/** The raster holding what the last drawPainting on `ctx` drew that its canvas does not hold, or null. */
export const pendingRaster = (ctx) => (kept.get(ctx)?.shown === false ? kept.get(ctx).raster : null);

export class Target {
  /** `ctx` to draw on, `linear` whether it holds float16 values of linear light; `clear`, whether it is cleared
   * to `background` ([the blend's values, alpha, CSS colour]). */
  constructor(ctx, linear, clear, background) {
    this.ctx = ctx;
    this.linear = linear;
    this.background = background;
    const { width: w, height: h } = ctx.canvas;
    const held = kept.get(ctx);
    this.pixels = held && held.raster.w === w && held.raster.h === h ? held.raster : null;
    kept.delete(ctx);
    // which holds the picture: "fresh" (neither: it is the background), "canvas" or "raster"
    this.current = clear ? "fresh" : this.pixels ? "raster" : "canvas";
  }

  /** The raster, holding the picture. */
  raster() {
    const { width: w, height: h } = this.ctx.canvas;
    if (this.current === "raster") return this.pixels;
    this.pixels ??= rasterOf(w, h);
    if (this.current === "fresh") fillRaster(this.pixels, this.background[0], this.background[1]);
    else readCanvas(this.ctx, this.pixels, this.linear);
    this.current = "raster";
    return this.pixels;
  }

  /** The context, holding the picture. */
  context() {
    const ctx = this.ctx;
    if (this.current === "fresh") {
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
      ctx.fillStyle = this.background[2];
      ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
      ctx.restore();
    } else if (this.current === "raster") writeCanvas(ctx, this.pixels, this.linear);
    this.current = "canvas";
    return ctx;
  }

  /** The picture on the canvas (a linear-light surface's left on its raster for surface.js to encode), the
   * raster kept for the next drawPainting on it. */
  finish() {
    if (this.current !== "raster") {
      this.context();
      return;
    }
    if (!this.linear) this.context();
    kept.set(this.ctx, { raster: this.pixels, shown: !this.linear });
  }
}

/** The canvas's pixels (straight values: bytes, or float16 on a linear-light surface) into `raster`,
 * premultiplied. */
function readCanvas(ctx, raster, linear) {
  const { w, h, data: px } = raster;
  const image = linear ? ctx.getImageData(0, 0, w, h, { pixelFormat: "rgba-float16" }) : ctx.getImageData(0, 0, w, h);
  const from = image.data;
  const unit = linear ? 1 : 1 / 255;
  for (let o = 0; o < px.length; o += 4) {
    const a = from[o + 3] * unit;
    px[o] = from[o] * unit * a;
    px[o + 1] = from[o + 1] * unit * a;
    px[o + 2] = from[o + 2] * unit * a;
    px[o + 3] = a;
  }
}

/** `raster` on the canvas, its values straight (rounded to bytes, or float16 on a linear-light surface). */
function writeCanvas(ctx, raster, linear) {
  const { w, h, data: px } = raster;
  const image = linear ? new ImageData(w, h, { pixelFormat: "rgba-float16" }) : ctx.createImageData(w, h);
  const to = image.data;
  const unit = linear ? 1 : 255;
  for (let o = 0; o < px.length; o += 4) {
    const a = px[o + 3];
    const k = a >= 1 ? unit : a > 0 ? unit / a : 0;
    to[o] = px[o] * k;
    to[o + 1] = px[o + 1] * k;
    to[o + 2] = px[o + 2] * k;
    to[o + 3] = a * unit;
  }
  ctx.putImageData(image, 0, 0);
}

/** A step drawn on the canvas, and one that can be drawn on the raster (a stamp of raster.js's brushes). */
export const CANVAS = 0;
export const RASTER = 1;

/** Stamps in a row fewer than this go on the canvas where the canvas draws before or after them: putting the
 * raster on the canvas and reading it back cost some 20 ms each at 1920 x 1080, a canvas's stamp 2-7 us. */
export const RASTER_RUN = 4096;

/** Which of `steps` (CANVAS or RASTER, in the order drawn) to draw on the raster: every stamp of a painting of
 * stamps alone, else each run of RASTER_RUN stamps or more (Hertzmann's paintings interleave paths and lone
 * dabs a few at a time: each on the canvas). */
export function rasterSteps(steps) {
  const out = new Uint8Array(steps.length);
  const all = steps.every((k) => k === RASTER);
  for (let start = 0; start < steps.length;) {
    let end = start;
    while (end < steps.length && steps[end] === RASTER) end++;
    if (all || end - start >= RASTER_RUN) out.fill(1, start, end);
    start = Math.max(end, start + 1);
  }
  return out;
}
