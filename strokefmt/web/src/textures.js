// Texture brushes (spec: `texture:NAME`) on a Canvas 2D context: each brush image laid along its stroke over the
// stroke's length and width, its coverage times the stroke's alpha, its colour the stroke's times the brush's
// tint, blended "over" on sRGB values as strokes-render --blend srgb draws them (the brush read as strokes-render
// reads it: strokefmt.render.html puts each into the page as two PNGs, its coverage and its tint).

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

const scratches = new WeakMap();

/** A canvas of the brush's own size to colour it in, one a brush. */
function scratchOf(brush) {
  let ctx = scratches.get(brush);
  if (!ctx) {
    const [w, h] = [brush.alpha.naturalWidth, brush.alpha.naturalHeight];
    const canvas = typeof OffscreenCanvas !== "undefined" ? new OffscreenCanvas(w, h)
      : Object.assign(document.createElement("canvas"), { width: w, height: h });
    ctx = canvas.getContext("2d");
    scratches.set(brush, ctx);
  }
  return ctx;
}

/**
 * Stroke `brush` in the current transform (the stroke's frame: its centre at the origin, its direction along x)
 * over `length` by `width`, in sRGB colour `rgb` (0..1) at `alpha`.  The brush is coloured at its own resolution
 * (its tint times the colour, an exact multiply on an opaque image, then its coverage as the alpha) and laid on
 * with the canvas's bilinear sampling, as strokes-render samples it.
 */
export function drawTexture(ctx, brush, rgb, alpha, length, width) {
  const s = scratchOf(brush);
  const { width: w, height: h } = s.canvas;
  const colour = `rgb(${rgb.map((v) => Math.min(Math.max(v, 0), 1) * 255).join(",")})`;
  s.globalCompositeOperation = "copy";
  if (brush.tint) {
    s.drawImage(brush.tint, 0, 0);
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
