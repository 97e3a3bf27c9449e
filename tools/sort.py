"""strokes-sort: reorder the strokes of a painting."""

import click

from strokefmt.cli import history_line, input_argument, output_option, read_whole, text_option, tool, write_painting

NAME = "strokes-sort"


@tool(NAME, examples="""
strokes-sort --by size --reverse painting.strokes > big-first.strokes
strokes-sort --by position painting.strokes | strokes-render -o p.png
strokes-sort --by class,luminance analysed.strokes
""")
@input_argument
@click.option("--by", "keys", metavar="KEY[,KEY...]", required=True,
              help="Sort keys, most significant first: a column name (x, y, size, direction, ...) or "
                   "position (along a Hilbert curve), color (r, g, b), luminance (0.3r+0.59g+0.11b), hue.")
@click.option("--reverse", is_flag=True, help="Largest first (equal keys keep their order).")
@output_option
@text_option
def main(input, keys, reverse, output, as_text):
    """Sort the strokes of FILE (stdin by default), stably.

    The order of strokes is the order they are painted in: sorting by size
    with --reverse paints big strokes first and details over them.
    """
    from strokefmt.ops.order import sort_strokes

    painting = read_whole(input)
    painting = sort_strokes(painting, [k.strip() for k in keys.split(",") if k.strip()], reverse=reverse)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
