"""strokes-relax: approximate an image by relaxation (Haeberli, Figure 10), grown as primitive grows."""

import time

import click
from click.core import ParameterSource

from strokefmt.cli import history_line, output_option, progress, read_whole, seed_option, text_option, tool, write_painting
from strokefmt.cli.shared_options import Number, OpacityOrAuto, choice_list
from strokefmt.format.limits import MAX_IMAGE_PIXELS
from strokefmt.methods.haeberli.relax_shapes import SHAPES as NAMES

NAME = "strokes-relax"
SHAPES = (*NAMES, "all")


@tool(NAME, examples="""
strokes-relax photo.png > relaxed.strokes                         # 100 rotated rectangles
strokes-relax photo.png --count 200 --shape triangle --seconds 5 | strokes-render -o tri.png --width 1024
strokes-relax photo.png --shape ellipse,rotated-ellipse --alpha 0.5 --seed 3 > ellipses.strokes
strokes-relax photo.png --shape all --count 50 --frames-out 'step-%04d.strokes'   # every step, to animate
strokes-relax photo.png start.strokes --iterations 5000 > better.strokes   # relax an existing painting
strokes-relax photo.png --brush bristle --seconds 30 | strokes-render -o marks.png --width 2048   # brush marks
strokes-relax photo.png --brush oilbrush2 --brushes ip/brush --ink grey-tint > oil.strokes   # Image Painter's brush
""")
@click.argument("target", metavar="TARGET")
@click.argument("input", metavar="[IN]", required=False)
@click.option("--count", type=click.IntRange(1, 1_000_000), default=100, show_default=True,
              help="Shapes to grow when there is no IN painting (always reached).")
@click.option("--shape", "shapes", multiple=True, default=("rotated-rectangle",), show_default=True,
              callback=choice_list(SHAPES), help=f"Shape to grow (repeatable, or a comma list; a mix picks at random): "
                                     f"{', '.join(SHAPES)}.")
@click.option("--alpha", type=OpacityOrAuto(0.01, 1), default="auto", show_default=True,
              help="Opacity of every shape, or auto: each shape's own, searched with it (Geometrize's default is "
                   "0.5; auto gives more PSNR and SSIM at every count measured, bench/image_painter.py).")
@click.option("--iterations", type=click.IntRange(min=0), default=None,
              help="Relaxation rounds after growing [default: 50 a shape, or as many as --seconds allows].")
@click.option("--seconds", type=Number(min=0, min_open=True, max=86400), default=None,
              help="Time budget: growth takes at most 30 % (with less search when it must), relaxation the "
                   "rest (not reproducible: it depends on the machine).")
@click.option("--anneal", type=Number(min=0, max=100), default=None,
              help="Relaxation's starting temperature, a share of the squared error a stroke stands for: worse "
                   "changes are kept now and then, less as the rounds run out, so the search leaves a local "
                   "minimum; 0 for a plain hill climb [default: 0.15].")
@click.option("--work-size", type=click.IntRange(min=8, max=2048), default=256, show_default=True,
              help="Longest side of the working resolution (strokes stay in the target's pixels; the search "
                   "keeps about 100 bytes a working pixel).")
@click.option("--candidates", type=click.IntRange(1, 100_000), default=200, show_default=True,
              help="Random shapes each hill climb starts from.")
@click.option("--climbs", type=click.IntRange(1, 256), default=4, show_default=True,
              help="Hill climbs a shape, run on every core.")
@click.option("--age", type=click.IntRange(1, 100_000), default=100, show_default=True,
              help="Failed mutations in a row that end a climb.")
@click.option("--brush", default=None, metavar="NAME",
              help="Then paint the shapes (rectangles, ellipses, circles) as stamps of texture:NAME (NAME.png in a "
                   "--brushes folder, or built in: bristle, bristle-dry, bristle-wide, flat, dab), relaxed as drawn "
                   "in half of --seconds, or 20 rounds a shape (or --iterations).")
@click.option("--brushes", "brush_folders", multiple=True, metavar="DIR",
              help="Folder of --brush's image (repeatable); render with the same --brushes.")
@click.option("--ink", default=None, metavar="HOW",
              help="How --brush's image is read: auto, light, dark, grey-alpha or grey-tint (Image Painter's).")
@click.option("--frames-out", default=None, metavar="PATTERN",
              help="Also write the painting as it grows: a pattern with one %d ('step-%04d.strokes'), "
                   "numbered from 0, for strokes-render to animate.")
@click.option("--frames-every", type=click.IntRange(min=1), default=1, show_default=True,
              help="A frame every N shapes grown (and every N chunks of 256 relaxation rounds), and the last.")
@seed_option
@output_option
@text_option
@click.pass_context
def main(ctx, target, input, count, shapes, alpha, iterations, seconds, anneal, work_size, candidates, climbs, age,
         brush, brush_folders, ink, frames_out, frames_every, seed, output, as_text):
    """Paint TARGET with a few shapes: grown as primitive and Geometrize grow them, then relaxed.

    Each shape is the best of --climbs hill climbs (on every core), each from the best of --candidates random
    shapes, its colour solved in closed form from the pixels it covers.  Then the whole painting is relaxed
    (Haeberli): a random stroke is perturbed, or moved in the painting's order, and the change kept if the RMS
    difference to TARGET falls (annealed: now and then when it rises a little, the best painting passed kept),
    its colour re-solved for what lies under and over it.  The painting records meta blend srgb (strokes-render
    blends so) and its working rmse.  With IN, that painting is relaxed instead, its strokes and count kept
    (compiled when it is made of these shapes, else by the renderer).  With --brush, the shapes then become
    stamps of a brush image, relaxed again as drawn.  Same seed and budget of rounds: same bytes.
    """
    from strokefmt.format.sequence import FrameWriter
    from strokefmt.imaging.imageio import load_image
    from strokefmt.methods.haeberli.relax import RelaxOptions, approximate
    from strokefmt.methods.haeberli.relax_brush import brush_entry

    given = {k for k in ("alpha", "brush_folders", "ink") if ctx.get_parameter_source(k) != ParameterSource.DEFAULT}
    entry = brush_entry(brush, ink, given - {"alpha"}, input is not None)
    frames = FrameWriter(frames_out, what="--frames-out") if frames_out is not None else None
    image = load_image(target, MAX_IMAGE_PIXELS)[..., :3]
    start = read_whole(input) if input else None

    def on_frame(painting):
        painting.header.add_history(history_line(NAME))
        frames.write(painting, source=target, frame=frames.number)

    with progress(NAME, length=1000, show=lambda rmse: None if rmse is None else f"RMSE {rmse:.4f}") as update:
        options = RelaxOptions(count=count, shapes=shapes, alpha=alpha, iterations=iterations, seconds=seconds,
                               candidates=candidates, climbs=climbs, age=age, work_size=work_size, seed=seed,
                               **({} if anneal is None else {"anneal": anneal}),
                               frames_every=frames_every, brush=entry, brush_folders=brush_folders,
                               on_step=None if update is None else lambda fraction, rmse: update(fraction * 1000, rmse),
                               on_frame=on_frame if frames is not None else None)
        began = time.perf_counter()
        painting = approximate(image, options, start=start)
    overrun = time.perf_counter() - began
    if seconds is not None and overrun > 2 * seconds + 1:
        click.echo(f"{NAME}: warning: {len(painting.strokes)} shapes took {overrun:.1f} s, past --seconds "
                   f"{seconds:g}: the budget shortens the search, never the count", err=True)
    painting.header.meta["source"] = target
    if start is not None:
        painting.header.history = list(start.header.history)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
