"""strokes-recolor: set colour, size or direction of strokes from an image."""

import click

from strokefmt.cli import (
    Number,
    colour_callback,
    input_argument,
    open_reader,
    output_option,
    parse_pair,
    stream_through,
    text_option,
    tool,
)
from strokefmt.format.limits import MAX_IMAGE_PIXELS

NAME = "strokes-recolor"


@tool(NAME, examples="""
strokes-recolor frame.png grid.strokes > painted.strokes          # colours from the frame
strokes-grid --canvas 640x480 --spacing 6 | strokes-noise --position 2 | strokes-recolor frame.png
strokes-recolor --no-color --direction gradient photo.png painting.strokes
strokes-recolor --no-color --size luminance --size-range 2,12 mask.png painting.strokes
strokes-recolor --no-color --direction normal normals.png painting.strokes   # ray-painting
""")
@click.argument("image", metavar="IMAGE")
@input_argument
@click.option("--color/--no-color", "--colour/--no-colour", "colour", default=True, show_default=True,
              help="Set r, g, b from the image.")
@click.option("--alpha", is_flag=True, help="Set a from the image's alpha.")
@click.option("--size", "size_channel", type=click.Choice(["r", "g", "b", "a", "luminance"]), default=None,
              help="Set size from this channel of the image.")
@click.option("--size-range", default="2,8", show_default=True, metavar="MIN,MAX",
              help="Sizes (canvas units) for channel values 0 and 1.")
@click.option("--direction", type=click.Choice(["gradient", "hue", "normal"]), default=None,
              help="Set direction along the image's edges, from its hue, or from it as a normal map.")
@click.option("--blur", type=Number(min=0, max=10_000), default=2.0, show_default=True,
              help="Blur (image pixels) before the gradient.")
@click.option("--background", "background", default="keep", show_default=True, metavar="keep|image|COLOUR",
              callback=lambda ctx, param, value: value if value in ("keep", "image") else
              colour_callback(ctx, param, value),
              help="The background wash: the painting's, the image's mean colour (no white between the strokes "
                   "of a grid), or a colour.")
@output_option
@text_option
def main(image, input, colour, alpha, size_channel, size_range, direction, blur, background, output, as_text):
    """Set the colour (and, if asked, size, direction, alpha) of every stroke
    in FILE (stdin by default) from IMAGE, sampled under the stroke's centre.

    IMAGE is stretched over the canvas.  Streams in constant memory.  With a
    grid of strokes this is rotoscoping (Haeberli): the same strokes,
    recoloured by every frame of a film.
    """
    from strokefmt.imaging.imageio import load_image
    from strokefmt.methods.haeberli.recolor import Recolorer

    lo, hi = parse_pair(size_range, "--size-range")
    reader = open_reader(input)
    pixels = load_image(image, MAX_IMAGE_PIXELS)
    recolor = Recolorer(reader.header, pixels, colour=colour, size_channel=size_channel, size_range=(lo, hi),
                        direction=direction, alpha=alpha, blur=blur)
    header = reader.header
    if background != "keep":
        from strokefmt.methods.haeberli.recolor import background_from
        header = header.copy()
        header.background = background_from(header, pixels, background)
    stream_through(NAME, reader, header, recolor, output, as_text)
