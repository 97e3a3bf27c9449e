"""strokes-export: stroke files as other programs' shapes (Geometrize's JSON), as SVG, or as a Lottie animation."""

import click

from strokefmt.cli import Number, input_argument, read_whole, tool

NAME = "strokes-export"


@tool(NAME, examples="""
strokes-export painting.strokes -o shapes.json        # Geometrize's JSON shape list
strokes-export painting.strokes -o painting.svg       # SVG at the canvas's size
strokes-export painting.strokes --to lottie -o paint.json --seconds 8   # laid down stroke by stroke
strokes-export 'frame-%04d.strokes' --to lottie -o moving.json          # a sequence: its strokes moving
strokes-relax photo.png --count 100 --iterations 2000 | strokes-export -o shapes.json
strokes-relax photo.png --count 100 | strokes-export --to image-painter -o q.json   # for ip.py q.json out.mp4
""")
@input_argument
@click.option("-o", "--output", required=True, metavar="FILE",
              help="Where to write: .json (Geometrize's shape list) or .svg; '-' for stdout with --to.")
@click.option("--to", "kind", type=click.Choice(["auto", "geometrize-json", "svg", "lottie", "image-painter"]),
              default="auto", show_default=True, help="The layout [default: from the output's extension; .json is Geometrize's].")
@click.option("--seconds", type=Number(min=0, max=3600, min_open=True), default=5.0, show_default=True,
              help="lottie: how long the painting takes to lay down.")
@click.option("--fps", type=Number(min=0, max=120, min_open=True), default=25.0, show_default=True,
              help="lottie: frames a second [a sequence: its first frame's meta fps, else 25].")
@click.option("--hold", type=Number(min=0, max=3600), default=1.0, show_default=True,
              help="lottie: seconds the finished painting stays.")
def main(input, output, kind, seconds, fps, hold):
    """Write the painting FILE (stdin by default) for other programs: a Lottie animation of it laid down
    stroke by stroke in painter's order (--to lottie: lottie-web, the iOS and Android players, After Effects;
    textures drawn as their strokes' rectangles, partitions as ellipses); Geometrize's JSON (rects as rotated
    rectangles, ellipses as rotated ellipses, circles, three-cornered fill strokes as triangles, four-cornered
    ones that do not cross themselves as two triangles, path strokes as polylines; strokes of other brushes
    are left out, and counted on stderr); Image Painter's JSON (--to image-painter: stamps of rect, ellipse,
    circle and texture brushes as its strokes, for its ip.py to repaint); or SVG.
    """
    from strokefmt.format.errors import StrokeError
    from strokefmt.format.sequence import frame_files, is_pattern

    if input not in (None, "-") and is_pattern(input):
        if kind not in ("lottie", "auto"):
            raise StrokeError("usage", "a frame sequence exports to Lottie only (--to lottie)", option="to")
        from strokefmt.interop.lottie import sequence_to_lottie
        from strokefmt.ops.match import tracks
        frames = [read_whole(path) for path in frame_files(input)]
        told = click.get_current_context().get_parameter_source("fps").name != "DEFAULT"
        rate = fps if told else frames_fps(frames[0], fps)
        return _write(output, sequence_to_lottie(frames, rate, tracks(frames)))
    painting = read_whole(input)
    if kind == "auto":
        kind = "svg" if output.lower().endswith(".svg") else "geometrize-json" if output.lower().endswith(
            ".json") else None
        if kind is None:
            raise StrokeError("usage", f"cannot tell the layout from {output!r}: give --to or a .json or .svg name",
                              option="to")
    if kind == "lottie":
        from strokefmt.interop.lottie import painting_to_lottie
        data, skipped = painting_to_lottie(painting, seconds=seconds, fps=fps, hold=hold), 0
    elif kind == "svg":
        from strokefmt.render.svg import painting_to_svg
        w, h = (max(1, round(v)) for v in (painting.header.width, painting.header.height))
        data, skipped = painting_to_svg(painting, w, h), 0
    elif kind == "image-painter":
        from strokefmt.interop.image_painter import write_image_painter_json
        data, skipped = write_image_painter_json(painting)
    else:
        from strokefmt.interop.geometrize_json import write_geometrize_json
        data, skipped = write_geometrize_json(painting)
    if skipped and kind in ("geometrize-json", "image-painter"):
        program = "Geometrize" if kind == "geometrize-json" else "Image Painter"
        click.echo(f"{NAME}: {skipped} strokes of brushes {program} has no shape for were left out", err=True)
    _write(output, data)


def frames_fps(first, default: float) -> float:
    """A sequence's frame rate: its first frame's meta fps (video2strokes records it), else ``default``."""
    from strokefmt.render.job_frames import sequence_fps
    return sequence_fps(first.header, "frame 0") if "fps" in first.header.meta else default


def _write(output: str, data: bytes) -> None:
    from strokefmt.format.atomic import AtomicOutput

    if output == "-":
        click.get_binary_stream("stdout").write(data)
        return
    with AtomicOutput(output) as out:
        out.write(data)
