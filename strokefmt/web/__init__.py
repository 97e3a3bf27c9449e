"""The format on the web: strokefmt/web/src holds a JavaScript reader of both encodings (index.js), a Canvas 2D
renderer (render.js, texture brushes in textures.js) and a viewer (viewer.js), ES modules with no dependencies;
strokefmt.render.html puts them and a painting into one page (strokes-render -o painting.html)."""

from pathlib import Path

#: The modules, each after the ones it imports.
MODULES = ("errors.js", "json.js", "header.js", "members.js", "binary.js", "text.js", "stream.js", "index.js",
           "colour.js", "raster.js", "target.js", "surface.js", "partition.js", "png.js", "textures.js", "paths.js",
           "render.js", "viewer.js")


def sources() -> dict:
    """Each module's text, by file name."""
    folder = Path(__file__).resolve().parent / "src"
    return {name: (folder / name).read_text(encoding="utf-8") for name in MODULES}
