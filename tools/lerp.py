"""strokes-lerp: interpolate or extrapolate between two paintings."""

import click

from strokefmt.cli import FINITE, history_line, read_whole, text_option, tool, write_painting

NAME = "strokes-lerp"


@tool(NAME, examples="""
strokes-lerp a.strokes b.strokes --t 0.5 > halfway.strokes
strokes-lerp a.strokes b.strokes --t 1.5 > beyond-b.strokes          # extrapolate
strokes-lerp a.strokes b.strokes --frames 25 -o 'frame-%04d.strokes'  # t = 0 .. 1
strokes-lerp a.strokes b.strokes --frames 50 --ease smooth -o 'f-%04d.strokes'
strokes-lerp a.strokes b.strokes --match order --t 0.5     # i-th stroke to i-th (equal counts)
""")
@click.argument("a", metavar="A")
@click.argument("b", metavar="B")
@click.option("--t", "t", type=FINITE, default=None, help="0 gives A, 1 gives B; below 0 or above 1 extrapolates.")
@click.option("--frames", type=click.IntRange(1, 100_000), default=None,
              help="Write N frames from --from to --to; -o is then a printf pattern ('frame-%04d.strokes').")
@click.option("--from", "t0", type=FINITE, default=0.0, show_default=True, help="t of the first frame.")
@click.option("--to", "t1", type=FINITE, default=1.0, show_default=True, help="t of the last frame.")
@click.option("--ease", type=click.Choice(["linear", "smooth", "in", "out", "in-out"]), default="linear",
              show_default=True, help="Easing curve of --frames: smooth is smoothstep, in/out/in-out cubic.")
@click.option("--match", "method", type=click.Choice(["auto", "id", "exact", "bucket", "order"]), default="auto",
              show_default=True,
              help="How strokes find their partners: by id (auto when both carry ids), an optimal assignment "
                   "on position, colour, size and direction (exact; auto up to 2000 strokes a side), the same "
                   "in spatial cells (bucket; auto beyond), or the i-th to the i-th (order).")
@click.option("-o", "--output", metavar="FILE|PATTERN", default="-", show_default=True,
              help="Output file, or with --frames a pattern with one %d (numbered from 0).")
@text_option
def main(a, b, t, frames, t0, t1, ease, method, output, as_text):
    """Move every stroke of painting A towards its counterpart in B.

    Strokes are matched by id, or by an optimal assignment on position,
    colour, size and direction; each moves to its partner in a straight
    line: positions, colours and sizes linearly, directions along the
    shorter arc; colours and alpha stay in range when extrapolating.  A
    stroke with no partner fades in or out (alpha and size to zero), and
    the painting order moves from A's to B's.  t = 0 gives A and t = 1 B
    exactly.  The paintings need the same canvas (see strokes-xform).  '-'
    reads one of them from stdin.
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.sequence import FrameWriter
    from strokefmt.ops.lerp import Tween, frame_times

    if (t is None) == (frames is None):
        raise click.UsageError("give exactly one of --t T or --frames N")
    if a == "-" and b == "-":
        raise StrokeError("usage", "stdin ('-') can be read only once")
    if frames is not None and output == "-":
        raise click.UsageError("--frames needs -o PATTERN, e.g. -o 'frame-%04d.strokes'")
    writer = FrameWriter(output, frames, text=as_text) if frames is not None else None
    pa, pb = read_whole(a), read_whole(b)
    line = history_line(NAME)
    tween = Tween(pa, pb, method)
    if writer is None:
        painting = tween.at(float(t))
        painting.header.add_history(line)
        return write_painting(painting, output, as_text)
    for value in frame_times(frames, t0, t1, ease):
        painting = tween.at(float(value))
        painting.header.add_history(f"{line}  # frame t={float(value)!r}")
        writer.write(painting)
