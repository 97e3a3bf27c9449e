"""strokes-grid: a rectangular array of strokes, with no image."""

import click

from strokefmt.cli import (
    FINITE,
    POSITIVE,
    Number,
    colour_callback,
    history_line,
    output_option,
    parse_pair,
    seed_option,
    shape_option,
    text_option,
    tool,
    write_painting,
)

NAME = "strokes-grid"


def _canvas(ctx, param, value):
    return tuple(parse_pair(value, "--canvas", sep="x"))




@tool(NAME, examples="""
strokes-grid --canvas 640x480 --spacing 8 > grid.strokes
strokes-grid --canvas 640x480 --spacing 8 --jitter 1 --seed 3 --shape rect --direction 45
strokes-grid --canvas 1920x1080 --spacing 12 | strokes-noise --position 4 | strokes-recolor frame.png
""")
@click.option("--canvas", callback=_canvas, required=True, metavar="WxH", help="Canvas size.")
@click.option("--units", type=click.Choice(["px", "mm", "cm", "in", "pt", "1"]), default="px", show_default=True,
              help="Units of the canvas (and of every position and size).")
@click.option("--spacing", type=POSITIVE, required=True, metavar="S", help="Distance between strokes.")
@click.option("--jitter", type=FINITE, default=0.0, show_default=True, metavar="J",
              help="Random offset, as a fraction of the spacing (1: anywhere in the cell).")
@click.option("--size", type=Number(min=0, max=1e15), default=None, metavar="S", help="Stroke size [default: 1.5 x spacing].")
@click.option("--color", "--colour", "color", callback=colour_callback, default="0.5,0.5,0.5", show_default=True,
              metavar="COLOUR", help="Colour of every stroke: a CSS name, #rrggbb[aa], or 3-4 numbers in 0..1.")
@click.option("--direction", type=FINITE, default=0.0, show_default=True, metavar="DEG", help="Stroke direction.")
@shape_option("circle")
@click.option("--ids", is_flag=True, help="Add an id column numbering the strokes.")
@seed_option
@output_option
@text_option
def main(canvas, units, spacing, jitter, size, color, direction, shape, ids, seed, output, as_text):
    """Write a painting of strokes on a regular grid, row by row.

    This is where rotoscoping starts (Haeberli): a grid, noise on positions
    (strokes-noise), then colours from a frame (strokes-recolor).
    """
    from strokefmt.ops.grid import grid

    painting = grid(canvas[0], canvas[1], spacing, jitter=jitter, seed=seed, size=size, color=color,
                    direction=direction, shape=shape, units=units, ids=ids)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
