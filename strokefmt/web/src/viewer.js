// The painting viewer: a page holding a stroke file (base64 in the element #painting), or opening one (a URL in
// ?src=, its texture brushes from the folder ?brushes=URL; a dropped file), drawn on a <canvas> at the
// painting's own size or ?width=W pixels wide, blended as the painting asks (its meta blend, else in linear
// light; ?blend=srgb or linear overrides it), and redrawn sharp at every zoom: the wheel zooms about the
// pointer, a drag pans, 0 fits the painting again.

import { concat } from "./binary.js";
import { StrokeStream } from "./index.js";
import { yScale } from "./raster.js";
import { columnsOf, drawPainting, strokeOrder } from "./render.js";
import { blendOf, surfaceFor } from "./surface.js";

/** The page's query parameter `name`, else the page's own (the painting element's data-NAME, as strokes-render
 * -o page.html --blend wrote it), or null. */
const asked = (name) => new URLSearchParams(location.search).get(name) ??
  document.getElementById("painting")?.dataset[name] ?? null;

/** The canvas's size for `header`: ?width=, else the page's data-width, else the painting's own; its view of the
 * whole painting (a unit down its rounded height over its width's, as strokes-render maps it). */
function fitted(canvas, header) {
  const params = new URLSearchParams(location.search);
  const given = Number(document.getElementById("painting")?.dataset.width);
  const width = Number(params.get("width")) || given || Math.round(header.width);
  canvas.width = width;
  canvas.height = Math.max(1, Math.round(header.height * (width / header.width)));
  const scale = width / header.width;
  return { x: 0, y: 0, scale, aspect: canvas.height / header.height / scale };
}

/**
 * Read a fetch `response` as it arrives, drawing each run of strokes as it comes (in file order, partitions
 * left for the end), then the whole painting in painter's order; resolves to showPainting()'s viewer.  With
 * `readBrushes(header)` (a promise of the brushes' images, textures.js), they are read once the header is here
 * and the whole painting waits for them.
 */
export async function streamPainting(canvas, response, info, brushes = [], readBrushes = null) {
  let pending = null;
  const stream = new StrokeStream();
  const reader = response.body.getReader();
  const parts = [];
  let [view, surface] = [null, null];
  const draw = (batches) => {
    if (!view && stream.header) {
      view = fitted(canvas, stream.header);
      surface = surfaceFor(canvas, blendOf(stream.header, asked("blend")));
      if (readBrushes) pending = readBrushes(stream.header);
      drawPainting(surface.ctx, { header: stream.header, count: 0, columns: stream.header.columns,
        records: new Uint8Array(0) }, view);
    }
    for (const records of batches) {
      const count = records.length / stream.header.layout.size;
      drawPainting(surface.ctx, { header: stream.header, count, columns: stream.header.columns, records }, view,
        null, { clear: false, partitions: false, brushes });
      parts.push(records);
    }
    if (batches.length) {
      surface.present();
      window.firstDrawnAt ??= performance.now();
      window.firstDrawnBytes ??= received;
    }
  };
  let received = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    received += value.length;
    draw(stream.push(value));
  }
  draw(stream.end());
  window.streamEndedAt = performance.now();
  if (pending) brushes = await pending;
  const { layout, ...header } = stream.header;
  const size = layout.size;
  return showPainting(canvas, { header, count: stream.count, columns: header.columns,
    records: concat(parts, stream.count * size) }, info, brushes);
}

/** Draw `painting` on `canvas`, redrawn at every zoom and pan; `brushes`: its texture brushes' images
 * (textures.js, loadBrushes). */
export function showPainting(canvas, painting, info, brushes = []) {
  const prepared = { cols: columnsOf(painting), order: null };
  prepared.order = strokeOrder(prepared.cols, painting.count);
  const { header } = painting;
  const view = fitted(canvas, header);
  const fit = view.scale;
  const surface = surfaceFor(canvas, blendOf(header, asked("blend")));
  const redraw = () => {
    const start = performance.now();
    drawPainting(surface.ctx, painting, view, prepared, { brushes });
    surface.present();
    canvas.dataset.drawnMs = (performance.now() - start).toFixed(1);
    canvas.dataset.zoom = (view.scale / fit).toFixed(3);
  };
  if (info) {
    info.textContent = `${header.width} x ${header.height} ${header.units}, ${painting.count} records, ` +
      `brushes ${header.brushes.map((b) => b.name).join(" ")}, colour space ${header.colorspace}, blended ` +
      (surface.linear ? "in linear light" : "on sRGB values");
  }
  canvas.addEventListener("wheel", (event) => {
    event.preventDefault();
    const k = Math.exp(-event.deltaY / 500);
    const [px, py] = [event.offsetX, event.offsetY];
    const [cx, cy] = [view.x + px / view.scale, view.y + py / yScale(view)];
    view.scale *= k;
    [view.x, view.y] = [cx - px / view.scale, cy - py / yScale(view)];
    redraw();
  }, { passive: false });
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("pointerup", () => { drag = null; });
  window.addEventListener("pointermove", (e) => {
    if (!drag) return;
    view.x -= (e.clientX - drag[0]) / view.scale;
    view.y -= (e.clientY - drag[1]) / yScale(view);
    drag = [e.clientX, e.clientY];
    redraw();
  });
  window.addEventListener("keydown", (e) => {
    if (e.key === "0") Object.assign(view, { x: 0, y: 0, scale: fit });
    redraw();
  });
  redraw();
  return { painting, view, redraw };
}

/** The bytes of base64 `text` (white space ignored): the engine's own decoder where it has one (six times
 * atob's speed on a 5 MB painting). */
export function base64Bytes(text) {
  if (typeof Uint8Array.fromBase64 === "function") return Uint8Array.fromBase64(text);
  const raw = atob(text.replace(/\s+/g, ""));
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}
