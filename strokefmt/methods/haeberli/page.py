"""The page strokes-paint serves: a canvas that sends the pointer's events to the session and draws what it
paints (a preview while the pointer moves, the renderer's own pixels when it is lifted).

References
----------
Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 1.
"""

from __future__ import annotations

import html
import json

#: The keyboard shortcuts, as the page and strokes-paint --help list them.
SHORTCUTS = (("Ctrl+S", "save"), ("Ctrl+Z", "undo"), ("Ctrl+Shift+Z, Ctrl+Y", "redo"),
             ("ArrowUp / ArrowDown", "bigger / smaller strokes (size mode: keys)"), ("I", "show or hide the photo"),
             ("middle button drag", "set the gesture direction"))

SCRIPT = r"""
const canvas = document.getElementById('canvas'), ctx = canvas.getContext('2d');
const photo = new Image(); photo.src = '/photo.png';
const status = document.getElementById('status');
let queue = Promise.resolve(), down = false, ticker = null, start = performance.now();
function post(path, body) {
  queue = queue.then(() => fetch(path, {method: 'POST', headers: {'Content-Type': 'application/json'},
                                        body: JSON.stringify(body)}).then(r => r.json()));
  return queue;
}
function draw(strokes) {
  for (const [x, y, r, g, b, a, length, width, direction, brush] of strokes) {
    ctx.save(); ctx.translate(x, y); ctx.rotate(-direction * Math.PI / 180);
    ctx.fillStyle = `rgba(${r * 255}, ${g * 255}, ${b * 255}, ${a})`;
    ctx.beginPath();
    if (brush === 'rect' || brush === 'line') ctx.rect(-length / 2, -width / 2, length, width);
    else ctx.ellipse(0, 0, Math.max(length / 2, 0.1), Math.max(width / 2, 0.1), 0, 0, 2 * Math.PI);
    ctx.fill(); ctx.restore();
  }
}
function refresh() {  // the renderer's pixels: what strokes-render makes of the saved file
  return queue.then(() => new Promise(done => {
    const img = new Image();
    img.onload = () => { ctx.drawImage(img, 0, 0); done(); };
    img.onerror = () => { status.textContent = 'the server did not answer'; done(); };
    img.src = '/render.png?' + Date.now();
  }));
}
function event(type, e) {
  const box = canvas.getBoundingClientRect();
  const x = (e.clientX - box.left) * canvas.width / box.width, y = (e.clientY - box.top) * canvas.height / box.height;
  return {type, x, y, t: (performance.now() - start) / 1000, button: e.button === 1 ? 1 : 0,
          pressure: e.pointerType === 'pen' ? e.pressure : 0.5};
}
canvas.addEventListener('pointerdown', e => {
  e.preventDefault(); canvas.setPointerCapture(e.pointerId); down = true;
  post('/event', event('down', e)).then(r => draw(r.strokes || []));
  ticker = setInterval(() => post('/event', {type: 'tick', t: (performance.now() - start) / 1000})
                               .then(r => draw(r.strokes || [])), 80);
});
canvas.addEventListener('pointermove', e => {
  if (!down) return;
  post('/event', event('move', e)).then(r => draw(r.strokes || []));
});
canvas.addEventListener('pointerup', e => {
  down = false; clearInterval(ticker);
  post('/event', event('up', e)); refresh();
});
canvas.addEventListener('auxclick', e => e.preventDefault());
function setting(name, value) { post('/event', {type: 'settings', values: {[name]: value}}); }
for (const id of ['brush', 'size_mode', 'direction_mode']) {
  document.getElementById(id).addEventListener('change', e => setting(id, e.target.value));
}
for (const id of ['scatter', 'alpha']) {
  document.getElementById(id).addEventListener('change', e => setting(id, parseFloat(e.target.value)));
}
function act(type) { post('/event', {type}); refresh(); }
document.getElementById('undo').onclick = () => act('undo');
document.getElementById('redo').onclick = () => act('redo');
document.getElementById('clear').onclick = () => act('clear');
function save() {
  post('/save', {}).then(r => { status.textContent = r.error ? 'not saved: ' + r.error : `saved ${r.saved} strokes`; });
}
document.getElementById('save').onclick = save;
document.getElementById('inset').onclick = () => { const i = document.getElementById('photo');
  i.style.display = i.style.display === 'none' ? 'block' : 'none'; };
document.addEventListener('keydown', e => {
  const key = e.key.toLowerCase();
  if ((e.ctrlKey || e.metaKey) && key === 's') { e.preventDefault(); save(); }
  else if ((e.ctrlKey || e.metaKey) && (key === 'y' || (key === 'z' && e.shiftKey))) { e.preventDefault(); act('redo'); }
  else if ((e.ctrlKey || e.metaKey) && key === 'z') { e.preventDefault(); act('undo'); }
  else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') { e.preventDefault(); post('/event', {type: 'key', key: e.key}); }
  else if (key === 'i') document.getElementById('inset').click();
});
window.addEventListener('pagehide', () => navigator.sendBeacon('/save', new Blob(['{}'], {type: 'application/json'})));
refresh().then(() => { status.textContent = 'ready'; });
"""


def page(width: int, height: int, brushes, size_modes, direction_modes) -> str:
    """The HTML of the page for a ``width`` x ``height`` canvas.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "A Simple Painting Technique".
    """
    def choice(name, values, default):
        options = "".join(f'<option{" selected" if v == default else ""}>{html.escape(v)}</option>' for v in values)
        return f'<label>{name.replace("_", " ")} <select id="{name}">{options}</select></label>'
    keys = "".join(f"<li><kbd>{html.escape(k)}</kbd> {html.escape(v)}</li>" for k, v in SHORTCUTS)
    return f"""<!doctype html>
<html><head><meta charset="utf-8"><title>strokes-paint</title>
<style>body {{ font: 14px sans-serif; margin: 12px; }} #canvas {{ touch-action: none; border: 1px solid #888;
max-width: 100%; cursor: crosshair; }} #wrap {{ position: relative; display: inline-block; }}
#photo {{ position: absolute; right: 8px; top: 8px; width: 25%; border: 2px solid #fff; }}
.controls label {{ margin-right: 12px; }}</style></head>
<body><div class="controls">{choice("brush", brushes, "rect")} {choice("size_mode", size_modes, "speed")}
{choice("direction_mode", direction_modes, "tracking")}
<label>scatter <input id="scatter" type="range" min="0" max="3" step="0.1" value="0.8"></label>
<label>alpha <input id="alpha" type="range" min="0.05" max="1" step="0.05" value="1"></label>
<button id="undo">undo</button> <button id="redo">redo</button> <button id="clear">clear</button>
<button id="inset">photo</button> <button id="save">save</button> <span id="status">loading</span></div>
<div id="wrap"><canvas id="canvas" width="{width}" height="{height}"></canvas>
<img id="photo" src="/photo.png" alt="the photo" style="display: none"></div>
<ul class="keys">{keys}</ul>
<script>const SETTINGS = {json.dumps({"width": width, "height": height})};{SCRIPT}</script></body></html>
"""
