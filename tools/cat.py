"""strokes-cat: concatenate paintings (later ones paint over earlier ones)."""

import click

from strokefmt.cli import Output, history_line, open_reader, output_option, text_option, tool

NAME = "strokes-cat"


@tool(NAME, examples="""
strokes-cat sky.strokes trees.strokes > scene.strokes    # trees painted over sky
strokes-cat --text painting.strokes | less                # binary to text
strokes-cat painting.txt > painting.strokes               # text to binary
strokes-cat --canvas union a.strokes b.strokes -o both.strokes
strokes-cat --colorspace srgb lab.strokes photo.strokes -o both.strokes   # convert, then combine
""")
@click.argument("inputs", metavar="[FILE]...", nargs=-1)
@output_option
@text_option
@click.option("--canvas", "canvas", type=click.Choice(["scale", "keep", "union"]), default="scale",
              show_default=True,
              help="When canvases differ: 'scale' maps each painting onto the first's canvas, 'keep' leaves "
                   "positions as they are, 'union' grows the canvas to hold every painting.")
@click.option("--colorspace", type=click.Choice(["srgb", "linear-srgb", "lab"]), default=None,
              help="Convert every painting's colours (and the background) to this colour space; paintings in "
                   "different spaces can then be combined [default: keep the first's, and require the others "
                   "to match].")
def main(inputs, output, as_text, canvas, colorspace):
    """Concatenate stroke streams: the strokes of each FILE in turn.

    With no FILE, or '-', read stdin.  Later paintings paint over earlier
    ones (Haeberli's overlay).  Columns are united (a column a painting lacks
    gets its fill value), brush tables are merged by name, and the canvas is
    the first painting's (see --canvas).  With one input the strokes pass
    through unchanged: this converts between the binary and text encodings,
    byte for byte.
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.stream import StrokeWriter
    from strokefmt.ops.combine import Converter, merge_headers

    inputs = list(inputs) or ["-"]
    if inputs.count("-") > 1:
        raise StrokeError("usage", "stdin ('-') can be read only once")
    readers = [open_reader(path) for path in inputs]
    header = merge_headers([r.header for r in readers], canvas=canvas, colorspace=colorspace)
    if len(readers) > 1 or header.colorspace != readers[0].header.colorspace:
        header.add_history(history_line(NAME))
    with Output(output, binary=not as_text) as f:
        writer = StrokeWriter(f, header, text=as_text)
        for reader in readers:
            for member, chunks in reader.iter_members():
                extra_cols = set(member.names) - set(header.names)
                extra_brushes = set(member.brush_names) - set(header.brush_names)
                if extra_cols or extra_brushes or (colorspace is None and member.colorspace != header.colorspace):
                    raise StrokeError("member", f"stream member {reader.members} brings columns or brushes "
                                                "the output was started without; give its parts as separate "
                                                "files", reader.name)
                convert = Converter(member, header, canvas=canvas)
                for chunk in chunks:
                    writer.write(convert(chunk))
        writer.close()
