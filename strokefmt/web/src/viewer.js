// The painting viewer: a page holding a stroke file (base64 in the element #painting), or opening one (a URL in
// ?src=, a dropped file), drawn on a <canvas> at the painting's own size or ?width=W pixels wide, and redrawn
// sharp at every zoom: the wheel zooms about the pointer, a drag pans, 0 fits the painting again.

import { decode } from "./index.js";
import { columnsOf, drawPainting, strokeOrder } from "./render.js";

export function showPainting(canvas, bytes, info) {
  const painting = decode(bytes);
  const prepared = { cols: columnsOf(painting), order: null };
  prepared.order = strokeOrder(prepared.cols, painting.count);
  const { header } = painting;
  const params = new URLSearchParams(location.search);
  const given = Number(document.getElementById("painting")?.dataset.width);
  const width = Number(params.get("width")) || given || Math.round(header.width);
  const fit = width / header.width;
  canvas.width = width;
  canvas.height = Math.max(1, Math.round(header.height * fit));
  const view = { x: 0, y: 0, scale: fit };
  const ctx = canvas.getContext("2d");
  const redraw = () => {
    const start = performance.now();
    drawPainting(ctx, painting, view, prepared);
    canvas.dataset.drawnMs = (performance.now() - start).toFixed(1);
    canvas.dataset.zoom = (view.scale / fit).toFixed(3);
  };
  if (info) {
    info.textContent = `${header.width} x ${header.height} ${header.units}, ${painting.count} records, ` +
      `brushes ${header.brushes.map((b) => b.name).join(" ")}, colour space ${header.colorspace}`;
  }
  canvas.addEventListener("wheel", (event) => {
    event.preventDefault();
    const k = Math.exp(-event.deltaY / 500);
    const [px, py] = [event.offsetX, event.offsetY];
    const [cx, cy] = [view.x + px / view.scale, view.y + py / view.scale];
    view.scale *= k;
    [view.x, view.y] = [cx - px / view.scale, cy - py / view.scale];
    redraw();
  }, { passive: false });
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("pointerup", () => { drag = null; });
  window.addEventListener("pointermove", (e) => {
    if (!drag) return;
    view.x -= (e.clientX - drag[0]) / view.scale;
    view.y -= (e.clientY - drag[1]) / view.scale;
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

export function base64Bytes(text) {
  const raw = atob(text.replace(/\s+/g, ""));
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}
