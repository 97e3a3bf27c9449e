"""video2strokes: paint a video into one stroke file per frame, coherently."""

import click

from ._common import FINITE, Number, Output, history_line, seed_option, shape_option, text_option, tool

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
    import sys

    from strokefmt.format.sequence import check_pattern
    from strokefmt.format.stream import StrokeWriter
    from strokefmt.methods.haeberli.sample import SampleOptions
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
    names = set()

    def painted():
        for index, rgb in enumerate(frames):
            if max_frames is not None and index >= max_frames:
                return
            yield index, rgb

    items = painted()
    bar = click.progressbar(items, label=f"{NAME}: {video}", file=sys.stderr) if sys.stderr.isatty() else None
    for index, rgb in (bar if bar is not None else items):
        painting = painter.paint(rgb.astype("float32") / 255)
        painting.header.meta.update(source=video, frame=index, fps=fps)
        painting.header.add_history(line)
        path = output % index
        if path in names:
            raise click.BadParameter(f"{output!r} gives the same name to several frames", param_hint="-o")
        names.add(path)
        with Output(path, binary=not as_text) as f:
            with StrokeWriter(f, painting.header, text=as_text) as writer:
                writer.write(painting.strokes)
    if bar is not None:
        bar.render_finish()
    if not names:
        from strokefmt.format.errors import StrokeError
        raise StrokeError("io", "no frame could be decoded", video)
