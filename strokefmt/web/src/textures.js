// Texture brushes (spec: `texture:NAME`) on a Canvas 2D context: each brush image laid along its stroke over the
// stroke's length and width, its coverage times the stroke's alpha, its colour the stroke's times the brush's
// tint, blended "over" on sRGB values as strokes-render --blend srgb draws them, or in linear light on a float16
// surface (surface.js); the brush read as strokes-render reads it: strokefmt.render.html puts each into the page
// as two PNGs, its coverage and its tint; or read from a brush folder URL, readBrushes.

import { srgbToLinear } from "./colour.js";
import { decodePng, isPng } from "./png.js";
import { canvasOf, contextLike, floatContext, isFloat } from "./surface.js";

/**
 * The brushes of `images` ({index: {alpha: URL, tint: URL or null}}, the page's #brushes) loaded: an array by
 * brush-table index of {alpha, tint} images (null where none is given); resolves once every image is decoded.
 * Each image carries a border of one transparent texel round the brush (its tint's, any colour): sampled
 * bilinearly, the mark fades to nothing over half a texel past the brush's edge, as strokes-render's does.
 */
export async function loadBrushes(images) {
  const out = [];
  const load = async (url) => {
    const img = new Image();
    img.src = url;
    await img.decode();
    return img;
  };
  await Promise.all(Object.entries(images ?? {}).map(async ([index, { alpha, tint }]) => {
    out[Number(index)] = { alpha: await load(alpha), tint: tint ? await load(tint) : null };
  }));
  return out;
}

/**
 * The texture brushes of `header` read from the brush folder at URL `base`: each entry's `path` (a relative path
 * inside the folder, as the spec confines it), decoded and read as strokes-render reads a brush image: its `ink`
 * (auto, light, dark, grey-alpha, grey-tint) and `turn`.  An array by brush-table index; an entry whose image
 * cannot be had is left empty (drawn as its rectangle: the built-in brushes have no file).  PNGs are decoded to
 * their samples (png.js); another format through the browser, its channels guessed from its pixels.  The folder
 * must be the page's origin or send CORS headers.
 */
export async function readBrushes(header, base) {
  const out = [];
  await Promise.all(header.brushes.map(async ({ name, params }, index) => {
    const path = params.path;
    if (!name.startsWith("texture:") || typeof path !== "string" || !confined(path)) return;
    try {
      const response = await fetch(new URL(path, base).href);
      if (!response.ok) return;
      const bytes = new Uint8Array(await response.arrayBuffer());
      const image = isPng(bytes) ? await decodePng(bytes) : await decodedByBrowser(bytes);
      out[index] = inked(turned(image, Number(params.turn ?? 0)), params.ink ?? "auto");
    } catch {
      // not an image this page reads: the stroke is drawn as its rectangle
    }
  }));
  return out;
}

/** A relative path with "/" separators and no ".." (spec 12, "Security"). */
function confined(path) {
  return path !== "" && !path.startsWith("/") && !path.includes("\\") && !/^[A-Za-z][A-Za-z0-9+.-]*:/.test(path)
    && !path.split("/").includes("..");
}

/** An image the browser decodes (JPEG, ...), as {width, height, channels, samples}: grey when every pixel is,
 * RGB when every pixel is opaque. */
async function decodedByBrowser(bytes) {
  const bitmap = await createImageBitmap(new Blob([bytes]));
  const ctx = canvasOf(bitmap.width, bitmap.height).getContext("2d");
  ctx.drawImage(bitmap, 0, 0);
  const { data, width, height } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
  let [grey, opaque] = [true, true];
  for (let i = 0; i < data.length; i += 4) {
    grey &&= data[i] === data[i + 1] && data[i + 1] === data[i + 2];
    opaque &&= data[i + 3] === 255;
  }
  const keep = grey ? (opaque ? [0] : [0, 3]) : (opaque ? [0, 1, 2] : [0, 1, 2, 3]);
  const samples = new Float32Array(width * height * keep.length);
  for (let i = 0; i < width * height; i++) {
    keep.forEach((c, k) => { samples[i * keep.length + k] = data[4 * i + c] / 255; });
  }
  return { width, height, channels: keep.length, samples };
}

/** The image turned `turn` degrees clockwise, a quarter turn at a time (numpy's rot90 of strokes-render). */
function turned(image, turn) {
  let { width: w, height: h, channels: ch, samples } = image;
  for (let q = (((Math.round(turn / 90) % 4) + 4) % 4); q > 0; q--) {
    const out = new Float32Array(samples.length);
    for (let y = 0; y < w; y++) {
      for (let x = 0; x < h; x++) {
        for (let c = 0; c < ch; c++) out[(y * h + x) * ch + c] = samples[((h - 1 - x) * w + y) * ch + c];
      }
    }
    [samples, w, h] = [out, h, w];
  }
  return { width: w, height: h, channels: ch, samples };
}

/** A brush's {alpha, tint} canvases (each with a border of one texel: see loadBrushes) from its samples, read as
 * strokefmt.render.textures.read_brush reads an image for a painting blended on sRGB values. */
