"""strokes-import: paintings from other programs (primitive, Geometrize) as stroke files."""

import click

from strokefmt.cli import history_line, output_option, parse_pair, text_option, tool, write_painting

NAME = "strokes-import"


@tool(NAME, examples="""
strokes-import shapes.svg -o painting.strokes                  # primitive's or Geometrize's SVG
strokes-import shapes.json --canvas 1024x768 | strokes-render -o poster.png --width 8000
strokes-import shapes.svg | strokes-noise --position 2 | strokes-render -o wobbly.png
strokes-import actions.npy --canvas 512x512 -o painting.strokes   # Learning to Paint's strokes
strokes-import photo_strokes.npz --canvas 512x512 | strokes-render -o oil.png  # Stylized Neural Painting
strokes-import flower.json --ip-brush oilbrush2 | strokes-render -o f.png --brushes ip/brush  # Image Painter's
""")
@click.argument("input", metavar="FILE")
@click.option("--from", "kind", type=click.Choice(["auto", "svg", "geometrize-json", "learning-to-paint",
                                                  "stylized-neural-painting", "paint-transformer",
                                                  "image-painter"]),
              default="auto", show_default=True,
              help="The file's layout [default: from its extension (.svg, .json, .npy, .npz), then its first "
                   "byte; a .npy of 8 columns is paint-transformer's].")
@click.option("--canvas", default=None, metavar="WxH",
              help="Canvas in pixels of a file that does not say (Geometrize JSON [default: the shapes' extent], "
                   "Learning to Paint's actions [default: 512x512]).")
@click.option("--rgb", is_flag=True,
              help="learning-to-paint: the colours are R, G, B (the program's own are B, G, R, as OpenCV reads).")
@click.option("--ip-brush", default="watercolor1", show_default=True, metavar="NAME",
              help="image-painter: its brush (ip.py --b), a texture brush NAME.png to render with --brushes "
                   "(its brush/ folder); 'none' for ellipses over the same boxes.")
@click.option("--ip-opacity", is_flag=True, help="image-painter: the brush's grey is the alpha (ip.py -o).")
@output_option
@text_option
def main(input, kind, canvas, rgb, ip_brush, ip_opacity, output, as_text):
    """Read FILE, written by primitive (github.com/fogleman/primitive), Geometrize (its SVG or JSON
    export), Learning to Paint (its actions, a .npy of shape (n, 13)), Stylized Neural Painting (its
    _strokes.npz), Paint Transformer (param2stroke's rows, a .npy of shape (n, 8)) or Image Painter (its
    JSON, told by its "shape" and "Q"), and write it as a stroke stream:
    rectangles and ellipses, rotated or not, and circles become stamps of the same brushes; triangles and
    polygons become `fill` path strokes; lines, polylines and quadratic Beziers become path strokes (format
    1.2).  docs/INTEROP.md gives every mapping.
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.interop.geometrize_json import read_geometrize_json
    from strokefmt.interop.svg_in import read_svg

    if input == "-":
        data = click.get_binary_stream("stdin").read()
    else:
        try:
            with open(input, "rb") as f:
                data = f.read()
        except FileNotFoundError:
            raise StrokeError("io", "no such file", input) from None
        except OSError as exc:
            raise StrokeError("io", exc.strerror or str(exc), input) from None
    if kind == "auto":
        kind = guess_kind(input, data)
    w, h = parse_pair(canvas, "--canvas", sep="x") if canvas else (None, None)
    if canvas and not (0 < w <= 1e7 and 0 < h <= 1e7):
        raise click.BadParameter(f"{canvas!r}: sides in (0, 1e7]", param_hint="--canvas")
    if kind == "svg":
        painting = read_svg(data, input)
    elif kind == "image-painter":
        from strokefmt.interop.image_painter import read_image_painter_json
        painting = read_image_painter_json(data, input, None if ip_brush == "none" else ip_brush, ip_opacity)
    elif kind in ("learning-to-paint", "stylized-neural-painting", "paint-transformer"):
        painting = _neural(kind, data, input, w or 512.0, h or 512.0, rgb)
    else:
        painting = read_geometrize_json(data, input, w, h)
    painting.header.meta["source"] = input
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)


def _neural(kind, data, name, w, h, rgb):
    from strokefmt.interop import neural
    if kind == "learning-to-paint":
        if neural.npy_columns(data) == 8:  # a .npy of (n, 8): Paint Transformer's
            return neural.paint_transformer(neural.read_actions(data, name, 8), w, h)
        return neural.learning_to_paint(neural.read_actions(data, name), w, h, bgr=not rgb)
    if kind == "paint-transformer":
        return neural.paint_transformer(neural.read_actions(data, name, 8), w, h)
    return neural.stylized_neural_painting(*neural.read_snp(data, name), w, h)


def guess_kind(name: str, data: bytes) -> str:
    lower = name.lower()
    if lower.endswith(".svg"):
        return "svg"
    if lower.endswith(".json") or data.lstrip()[:1] == b"{":
        from strokefmt.interop.image_painter import looks_like
        if looks_like(data):
            return "image-painter"
    if lower.endswith(".json"):
        return "geometrize-json"
    if lower.endswith(".npz") or data[:4] == b"PK\x03\x04":
        return "stylized-neural-painting"
    if lower.endswith(".npy") or data[:6] == b"\x93NUMPY":
        return "learning-to-paint"
    return "geometrize-json" if data.lstrip()[:1] in (b"{", b"[") else "svg"
