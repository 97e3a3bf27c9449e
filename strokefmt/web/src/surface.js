// Where a painting is drawn: on its canvas itself when it is blended on sRGB values (as a canvas blends), or,
// blended in linear light (spec/FORMAT.md 1.4, the `blend` meta key: a renderer blends so unless told otherwise),
// on a float16 canvas of the same size whose values are linear light, each stroke laid "over" on them, then
// encoded to sRGB onto the canvas shown.

import { pendingRaster } from "./target.js";

/** The blending for `header`: `asked` ("linear" or "srgb", e.g. ?blend=), else its meta blend, else linear. */
export function blendOf(header, asked = null) {
  const known = (v) => (v === "linear" || v === "srgb" ? v : null);
  return known(asked) ?? known(header.meta?.blend) ?? "linear";
}

/**
 * The surface to draw `canvas`'s painting on, for `blend`: {ctx, linear, present()}, present() putting what was
 * drawn on ctx onto the canvas (nothing to do on sRGB values).  Linear light needs a canvas of float16 values
 * (Chromium 137 and later); where there is none, the painting is blended on sRGB values (`linear` false).
 */
export function surfaceFor(canvas, blend) {
  const shown = canvas.getContext("2d");
  const work = blend === "linear" ? floatContext(canvas.width, canvas.height) : null;
  if (!work) return { ctx: shown, linear: false, present: () => {} };
  return { ctx: work, linear: true, present: () => encodeOnto(work, shown, pendingRaster(work)) };
}

/** A canvas of w x h pixels off the page (an OffscreenCanvas where there is one). */
export function canvasOf(w, h) {
  return typeof OffscreenCanvas !== "undefined" ? new OffscreenCanvas(w, h)
    : Object.assign(document.createElement("canvas"), { width: w, height: h });
}

/** A 2D context of w x h pixels holding values as `ctx` does (float16 on a linear-light surface, else bytes). */
export function contextLike(ctx, w, h) {
  return isFloat(ctx) ? floatContext(w, h) : canvasOf(w, h).getContext("2d");
}

/** A 2D context of float16 values, w x h, or null where the browser has none. */
export function floatContext(w, h) {
  try {
    const ctx = canvasOf(w, h).getContext("2d", { colorType: "float16" });
    return ctx?.getContextAttributes?.().colorType === "float16" ? ctx : null;
  } catch {
    return null;
  }
}

/** Whether `ctx` holds float16 values (a linear-light surface's). */
export const isFloat = (ctx) => ctx.getContextAttributes?.().colorType === "float16";

let tables = null;
const [ONE, INFINITY] = [0x3c00, 0x7c00];  // a half float's bits of 1 and of infinity

/** A half float's value from its 16 bits. */
function halfValue(bits) {
  const [sign, exponent, mantissa] = [bits >> 15 ? -1 : 1, (bits >> 10) & 31, bits & 1023];
  if (exponent === 0) return sign * mantissa * 2 ** -24;
  if (exponent === 31) return mantissa ? NaN : sign * Infinity;
  return sign * (1 + mantissa / 1024) * 2 ** (exponent - 15);
}

/** By the 16 bits of a half float of linear light in [0, 1] (clipped), its 8-bit sRGB level, and of an alpha, its
 * 8-bit level, rounded as strokefmt/imaging encodes them: the canvas read as bits, not as numbers. */
function encodingTables() {
  if (!tables) {
    tables = [new Uint8Array(65536), new Uint8Array(65536)];  // negatives (the sign bit) and NaN 0
    for (let bits = 0; bits <= ONE; bits++) {  // [0, 1]: the bits of a positive half grow with its value
      const v = halfValue(bits);
      tables[0][bits] = Math.round(255 * (v <= 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055));
      tables[1][bits] = Math.round(255 * v);
    }
    tables.forEach((table) => table.fill(255, ONE + 1, INFINITY + 1));  // above 1, clipped
  }
  return tables;
}

/** The float canvas `work` (straight linear light and alpha) encoded to sRGB on `shown`, pixel for pixel; or,
 * where the painting is on a raster the canvas does not hold (target.js), the raster's premultiplied values. */
function encodeOnto(work, shown, raster = null) {
  const { width: w, height: h } = work.canvas;
  const out = shown.createImageData(w, h);
  if (raster) encodeRaster(raster.data, out.data);
  else encodeHalves(work.getImageData(0, 0, w, h, { pixelFormat: "rgba-float16" }).data, out.data);
  shown.putImageData(out, 0, 0);
}

function encodeHalves(floats, to) {
  const from = new Uint16Array(floats.buffer, floats.byteOffset, floats.length);
  const [level, opacity] = encodingTables();
  for (let i = 0; i < to.length; i += 4) {
    to[i] = level[from[i]];
    to[i + 1] = level[from[i + 1]];
    to[i + 2] = level[from[i + 2]];
    to[i + 3] = opacity[from[i + 3]];
  }
}

/** Premultiplied linear light (float32) to 8-bit sRGB and alpha, through the half-float table: each value
 * rounded to a half first, as the canvas would hold it. */
function encodeRaster(px, to) {
  const [level, opacity] = encodingTables();
  const halves = new Uint16Array(4);
  const value = new Float16Array(halves.buffer);
  for (let i = 0; i < to.length; i += 4) {
    const a = px[i + 3];
    const k = a >= 1 ? 1 : a > 0 ? 1 / a : 0;
    value[0] = px[i] * k;
    value[1] = px[i + 1] * k;
    value[2] = px[i + 2] * k;
    value[3] = a;
    to[i] = level[halves[0]];
    to[i + 1] = level[halves[1]];
    to[i + 2] = level[halves[2]];
    to[i + 3] = opacity[halves[3]];
  }
}
