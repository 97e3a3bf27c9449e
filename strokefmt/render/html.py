"""A painting as one web page (strokes-render -o painting.html): the stroke file, base64 in the page, and the
JavaScript reader, renderer and viewer of strokefmt/web bundled beside it, so the page opened as it is draws the
painting into a <canvas> (at WIDTH pixels, or ?width=W), redrawn sharp at every zoom; ?src=URL (its texture
brushes from the folder ?brushes=URL) or a dropped file opens another painting in it."""

from __future__ import annotations

import base64
import html
import re

IMPORT = re.compile(r'^import \{([^}]*)\} from "(\./[a-z0-9_]+\.js)";\n', re.MULTILINE)
REEXPORT = re.compile(r"^export \{([^}]*)\};\n", re.MULTILINE)
EXPORTED = re.compile(r"^export (?:async )?(?:function\*?|class|const|let) ([A-Za-z_$][A-Za-z0-9_$]*)", re.MULTILINE)

PAGE = """<!doctype html>
<html><head><meta charset="utf-8"><title>{title}</title>
<style>body {{ margin: 0; background: #202020; }} canvas {{ display: block; touch-action: none; }}
#info {{ position: fixed; left: 8px; bottom: 6px; font: 12px sans-serif; color: #ddd; background: #0008;
padding: 2px 6px; }}</style></head>
<body><canvas id="canvas"></canvas><div id="info"></div>
<script type="application/octet-stream" id="painting" data-width="{width}"{blend}>
{data}
</script>
<script type="application/json" id="brushes">{brushes}</script>
<script type="module">
{bundle}
const {{ showPainting, streamPainting, base64Bytes }} = __modules["./viewer.js"];
const {{ decode }} = __modules["./index.js"];
const {{ loadBrushes, readBrushes }} = __modules["./textures.js"];
const info = document.getElementById("info");
const brushes = await loadBrushes(JSON.parse(document.getElementById("brushes").textContent));
function show(bytes, own) {{
  const old = document.getElementById("canvas"), canvas = old.cloneNode();
  old.replaceWith(canvas);
  try {{ window.viewer = showPainting(canvas, decode(bytes), info, own ? brushes : []); }}
  catch (err) {{ info.textContent = String(err); }}
  window.done = true;
}}
const [src, folder] = ["src", "brushes"].map((k) => new URLSearchParams(location.search).get(k));
if (src) {{
  const read = folder ? (header) => readBrushes(header, new URL(folder, location.href)) : null;
  fetch(src).then((r) => streamPainting(document.getElementById("canvas"), r, info, [], read))
    .then((v) => {{ window.viewer = v; }}, (err) => {{ info.textContent = String(err); }})
    .finally(() => {{ window.done = true; }});
}}
else show(base64Bytes(document.getElementById("painting").textContent), true);
document.addEventListener("dragover", (e) => e.preventDefault());
document.addEventListener("drop", (e) => {{
  e.preventDefault();
  e.dataTransfer.files[0]?.arrayBuffer().then((b) => show(new Uint8Array(b)));
}});
</script></body></html>
"""


def bundle() -> str:
    """strokefmt/web's modules as one script: each in a function of its own (their private names stay apart),
    its imports taken from the modules before it."""
    from strokefmt.web import sources

    parts = ["const __modules = {};"]
    for name, text in sources().items():
        exports = EXPORTED.findall(text) + [n.strip() for m in REEXPORT.findall(text) for n in m.split(",")]
        unread = re.search(r"^export (?!(?:async )?(?:function\*?|class|const|let) [A-Za-z_$]|\{)", text, re.MULTILINE)
        if unread:  # (an export the bundle would drop silently: its importers would get undefined)
            raise ValueError(f"strokefmt/web/src/{name}: an export the page's bundle does not read: {unread.group(0)!r}...")
        body = REEXPORT.sub("", text)
        body = IMPORT.sub(lambda m: f'const {{{m.group(1)}}} = __modules["{m.group(2)}"];\n', body)
        body = re.sub(r"^export (?=(?:async )?(?:function|class|const|let) )", "", body, flags=re.MULTILINE)
        parts.append(f'__modules["./{name}"] = (() => {{\n{body}\nreturn {{ {", ".join(exports)} }};\n}})();')
    return "\n".join(parts)


def painting_page(stream: bytes, title: str, width: int, brushes: dict | None = None, blend: str | None = None) -> bytes:
    """The page of the binary stroke stream ``stream``, drawn ``width`` pixels wide unless ?width= says, with the
    images of its texture brushes (:func:`brush_images`), blended as ``blend`` says ("linear" or "srgb"; None:
    as the painting asks) unless ?blend= says."""
    import json

    data = base64.b64encode(stream).decode("ascii")
    lines = "\n".join(data[i:i + 120] for i in range(0, len(data), 120))
    asked = f' data-blend="{blend}"' if blend in ("linear", "srgb") else ""
    text = PAGE.format(title=html.escape(title), width=width, blend=asked, data=lines, brushes=json.dumps(brushes or {}),
                       bundle=bundle().replace("</script", "<\\/script"))
    return text.encode("utf-8")


def brush_images(header, folders) -> dict:
    """Each texture brush of ``header`` as the page draws it, by its index in the brush table: ``alpha``, a PNG
    data URI of its coverage (in the alpha channel, with a border of one transparent texel), and ``tint``, one of
    its colour (opaque, the border its edge's), or None for a brush
    that paints the stroke's colour alone; read as strokes-render reads them for a painting blended on sRGB
    values (strokefmt.render.textures), as a canvas blends."""
    import numpy as np

    from strokefmt.render.geometry import TEXTURE, brush_kinds
    from strokefmt.render.svg import png_data_uri
    from strokefmt.render.textures import Textures, unpremultiply

    kinds = brush_kinds(header)
    if not any(k[0] == TEXTURE for k in kinds):
        return {}
    textures = Textures(kinds, folders=folders, blend="srgb")
    out = {}
    for index, (kind, name, *_) in enumerate(kinds):
        if kind == TEXTURE:
            img = textures.images[name]
            # a border of one texel, transparent: the canvas's bilinear sampling then fades to nothing past the
            # image's edge over half a texel, as strokes-render's does (zero outside), where it would clamp
            alpha = np.pad(img if img.ndim == 2 else img[..., 3], 1)
            zeros = np.zeros_like(alpha)
            tint = None if img.ndim == 2 else np.pad(unpremultiply(img[..., :3], img[..., 3]), ((1, 1), (1, 1), (0, 0)),
                                                     mode="edge")
            out[str(index)] = {"alpha": png_data_uri(np.dstack([zeros, zeros, zeros, alpha])),
                               "tint": None if tint is None else png_data_uri(np.dstack([tint, np.ones_like(alpha)]))}
    return out