function inked({ width: w, height: h, channels, samples }, ink) {
  const n = w * h;
  const at = (i, c) => samples[i * channels + c];
  const grey = Float32Array.from({ length: n }, (_, i) => (channels <= 2 ? at(i, 0)
    : Math.fround(Math.fround(at(i, 0) * 0.299) + Math.fround(at(i, 1) * 0.587) + Math.fround(at(i, 2) * 0.114))));
  let [alpha, tint] = [null, null];
  if (ink === "grey-alpha") alpha = grey;
  else if (ink === "grey-tint") [alpha, tint] = [grey.map((v) => (v > 0 ? 1 : 0)), (i) => [grey[i], grey[i], grey[i]]];
  else if (channels === 2) alpha = Float32Array.from({ length: n }, (_, i) => at(i, 1));
  else if (channels === 1) {
    const dark = ink === "dark" || (ink === "auto" && borderMean(grey, w, h) > 0.5);
    alpha = dark ? grey.map((v) => 1 - v) : grey;
  } else {
    alpha = Float32Array.from({ length: n }, (_, i) => (channels === 4 ? at(i, 3) : 1));
    tint = (i) => [at(i, 0), at(i, 1), at(i, 2)];
  }
  return { alpha: bordered(w, h, (i) => [0, 0, 0, alpha[i]]),
    tint: tint && bordered(w, h, (i) => [...tint(i), 1], true) };
}

function borderMean(grey, w, h) {
  let [sum, count] = [0, 0];
  for (let x = 0; x < w; x++) [sum, count] = [sum + grey[x] + grey[(h - 1) * w + x], count + 2];
  for (let y = 0; y < h; y++) [sum, count] = [sum + grey[y * w] + grey[y * w + w - 1], count + 2];
  return sum / count;
}

/** A (w + 2) x (h + 2) canvas of texel(i) = [r, g, b, a] in 0..1, its border transparent (or, `edge`, the
 * nearest texel's). */
function bordered(w, h, texel, edge = false) {
  const ctx = canvasOf(w + 2, h + 2).getContext("2d");
  const out = ctx.createImageData(w + 2, h + 2);
  for (let y = 0; y < h + 2; y++) {
    for (let x = 0; x < w + 2; x++) {
      const [ix, iy] = [Math.min(Math.max(x - 1, 0), w - 1), Math.min(Math.max(y - 1, 0), h - 1)];
      const inside = ix === x - 1 && iy === y - 1;
      const v = texel(iy * w + ix);
      const o = 4 * (y * (w + 2) + x);
      for (let c = 0; c < 4; c++) out.data[o + c] = Math.round(255 * (inside || edge ? v[c] : 0));
    }
  }
  ctx.putImageData(out, 0, 0);
  return ctx.canvas;
}

const scratches = [new WeakMap(), new WeakMap()];
const linearTints = new WeakMap();

/** A canvas of the brush's own size to colour it in, one a brush and kind of surface (`target`'s: float16 values
 * or bytes). */
function scratchOf(brush, target) {
  const kind = scratches[+isFloat(target)];
  let ctx = kind.get(brush);
  if (!ctx) {
    const [w, h] = [brush.alpha.naturalWidth ?? brush.alpha.width, brush.alpha.naturalHeight ?? brush.alpha.height];
    ctx = contextLike(target, w, h);
    kind.set(brush, ctx);
  }
  return ctx;
}

/** The brush's tint in linear light on a float16 canvas (strokefmt.render.textures reads a colour brush so for a
 * painting blended in linear light), made once a brush. */
function linearTint(brush) {
  let canvas = linearTints.get(brush);
  if (!canvas) {
    const [w, h] = [brush.tint.naturalWidth ?? brush.tint.width, brush.tint.naturalHeight ?? brush.tint.height];
    const bytes = canvasOf(w, h).getContext("2d");
    bytes.drawImage(brush.tint, 0, 0);
    const from = bytes.getImageData(0, 0, w, h).data;
    const ctx = floatContext(w, h);
    const out = ctx.createImageData(w, h, { pixelFormat: "rgba-float16" });
    for (let i = 0; i < from.length; i++) out.data[i] = i % 4 === 3 ? from[i] / 255 : srgbToLinear(from[i] / 255);
    ctx.putImageData(out, 0, 0);
    canvas = ctx.canvas;
    linearTints.set(brush, canvas);
  }
  return canvas;
}

/**
 * Stroke `brush` in the current transform (the stroke's frame: its centre at the origin, its direction along x)
 * over `length` by `width`, in colour `rgb` (0..1: sRGB values, or linear light on a float16 surface) at
 * `alpha`.  The brush is coloured at its own resolution (its tint times the colour, an exact multiply on an
 * opaque image, then its coverage as the alpha) and laid on with the canvas's bilinear sampling, as
 * strokes-render samples it.
 */
export function drawTexture(ctx, brush, rgb, alpha, length, width) {
  const linear = isFloat(ctx);
  const s = scratchOf(brush, ctx);
  const { width: w, height: h } = s.canvas;
  const colour = `rgb(${rgb.map((v) => Math.min(Math.max(v, 0), 1) * 255).join(",")})`;
  s.globalCompositeOperation = "copy";
  if (brush.tint) {
    s.drawImage(linear ? linearTint(brush) : brush.tint, 0, 0);
    s.globalCompositeOperation = "multiply";
  }
  s.fillStyle = colour;
  s.fillRect(0, 0, w, h);
  s.globalCompositeOperation = "destination-in";
  s.drawImage(brush.alpha, 0, 0);
  const [smoothing, quality, was] = [ctx.imageSmoothingEnabled, ctx.imageSmoothingQuality, ctx.globalAlpha];
  ctx.imageSmoothingEnabled = true;
  ctx.imageSmoothingQuality = "low";  // bilinear, as strokes-render samples a brush image
  ctx.globalAlpha = alpha;
  const [along, across] = [length * w / (w - 2), width * h / (h - 2)];  // the border lies outside the stroke
  ctx.drawImage(s.canvas, -along / 2, -across / 2, along, across);
  [ctx.imageSmoothingEnabled, ctx.imageSmoothingQuality, ctx.globalAlpha] = [smoothing, quality, was];
}
