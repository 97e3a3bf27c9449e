"""strokes-map: assign columns from expressions."""

import re

import click

from strokefmt.cli import open_reader, output_option, seed_option, stream_through, text_option, tool, where_option

NAME = "strokes-map"
_ASSIGNMENT = re.compile(r"^\s*[A-Za-z_][A-Za-z0-9_]*\s*=(?!=)")


@tool(NAME, examples="""
strokes-map 'size = size * 1.5' painting.strokes
strokes-map --where 'class == 2' 'size = size * 1.5' 'bend = 1.6' < analysed.strokes
strokes-map 'shape = "cone"' painting.strokes | strokes-render -o cells.png
strokes-map --seed 4 'direction = direction + 20 * randn()' painting.strokes
""")
@click.argument("args", metavar="ASSIGNMENT... [FILE]", nargs=-1, required=True)
@where_option(None, "Change only the strokes where EXPR holds.")
@seed_option
@output_option
@text_option
def main(args, where, seed, output, as_text):
    """Set columns of every stroke: each ASSIGNMENT is 'COLUMN = EXPR'.

    Assignments apply in order, each seeing the results of those before it.
    A column that does not exist yet is added (standard columns with the
    spec's type, others as f32).  The last argument, if it is not an
    assignment, is the input FILE (stdin by default).  The expression
    language is strokes-select's.
    """
    from strokefmt.ops.select import Mapper

    args = list(args)
    path = "-"
    if args and not _ASSIGNMENT.match(args[-1]):
        path = args.pop()
    for a in args:
        if not _ASSIGNMENT.match(a):
            raise click.UsageError(f"{a!r} is not an assignment 'COLUMN = EXPR' (only the last argument may be "
                                   "the input FILE)")
    if not args:
        raise click.UsageError("give at least one assignment, e.g. 'size = size * 2'")
    reader = open_reader(path)
    mapper = Mapper(reader.header, args, where=where, seed=seed)
    stream_through(NAME, reader, mapper.header, mapper, output, as_text)
