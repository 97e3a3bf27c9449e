"""A painting as one web page (strokes-render -o painting.html): the stroke file, base64 in the page, and the
JavaScript reader, renderer and viewer of strokefmt/web bundled beside it, so the page opened as it is draws the
painting into a <canvas> (at WIDTH pixels, or ?width=W), redrawn sharp at every zoom; ?src=URL or a dropped
file opens another painting in it."""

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
<script type="application/octet-stream" id="painting" data-width="{width}">
{data}
</script>
<script type="module">
{bundle}
const {{ showPainting, streamPainting, base64Bytes }} = __modules["./viewer.js"];
const {{ decode }} = __modules["./index.js"];
const info = document.getElementById("info");
function show(bytes) {{
  const old = document.getElementById("canvas"), canvas = old.cloneNode();
  old.replaceWith(canvas);
  try {{ window.viewer = showPainting(canvas, decode(bytes), info); }} catch (err) {{ info.textContent = String(err); }}
  window.done = true;
}}
const src = new URLSearchParams(location.search).get("src");
if (src) {{
  fetch(src).then((r) => streamPainting(document.getElementById("canvas"), r, info))
    .then((v) => {{ window.viewer = v; }}, (err) => {{ info.textContent = String(err); }})
    .finally(() => {{ window.done = true; }});
}}
else show(base64Bytes(document.getElementById("painting").textContent));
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
        body = REEXPORT.sub("", text)
        body = IMPORT.sub(lambda m: f'const {{{m.group(1)}}} = __modules["{m.group(2)}"];\n', body)
        body = re.sub(r"^export (?=(?:async )?(?:function|class|const|let) )", "", body, flags=re.MULTILINE)
        parts.append(f'__modules["./{name}"] = (() => {{\n{body}\nreturn {{ {", ".join(exports)} }};\n}})();')
    return "\n".join(parts)


def painting_page(stream: bytes, title: str, width: int) -> bytes:
    """The page of the binary stroke stream ``stream``, drawn ``width`` pixels wide unless ?width= says."""
    data = base64.b64encode(stream).decode("ascii")
    lines = "\n".join(data[i:i + 120] for i in range(0, len(data), 120))
    text = PAGE.format(title=html.escape(title), width=width, data=lines, bundle=bundle().replace("</script", "<\\/script"))
    return text.encode("utf-8")
