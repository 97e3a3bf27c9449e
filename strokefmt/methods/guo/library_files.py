"""Brush libraries as folders: PNG brushes and an ``index.json`` (the library format ``strokefmt-brushes 1``).

An index names its brush files, their classes, aspects and colours; it is
read as untrusted input, like a stroke file (spec 12): every entry is
type-checked and every file name confined to the library's folder.
"""

from __future__ import annotations

import json
import os

import numpy as np

from strokefmt.format.brush_files import confined_relative
from strokefmt.format.errors import StrokeError
from strokefmt.format.values import read_json
from strokefmt.methods.guo.brushes import FORMAT, Brush, Library

#: Largest index.json read (a library of thousands of brushes takes well under a megabyte).
MAX_INDEX_BYTES = 16 * 1024 * 1024


def write_library(folder: str, library: Library) -> None:
    """Write ``library`` as ``folder``/index.json and PNGs (each written atomically).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from strokefmt.imaging.imageio import ImageWriter

    os.makedirs(folder, exist_ok=True)
    entries = []
    for b in library.brushes:
        name = b.name or f"c{b.klass}-{len(entries):03d}"
        image = b.image if b.image.ndim == 3 else np.dstack([np.ones(b.image.shape + (3,)), b.image])
        h, w = image.shape[:2]
        with ImageWriter(os.path.join(folder, name + ".png"), w, h, blend="srgb") as writer:
            writer.write_rows(0, np.dstack([image[..., :3] * image[..., 3:4], image[..., 3:4]]).astype(np.float32))
        entries.append({"file": name + ".png", "class": int(b.klass), "aspect": round(b.aspect, 3),
                        "lab": [round(float(v), 2) for v in b.lab]})
    if library.class_map is not None:
        cm = library.class_map
        grey = (cm.astype(np.float32) / 255.0)[..., None]
        with ImageWriter(os.path.join(folder, "classes.png"), cm.shape[1], cm.shape[0], blend="srgb",
                         alpha=False) as writer:
            writer.write_rows(0, np.dstack([grey, grey, grey, np.ones_like(grey)]))
    index = {"format": FORMAT, "classes": library.classes, "brushes": entries}
    from strokefmt.format.atomic import AtomicOutput
    out = AtomicOutput(os.path.join(folder, "index.json"))
    out.write((json.dumps(index, indent=1) + "\n").encode())
    out.commit()


def read_library(folder: str) -> Library:
    """The library in ``folder``.

    Raises
    ------
    StrokeError
        'io' for a missing folder, index or brush image; 'value' for an empty library.

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library
    construction".
    """
    from strokefmt.render.textures import read_brush

    if not os.path.isdir(folder):
        raise StrokeError("io", "no such brush folder", folder)
    path = os.path.join(folder, "index.json")
    if not os.path.isfile(path):
        pngs = sorted(p for p in os.listdir(folder) if p.lower().endswith(".png"))
        if not pngs:
            raise StrokeError("value", "the brush folder holds no brush (no index.json, no PNG)", folder)
        entries = [{"file": p, "class": 0} for p in pngs]
        classes = [{"id": 0, "name": "class-0", "lab": [50.0, 0.0, 0.0], "y": 0.5, "count": len(pngs)}]
    else:
        try:
            with open(path, encoding="utf-8") as f:
                index = read_json(f.read(MAX_INDEX_BYTES + 1)[:MAX_INDEX_BYTES])
        except (OSError, ValueError) as exc:
            raise StrokeError("io", f"cannot read the brush index: {exc}", path) from None
        if not isinstance(index, dict) or index.get("format") != FORMAT:
            raise StrokeError("value", f"not a brush index of format {FORMAT!r}", path)
        entries, classes = _checked_index(index, path)
    if not entries:
        raise StrokeError("value", "the brush library is empty", folder)
    brushes = []
    for e in entries:
        file = os.path.join(folder, confined_relative(e["file"], f"brush library entry {e['file']!r}"))
        if not os.path.isfile(file):
            raise StrokeError("io", "brush image missing", file)
        img = read_brush(file, blend="srgb")
        brushes.append(Brush(img, e.get("class", 0), tuple(e.get("lab", (50.0, 0.0, 0.0))),
                             os.path.splitext(e["file"])[0]))
    class_map = None
    if os.path.isfile(os.path.join(folder, "classes.png")):
        from strokefmt.imaging.imageio import read_image
        class_map = np.round(read_image(os.path.join(folder, "classes.png"))[..., 0] * 255).astype(np.int32)
    return Library(brushes, classes, folder=folder, class_map=class_map)


def _checked_index(index: dict, path: str):
    """The brush entries and classes of a library index, each checked: an index is untrusted like a stroke file."""
    entries, classes = index.get("brushes", []), index.get("classes", [])
    if not isinstance(entries, list) or not isinstance(classes, list):
        raise StrokeError("value", "brushes and classes must be lists", path)
    for e in entries:
        lab = e.get("lab", [50.0, 0.0, 0.0]) if isinstance(e, dict) else None
        if (not isinstance(e, dict) or not isinstance(e.get("file"), str)
                or not isinstance(e.get("class", 0), int) or isinstance(e.get("class", 0), bool)
                or not isinstance(lab, list) or len(lab) != 3
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in lab)):
            raise StrokeError("value", f"brush entry {str(e)[:60]!r}: needs a file name, an integer class and "
                                       "three L*a*b* numbers", path)
    for c in classes:
        if not isinstance(c, dict) or not isinstance(c.get("id"), int):
            raise StrokeError("value", f"class {str(c)[:60]!r}: needs an integer id", path)
    return entries, classes
