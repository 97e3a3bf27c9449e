"""strokes-select: keep the strokes where an expression holds."""

import click

from strokefmt.cli import input_argument, open_reader, output_option, seed_option, stream_through, text_option, tool

NAME = "strokes-select"


@tool(NAME, examples="""
strokes-select 'class == 2' analysed.strokes > homogeneous.strokes
strokes-select 'size > 4 and not (shape == "cone")' painting.strokes
strokes-select 'x < width / 2' painting.strokes                 # the left half
strokes-select --seed 1 'rand() < 0.25' painting.strokes        # a random quarter
""")
@click.argument("expression", metavar="EXPR")
@input_argument
@seed_option
@output_option
@text_option
def main(expression, input, seed, output, as_text):
    """Keep the strokes of FILE (stdin by default) for which EXPR is true.

    EXPR uses column names, numbers, "brush names", + - * / // % **,
    == != < <= > >=, and/or/not, and the functions listed in the README
    (abs, sqrt, min, max, clip, where, sind, cosd, rand, ...); width, height
    and index name the canvas size and the stroke's place in the stream.
    """
    from strokefmt.ops.select import Selector

    reader = open_reader(input)
    select = Selector(reader.header, expression, seed=seed)
    stream_through(NAME, reader, reader.header, select, output, as_text)
