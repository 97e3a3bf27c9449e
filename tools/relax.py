"""strokes-relax: approximate an image by relaxation (Haeberli, Figure 10)."""

import click

from ._common import Number, history_line, output_option, read_whole, seed_option, text_option, tool, write_painting

NAME = "strokes-relax"


@tool(NAME, examples="""
strokes-relax photo.png --count 100 --seconds 20 > relaxed.strokes
strokes-relax photo.png --count 100 --iterations 20000 --seed 3 | strokes-render -o relaxed.png --width 1024
strokes-relax photo.png start.strokes --iterations 5000 > better.strokes   # relax an existing painting
""")
@click.argument("target", metavar="TARGET")
@click.argument("input", metavar="[IN]", required=False)
@click.option("--count", type=click.IntRange(min=1), default=100, show_default=True,
              help="Strokes to grow when there is no IN painting.")
@click.option("--iterations", type=click.IntRange(min=0), default=None,
              help="Relaxation steps after growing (reproducible with --seed).")
@click.option("--seconds", type=Number(min=0, min_open=True), default=None,
              help="Time budget for growing and relaxing (not reproducible: it depends on the machine).")
@click.option("--alpha", type=Number(0.01, 1), default=0.5, show_default=True, help="Stroke opacity.")
@click.option("--work-size", type=click.IntRange(min=8), default=96, show_default=True,
              help="Longest side of the working resolution (strokes stay in the target's pixels).")
@click.option("--candidates", type=click.IntRange(min=1), default=100, show_default=True,
              help="Random candidates per hill climb when growing.")
@click.option("--climbs", type=click.IntRange(min=1), default=4, show_default=True, help="Hill climbs per stroke.")
@seed_option
@output_option
@text_option
def main(target, input, count, iterations, seconds, alpha, work_size, candidates, climbs, seed, output, as_text):
    """Paint TARGET with a few strokes by stochastic relaxation.

    Strokes are grown one at a time (each the best of random candidates,
    hill-climbed, its colour solved from the pixels it covers, as primitive
    does), then the whole painting is relaxed: a random stroke is perturbed
    and the change kept if the RMS difference to TARGET falls (Haeberli).
    With IN, that painting is relaxed instead.  Give --iterations or
    --seconds (or both: whichever ends first).
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.imaging.imageio import load_image
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate

    if iterations is None and seconds is None:
        raise StrokeError("usage", "give --iterations N or --seconds S")
    image = load_image(target, 400_000_000)[..., :3]
    start = read_whole(input) if input else None
    options = RelaxOptions(count=count, iterations=iterations, seconds=seconds, alpha=alpha, work_size=work_size,
                           candidates=candidates, climbs=climbs, seed=seed)
    painting = approximate(image, options, start=start)
    painting.header.meta["source"] = target
    if start is not None:
        painting.header.history = list(start.header.history)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
