"""strokes-noise: add noise to stroke attributes."""

import click

from strokefmt.cli import FINITE, input_argument, open_reader, output_option, seed_option, stream_through, text_option, tool

NAME = "strokes-noise"


@tool(NAME, examples="""
strokes-noise --direction 10 painting.strokes > loose.strokes
strokes-grid --canvas 640x480 --spacing 8 | strokes-noise --position 3 --seed 7
strokes-noise --color 0.05 --size 0.2 --distribution uniform painting.strokes
""")
@input_argument
@click.option("--position", type=FINITE, default=0.0, metavar="UNITS", help="Offset of x and y, canvas units.")
@click.option("--color", "--colour", "color", type=FINITE, default=0.0, metavar="AMOUNT",
              help="Added to r, g, b (sRGB: 0..1), clipped to range.")
@click.option("--alpha", type=FINITE, default=0.0, metavar="AMOUNT", help="Added to a, clipped to 0..1.")
@click.option("--size", type=FINITE, default=0.0, metavar="FRACTION", help="Relative: size *= 1 + noise.")
@click.option("--direction", type=FINITE, default=0.0, metavar="DEGREES", help="Added to direction.")
@click.option("--distribution", type=click.Choice(["gaussian", "uniform"]), default="gaussian",
              show_default=True, help="Amounts are standard deviations (gaussian) or half-widths (uniform).")
@seed_option
@output_option
@text_option
def main(input, position, color, alpha, size, direction, distribution, seed, output, as_text):
    """Add random noise to the position, colour, size or direction of strokes.

    Works as a stream, in constant memory.  The noise a stroke gets depends
    only on the seed and the stroke's place in the stream.
    """
    from strokefmt.ops.noise import NoiseAmounts, Noiser

    reader = open_reader(input)
    noiser = Noiser(reader.header, NoiseAmounts(position, color, alpha, size, direction), seed=seed,
                    distribution=distribution)
    stream_through(NAME, reader, reader.header, lambda chunk: noiser(chunk, in_place=True), output, as_text)
