// PNG images decoded to their own samples (8 or 16 bits, grey, grey and alpha, RGB, RGBA, palette; not
// interlaced), with the browser's inflate (DecompressionStream): a canvas would premultiply a brush image's colour
// by its alpha, losing the colour of its faint texels, where strokes-render reads the file's samples as they are.

const SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];
const CHANNELS = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 };
//: Largest image decoded (pixels), as strokefmt.render.textures.MAX_BRUSH_PIXELS.
const MAX_PIXELS = 4096 * 4096;

/** Whether `bytes` (a Uint8Array) starts as a PNG does. */
export const isPng = (bytes) => SIGNATURE.every((b, i) => bytes[i] === b);

/**
 * {width, height, channels, samples}: the image's samples in 0..1 (a Float32Array, row by row, `channels` a
 * pixel: 1 grey, 2 grey and alpha, 3 RGB, 4 RGBA; a palette image as RGB or RGBA).  Throws an Error for what
 * it does not read.
 */
export async function decodePng(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let [pos, header, palette, transparency] = [8, null, null, null];
  const data = [];
  while (pos + 8 <= bytes.length) {
    const [length, type] = [view.getUint32(pos), String.fromCharCode(...bytes.subarray(pos + 4, pos + 8))];
    const body = bytes.subarray(pos + 8, pos + 8 + length);
    if (type === "IHDR") {
      header = { width: view.getUint32(pos + 8), height: view.getUint32(pos + 12), depth: body[8], colour: body[9],
        interlace: body[12] };
    } else if (type === "PLTE") palette = body;
    else if (type === "tRNS") transparency = body;
    else if (type === "IDAT") data.push(body);
    else if (type === "IEND") break;
    pos += 12 + length;
  }
  const { width, height, depth, colour, interlace } = header ?? {};
  const channels = CHANNELS[colour];
  if (!header || !channels || (depth !== 8 && depth !== 16) || interlace || width * height > MAX_PIXELS
    || (colour === 3 && (!palette || depth !== 8))) {
    throw new Error("a PNG this reader does not decode (8 or 16 bits, not interlaced)");
  }
  const inflated = new Uint8Array(await new Response(new Blob(data).stream()
    .pipeThrough(new DecompressionStream("deflate"))).arrayBuffer());
  const raw = unfilter(inflated, width, height, channels * (depth / 8));
  const samples = new Float32Array(width * height * channels);
  for (let i = 0; i < samples.length; i++) {
    samples[i] = depth === 8 ? raw[i] / 255 : ((raw[2 * i] << 8) | raw[2 * i + 1]) / 65535;
  }
  return colour === 3 ? paletted(samples, width, height, palette, transparency)
    : { width, height, channels, samples };
}

/** The rows of an image with their filters undone (PNG's None, Sub, Up, Average, Paeth). */
function unfilter(inflated, width, height, bpp) {
  const stride = width * bpp;
  if (inflated.length < height * (stride + 1)) throw new Error("a PNG whose data ends early");
  const out = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const [filter, src, row] = [inflated[y * (stride + 1)], y * (stride + 1) + 1, y * stride];
    for (let x = 0; x < stride; x++) {
      const a = x >= bpp ? out[row + x - bpp] : 0;
      const b = y ? out[row - stride + x] : 0;
      const c = x >= bpp && y ? out[row - stride + x - bpp] : 0;
      const p = a + b - c;
      const [pa, pb, pc] = [Math.abs(p - a), Math.abs(p - b), Math.abs(p - c)];
      const predictor = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      if (predictor === undefined) throw new Error("a PNG with an unknown filter");
      out[row + x] = (inflated[src + x] + predictor) & 255;
    }
  }
  return out;
}

function paletted(indices, width, height, palette, transparency) {
  const channels = transparency ? 4 : 3;
  const samples = new Float32Array(width * height * channels);
  for (let i = 0; i < width * height; i++) {
    const k = Math.round(indices[i] * 255);
    for (let c = 0; c < 3; c++) samples[i * channels + c] = (palette[3 * k + c] ?? 0) / 255;
    if (transparency) samples[i * channels + 3] = (transparency[k] ?? 255) / 255;
  }
  return { width, height, channels, samples };
}
