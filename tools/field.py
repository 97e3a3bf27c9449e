"""strokes-field: turn strokes to a direction field from key curves or an example painting."""

import click

from strokefmt.cli import (
    history_line,
    input_argument,
    output_option,
    parse_pair,
    read_whole,
    seed_option,
    text_option,
    tool,
    write_painting,
)

NAME = "strokes-field"


@tool(NAME, examples="""
strokes-field --curves curves.txt painting.strokes > turned.strokes      # tangents of key curves (RBF)
strokes-field --curves sketch.svg painting.strokes > turned.strokes
strokes-field --example starry_night.jpg --rect 560,40,192,192 painting.strokes > swirled.strokes
strokes-grid --canvas 640x480 --spacing 8 --shape rect | strokes-field --curves c.txt | strokes-render -o f.png
""")
@input_argument
@click.option("--curves", "curves_path", default=None, metavar="FILE",
              help="Key curves (text polylines, one 'x,y x,y ...' a line, or SVG paths) in canvas units.")
@click.option("--example", "example_path", default=None, metavar="PAINTING",
              help="Synthesize the field from the brush directions of this painting (compass operator).")
@click.option("--rect", default=None, metavar="X,Y,W,H",
              help="The rectangle of PAINTING to measure (its pixels) [default: a square in its middle].")
@click.option("--cell", type=click.IntRange(min=4), default=16, show_default=True,
              help="Grid cell of the measured and synthesized fields, pixels.")
@seed_option
@output_option
@text_option
def main(input, curves_path, example_path, rect, cell, seed, output, as_text):
    """Set the direction of every stroke in FILE (stdin by default) from a
    direction field (Guo et al.): the tangents of key curves interpolated by
    radial basis functions, or a field synthesized over the canvas from the
    brush directions measured on a rectangle of an example painting."""
    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo.fields import directions_from_curves, directions_from_example

    if (curves_path is None) == (example_path is None):
        raise StrokeError("usage", "give --curves FILE or --example PAINTING")
    painting = read_whole(input)
    if curves_path is not None:
        directions_from_curves(painting, curves_path)
    else:
        box = None if rect is None else tuple(parse_pair(rect, "--rect", count=4))
        directions_from_example(painting, example_path, rect=box, cell=cell, seed=seed)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
