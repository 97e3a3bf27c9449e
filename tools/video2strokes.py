"""video2strokes: paint a video into one stroke file per frame, coherently."""

import click

from strokefmt.cli import FINITE, Number, history_line, progress, seed_option, shape_option, text_option, tool

NAME = "video2strokes"


@tool(NAME, examples="""
video2strokes clip.mp4 -o 'strokes/f-%04d.strokes'
video2strokes clip.mp4 -o 'f-%04d.strokes' --spacing 8 --shape ellipse --frames 50
video2strokes clip.mp4 -o 'f-%04d.strokes' && strokes-render 'f-%04d.strokes' -o painted.mp4
""")
@click.argument("video", metavar="VIDEO")
@click.option("-o", "--output", metavar="PATTERN", required=True,
              help="Frame files: a pattern with one %d, numbered from 0 ('f-%04d.strokes').")
@click.option("--spacing", type=Number(min=0, min_open=True), default=None,
              help="Stroke spacing, pixels [default: frame diagonal / 180].")
@click.option("--count", type=click.IntRange(min=1), default=None, help="About this many strokes instead.")
@click.option("--size", type=Number(min=0, min_open=True), default=None,
              help="Stroke length, pixels [default: 3.5 x spacing].")
@click.option("--jitter", type=Number(min=0, max=1), default=1.0, show_default=True,
              help="Random offset of new strokes in their cell, fraction of the spacing.")
@click.option("--detail", type=Number(min=0), default=0.8, show_default=True,
              help="Density of the fine strokes of the first frame where there is detail.")
@shape_option("rect")
@click.option("--direction", type=click.Choice(["gradient", "constant"]), default="gradient", show_default=True,
              help="Strokes along the edges of each frame, or all at --angle.")
@click.option("--angle", type=FINITE, default=45.0, show_default=True, help="Direction where edges are weak.")
@click.option("--saturate", type=Number(min=0), default=1.0, show_default=True,
              help="Saturation factor of the colours.")
@click.option("--flow", type=click.Choice(["ilk", "tvl1"]), default="ilk", show_default=True,
              help="Optical flow: iterative Lucas-Kanade (fast) or TV-L1 (finer, slower).")
@click.option("--flow-width", type=click.IntRange(min=16), default=400, show_default=True,
              help="Width at which the flow is measured.")
@click.option("--crowd", type=click.IntRange(min=1), default=6, show_default=True,
              help="Remove the newest strokes of a spacing-sized cell holding more than this many.")
@click.option("--frames", "max_frames", type=click.IntRange(min=1), default=None,
              help="Paint at most this many frames.")
@seed_option
@text_option
def main(video, output, spacing, count, size, jitter, detail, shape, direction, angle, saturate, flow, flow_width,
         crowd, max_frames, seed, as_text):
    """Paint every frame of VIDEO (any format FFmpeg decodes) into strokes
    that live across frames.

    The first frame is painted like img2strokes; then each stroke moves with
    the optical flow between frames (Litwinowicz 1997) and takes the colour
    and direction of the new frame; strokes are added where they thin out
    and removed where they crowd.  Every stroke keeps its id (the id
    column) from frame to frame, so the painted video does not flicker.
    Writes one stroke file per frame, numbered from 0.
    """
    from itertools import islice

    from strokefmt.format.sequence import FrameWriter, check_pattern
    from strokefmt.methods.haeberli.options import SampleOptions
    from strokefmt.methods.litwinowicz.coherent import CoherentOptions, CoherentPainter
    from strokefmt.render.video import read_frames

    check_pattern(output, "output")
    from strokefmt.methods.haeberli.sample import paint, stroke_geometry

    first = SampleOptions(spacing=spacing, count=count, size=size, jitter=jitter, detail=detail, shape=shape,
                          direction=direction, angle=angle, saturation=saturate, seed=seed)
    painter = CoherentPainter(lambda img: paint(img, first), lambda w, h: stroke_geometry(w, h, first),
                              CoherentOptions(jitter=jitter, shape=shape, direction=direction, angle=angle,
                                              saturation=saturate, seed=seed, flow=flow, flow_width=flow_width,
                                              crowd=crowd))
    frames = read_frames(video)
    fps = next(frames)
    line = history_line(NAME)
    writer = FrameWriter(output, text=as_text)

    with progress(NAME, enumerate(painter.paint_video(islice(frames, max_frames))), label=video) as items:
        for index, painting in items:
            painting.header.add_history(line)
            writer.write(painting, source=video, frame=index, fps=fps)
    if writer.number == 0:
        from strokefmt.format.errors import StrokeError
        raise StrokeError("io", "no frame could be decoded", video)
