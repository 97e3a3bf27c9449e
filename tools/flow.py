"""strokes-flow: the Van Gogh transformation of Kasao and Miyata (4.4.1)."""

import click

from strokefmt.cli import (
    FINITE,
    history_line,
    input_argument,
    output_option,
    read_whole,
    text_option,
    tool,
    where_option,
    write_painting,
)

NAME = "strokes-flow"


@tool(NAME, examples="""
img2strokes photo.jpg --method kasao --units figure11 | strokes-flow --where 'class == 2' > swirl.strokes
strokes-flow --iterations 100 --neighbours 8 --max-thinness 0.9 analysed.strokes
""")
@input_argument
@where_option("class == 2", "The strokes taking part.")
@click.option("--iterations", type=click.IntRange(min=0), default=100, show_default=True)
@click.option("--neighbours", type=click.IntRange(min=1), default=8, show_default=True,
              help="How many nearest strokes each one looks at.")
@click.option("--max-thinness", type=FINITE, default=0.9, show_default=True,
              help="Strokes thinner than this are not changed (they pass their values on).")
@click.option("--carry-thinness", is_flag=True, help="Also keep the carried thinness in the strokes.")
@output_option
@text_option
def main(input, where, iterations, neighbours, max_thinness, carry_thinness, output, as_text):
    """Carry directions and thinness from the thinnest (most conspicuous)
    strokes to their neighbours, iteration after iteration: Van Gogh's
    swirling strokes (Kasao and Miyata 4.4.1)."""
    from strokefmt.methods.kasao.style_operators import flow
    from strokefmt.ops.select import Selector

    painting = read_whole(input)
    mask = Selector(painting.header, where).mask(painting.strokes)
    painting = flow(painting, mask, iterations=iterations, neighbours=neighbours, max_thinness=max_thinness,
                    carry_thinness=carry_thinness)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
