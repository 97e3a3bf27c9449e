"""strokes-export: stroke files as other programs' shapes (Geometrize's JSON) or as SVG."""

import click

from ._common import input_argument, read_whole, tool

NAME = "strokes-export"


@tool(NAME, examples="""
strokes-export painting.strokes -o shapes.json        # Geometrize's JSON shape list
strokes-export painting.strokes -o painting.svg       # SVG at the canvas's size
strokes-relax photo.png --count 100 --iterations 2000 | strokes-export -o shapes.json
""")
@input_argument
@click.option("-o", "--output", required=True, metavar="FILE",
              help="Where to write: .json (Geometrize's shape list) or .svg; '-' for stdout with --to.")
@click.option("--to", "kind", type=click.Choice(["auto", "geometrize-json", "svg"]), default="auto",
              show_default=True, help="The layout [default: from the output's extension].")
def main(input, output, kind):
    """Write the painting FILE (stdin by default) for other programs: Geometrize's JSON (rects as rotated
    rectangles, ellipses as rotated ellipses, circles, three-cornered fill strokes as triangles, four-cornered
    ones that do not cross themselves as two triangles, path strokes as polylines; strokes of other brushes
    are left out, and counted on stderr), or SVG.
    """
    from strokefmt.format.atomic import AtomicOutput
    from strokefmt.format.errors import StrokeError

    painting = read_whole(input)
    if kind == "auto":
        kind = "svg" if output.lower().endswith(".svg") else "geometrize-json" if output.lower().endswith(
            ".json") else None
        if kind is None:
            raise StrokeError("usage", f"cannot tell the layout from {output!r}: give --to or a .json or .svg name",
                              option="to")
    if kind == "svg":
        from strokefmt.render.svg import painting_to_svg
        w, h = (max(1, round(v)) for v in (painting.header.width, painting.header.height))
        data, skipped = painting_to_svg(painting, w, h), 0
    else:
        from strokefmt.interop.geometrize_json import write_geometrize_json
        data, skipped = write_geometrize_json(painting)
    if skipped:
        click.echo(f"{NAME}: {skipped} strokes of brushes Geometrize has no shape for were left out", err=True)
    if output == "-":
        click.get_binary_stream("stdout").write(data)
        return
    with AtomicOutput(output) as out:
        out.write(data)
