"""strokes-lerp: interpolate or extrapolate between two paintings."""

import click

from ._common import Output, history_line, read_whole, text_option, tool

NAME = "strokes-lerp"


@tool(NAME, examples="""
strokes-lerp a.strokes b.strokes --t 0.5 > halfway.strokes
strokes-lerp a.strokes b.strokes --t 1.5 > beyond-b.strokes          # extrapolate
strokes-lerp a.strokes b.strokes --frames 25 -o 'frame-%04d.strokes'  # t = 0 .. 1
""")
@click.argument("a", metavar="A")
@click.argument("b", metavar="B")
@click.option("--t", "t", type=float, default=None, help="0 gives A, 1 gives B; below 0 or above 1 extrapolates.")
@click.option("--frames", type=click.IntRange(min=1), default=None,
              help="Write N frames from --from to --to; -o is then a printf pattern ('frame-%04d.strokes').")
@click.option("--from", "t0", type=float, default=0.0, show_default=True, help="t of the first frame.")
@click.option("--to", "t1", type=float, default=1.0, show_default=True, help="t of the last frame.")
@click.option("-o", "--output", metavar="FILE|PATTERN", default="-", show_default=True,
              help="Output file, or with --frames a pattern with one %d (numbered from 0).")
@text_option
def main(a, b, t, frames, t0, t1, output, as_text):
    """Move every stroke of painting A towards its counterpart in B.

    The i-th stroke of A moves to the i-th stroke of B: positions, colours
    and sizes linearly, directions along the shorter arc; colours and
    alpha stay in range when extrapolating.  The two paintings must have
    the same number of strokes and the same canvas.  '-' reads one of them
    from stdin.
    """
    from strokefmt.errors import StrokeError
    from strokefmt.lerp import frame_times, lerp
    from strokefmt.stream import StrokeWriter

    if (t is None) == (frames is None):
        raise click.UsageError("give exactly one of --t T or --frames N")
    if a == "-" and b == "-":
        raise StrokeError("usage", "stdin ('-') can be read only once")
    pa, pb = read_whole(a), read_whole(b)
    line = history_line(NAME)
    if frames is None:
        targets = [(t, output)]
    else:
        if output == "-":
            raise click.UsageError("--frames needs -o PATTERN, e.g. -o 'frame-%04d.strokes'")
        try:
            names = [output % i for i in range(frames)]
        except (TypeError, ValueError):
            raise click.BadParameter(f"{output!r} is not a pattern with one %d (e.g. 'frame-%04d.strokes')",
                                     param_hint="-o") from None
        if len(set(names)) != frames:
            raise click.BadParameter(f"{output!r} gives the same name to several frames", param_hint="-o")
        targets = list(zip(frame_times(frames, t0, t1), names))
    for value, path in targets:
        painting = lerp(pa, pb, float(value))
        painting.header.add_history(line if frames is None else f"{line}  # frame t={float(value)!r}")
        with Output(path, binary=not as_text) as f:
            with StrokeWriter(f, painting.header, text=as_text) as writer:
                writer.write(painting.strokes)
