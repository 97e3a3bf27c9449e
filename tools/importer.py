"""strokes-import: paintings from other programs (primitive, Geometrize) as stroke files."""

import click

from ._common import history_line, output_option, parse_pair, text_option, tool, write_painting

NAME = "strokes-import"


@tool(NAME, examples="""
strokes-import shapes.svg -o painting.strokes                  # primitive's or Geometrize's SVG
strokes-import shapes.json --canvas 1024x768 | strokes-render -o poster.png --width 8000
strokes-import shapes.svg | strokes-noise --position 2 | strokes-render -o wobbly.png
""")
@click.argument("input", metavar="FILE")
@click.option("--from", "kind", type=click.Choice(["auto", "svg", "geometrize-json"]), default="auto",
              show_default=True, help="The file's layout [default: from its extension, then its first byte].")
@click.option("--canvas", default=None, metavar="WxH",
              help="Canvas of a Geometrize JSON file in pixels (the JSON does not say) [default: the shapes' "
                   "extent].")
@output_option
@text_option
def main(input, kind, canvas, output, as_text):
    """Read FILE, written by primitive (github.com/fogleman/primitive) or Geometrize (its SVG or JSON
    export), and write it as a stroke stream: rectangles and ellipses, rotated or not, and circles become
    stamps of the same brushes; triangles and polygons become `fill` path strokes; lines, polylines and
    quadratic Beziers become path strokes (format 1.2).  docs/INTEROP.md gives every mapping.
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
        lower = input.lower()
        kind = ("svg" if lower.endswith(".svg") else "geometrize-json" if lower.endswith(".json")
                else "geometrize-json" if data.lstrip()[:1] in (b"{", b"[") else "svg")
    if kind == "svg":
        painting = read_svg(data, input)
    else:
        w, h = parse_pair(canvas, "--canvas", sep="x") if canvas else (None, None)
        if canvas and not (w > 0 and h > 0):
            raise click.BadParameter(f"{canvas!r}: both sides must be positive", param_hint="--canvas")
        painting = read_geometrize_json(data, input, w, h)
    painting.header.meta["source"] = input
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
