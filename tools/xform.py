"""strokes-xform: geometric transforms of a painting."""

import click

from strokefmt.cli import (
    FINITE,
    history_line,
    input_argument,
    output_option,
    parse_pair,
    read_whole,
    text_option,
    tool,
    write_painting,
)

NAME = "strokes-xform"


def _pair(what):
    def convert(ctx, param, value):
        if value is None:
            return None
        if "," not in value:
            v = parse_pair(value, what, count=1)[0]
            return (v, v)
        return tuple(parse_pair(value, what))
    return convert


def _numbers(count, sep, what):
    def convert(ctx, param, value):
        return None if value is None else tuple(parse_pair(value, what, sep=sep, count=count))
    return convert


@tool(NAME, examples="""
strokes-xform --stroke-scale 0.5 painting.strokes > finer.strokes   # Haeberli: scale strokes down
strokes-xform --direction 30 painting.strokes                        # turn every stroke in place
strokes-xform --rotate 90 --flip h painting.strokes
strokes-xform --crop 100,100,400,300 painting.strokes > detail.strokes
strokes-xform --resize 2048x1280 painting.strokes
""")
@input_argument
@click.option("--stroke-scale", type=FINITE, default=1.0, metavar="F", help="Multiply every stroke's size.")
@click.option("--direction", type=FINITE, default=0.0, metavar="DEG", help="Add DEG to every direction.")
@click.option("--flip", type=click.Choice(["h", "v", "hv"]), default=None, help="Mirror left-right (h), top-bottom (v).")
@click.option("--rotate", type=FINITE, default=0.0, metavar="DEG",
              help="Turn the painting about the canvas centre, counter-clockwise (directions turn too).")
@click.option("--scale", callback=_pair("--scale"), default=None, metavar="S|SX,SY",
              help="Scale positions, sizes and the canvas.")
@click.option("--translate", callback=_numbers(2, ",", "--translate"), default=None, metavar="DX,DY",
              help="Move every stroke, canvas units.")
@click.option("--crop", callback=_numbers(4, ",", "--crop"), default=None, metavar="X,Y,W,H",
              help="Keep this rectangle as the canvas; drop strokes that miss it.")
@click.option("--resize", callback=_numbers(2, "x", "--resize"), default=None, metavar="WxH",
              help="New canvas size; positions and sizes scale to fit.")
@output_option
@text_option
def main(input, stroke_scale, direction, flip, rotate, scale, translate, crop, resize, output, as_text):
    """Scale, rotate, translate, flip, crop or resize a painting.

    Operations apply in the order the options are listed above, whatever
    their order on the command line.  Positions are canvas units from the
    top-left corner; angles are degrees counter-clockwise as displayed.
    """
    from strokefmt.ops.xform import Transform, transform

    t = Transform(stroke_scale=stroke_scale, direction=direction, flip=flip, rotate=rotate,
                  scale=scale or (1.0, 1.0), translate=translate or (0.0, 0.0), crop=crop, resize=resize)
    painting = transform(read_whole(input), t)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
