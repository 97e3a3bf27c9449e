// The format's colour spaces (spec/FORMAT.md 1.4) to the values a canvas paints with: sRGB values, or linear
// light where the painting is blended in it (a float16 canvas, surface.js).

const RGB_TO_XYZ = [[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.072175],
  [0.0193339, 0.119192, 0.9503041]];
const XYZ_TO_RGB = invert3(RGB_TO_XYZ);
const WHITE_D65 = [0.95047, 1.0, 1.08883];
const DELTA = 6 / 29;

const clip = (v) => Math.min(Math.max(v, 0), 1);

export function srgbToLinear(v) {
  v = clip(v);
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
}

export function linearToSrgb(v) {
  v = clip(v);
  return v <= 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055;
}

/** sRGB values in 0..1 of a colour given in `colorspace` (srgb, linear-srgb, lab). */
export function toSrgb(colorspace, r, g, b) {
  if (colorspace === "linear-srgb") return [linearToSrgb(r), linearToSrgb(g), linearToSrgb(b)];
  if (colorspace !== "lab") return [clip(r), clip(g), clip(b)];
  const fy = (r + 16) / 116;
  const f = [fy + g / 500, fy, fy - b / 200];
  const xyz = f.map((v, i) => (v > DELTA ? v ** 3 : 3 * DELTA ** 2 * (v - 4 / 29)) * WHITE_D65[i]);
  return XYZ_TO_RGB.map((row) => linearToSrgb(row[0] * xyz[0] + row[1] * xyz[1] + row[2] * xyz[2]));
}

/** The values to paint a colour of `colorspace` with: its sRGB values, or (`linear`) its linear light, as
 * strokefmt/render/colour.py gives a painting's colours for the blending chosen. */
export function painter(colorspace, linear) {
  if (!linear) return (r, g, b) => toSrgb(colorspace, r, g, b);
  if (colorspace === "linear-srgb") return (r, g, b) => [clip(r), clip(g), clip(b)];
  return (r, g, b) => toSrgb(colorspace, r, g, b).map(srgbToLinear);
}

function invert3(m) {
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  return [[e * i - f * h, c * h - b * i, b * f - c * e], [f * g - d * i, a * i - c * g, c * d - a * f],
    [d * h - e * g, b * g - a * h, a * e - b * d]].map((row) => row.map((v) => v / det));
}

const HEX = Array.from({ length: 256 }, (_, v) => v.toString(16).padStart(2, "0"));

/** A CSS colour of values in 0..1 and an alpha at the 8 bits a colour of an 8-bit canvas has, as hex (#rrggbbaa):
 * it is built and parsed in half the time of css()'s decimals, the cost of a stamp's colour on the first draw. */
export const css8 = ([r, g, b], a) => {
  const byte = (v) => HEX[Math.round(Math.min(Math.max(v, 0), 1) * 255)];
  return `#${byte(r)}${byte(g)}${byte(b)}${a >= 1 ? "" : byte(a)}`;
};

/** A CSS colour of sRGB values in 0..1 and an alpha. */
export const css = ([r, g, b], a) =>
  `rgba(${(r * 255).toFixed(3)}, ${(g * 255).toFixed(3)}, ${(b * 255).toFixed(3)}, ${a})`;
