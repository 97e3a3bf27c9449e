"""strokes-duplicate: Renoir's duplicated strokes (Kasao and Miyata 4.4.2)."""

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

NAME = "strokes-duplicate"


@tool(NAME, examples="""
strokes-duplicate --where 'class == 2 and level > 1' --copies 2 analysed.strokes > renoir.strokes
strokes-duplicate --copies 4 --spacing 0.8 --shrink 0.9 analysed.strokes
""")
@input_argument
@where_option("class == 2", "The strokes to duplicate.")
@click.option("--copies", type=click.IntRange(0, 1000), default=2, show_default=True, help="Copies of each stroke.")
@click.option("--spacing", type=FINITE, default=1.0, show_default=True,
              help="Distance between copies, in stroke widths, across the stroke (its secondary axis).")
@click.option("--shrink", type=FINITE, default=0.85, show_default=True, help="Size factor of each farther copy.")
@output_option
@text_option
def main(input, where, copies, spacing, shrink, output, as_text):
    """Duplicate strokes side by side across their direction, the roughly
    painted areas of Renoir's style (Kasao and Miyata 4.4.2)."""
    from strokefmt.methods.kasao.style_operators import duplicate
    from strokefmt.ops.select import Selector

    painting = read_whole(input)
    mask = Selector(painting.header, where).mask(painting.strokes)
    painting = duplicate(painting, mask, copies=copies, spacing=spacing, shrink=shrink)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
