// What a stream's members share (spec/FORMAT.md 4): the two magics, the white space allowed between members, and
// the rule that every member after the first has the first one's layout.

export const MAGIC = [0x89, 0x53, 0x54, 0x4b, 0x0d, 0x0a, 0x1a, 0x0a];
export const TEXT_MAGIC = [...new TextEncoder().encode("#strokes")];
export const WHITE = new Set([0x20, 0x09, 0x0d, 0x0a]);

/** Whether two members' headers have the same canvas, colour space, brushes and columns. */
export function sameLayout(a, b) {
  const key = (h) => [h.width, h.height, h.units, h.colorspace, h.brushes.map((x) => [x.name, sorted(x.params)]),
    h.columns];
  return JSON.stringify(key(a)) === JSON.stringify(key(b));
}

function sorted(value) {
  if (Array.isArray(value)) return value.map(sorted);
  if (typeof value === "object" && value !== null) {
    return Object.fromEntries(Object.keys(value).sort().map((k) => [k, sorted(value[k])]));
  }
  return value;
}
