"""strokes-render: a painting to an image, at any resolution."""

import os

import click

from ._common import input_argument, parse_pair, read_whole, tool

NAME = "strokes-render"


def _colour(ctx, param, value):
    if value is None:
        return None
    parts = value.split(",")
    if len(parts) == 3:
        parts.append("1")
    return tuple(parse_pair(",".join(parts), "--background", count=4))


@tool(NAME, examples="""
strokes-render painting.strokes -o painting.png
strokes-render painting.strokes -o print.tif --width 8000 --depth 16
strokes-render painting.strokes -o cells.png --brush cone        # the same painting as Dirichlet domains
strokes-render painting.strokes -o linear.exr --depth float
img2strokes photo.jpg | strokes-render -o - > painting.png
""")
@input_argument
@click.option("-o", "--output", metavar="IMAGE", required=True,
              help="Image to write; the format follows the extension (.png .tif .exr .jpg); '-' is PNG on stdout.")
@click.option("--width", type=click.IntRange(min=1), default=None, help="Output width in pixels (height follows).")
@click.option("--height", type=click.IntRange(min=1), default=None, help="Output height in pixels (width follows).")
@click.option("--scale", type=float, default=None, help="Pixels per canvas pixel (px canvases) or per dot at --dpi.")
@click.option("--dpi", type=float, default=150.0, show_default=True, help="Resolution for canvases in mm, cm, in, pt.")
@click.option("--brush", default=None, metavar="NAME", help="Draw every stroke with this brush.")
@click.option("--background", callback=_colour, default=None, metavar="R,G,B[,A]",
              help="Background wash, sRGB 0..1 [default: the painting's].")
@click.option("--blend", type=click.Choice(["linear", "srgb"]), default="linear", show_default=True,
              help="Blend in linear light, or on sRGB values as paint programs do.")
@click.option("--backend", type=click.Choice(["auto", "skia", "numpy"]), default="auto", show_default=True,
              help="Rasterizer of the stamp brushes.")
@click.option("--brushes", "brush_folders", multiple=True, metavar="DIR",
              help="Folder of texture brushes (repeatable); the stroke file's folder is searched too.")
@click.option("--depth", type=click.Choice(["8", "16", "half", "float"]), default=None,
              help="Sample type [default: 8 for PNG, TIFF, JPEG; half for EXR].")
@click.option("--max-pixels", type=click.IntRange(min=1), default=100_000_000, show_default=True,
              help="Refuse larger images (16 bytes a pixel while rendering).")
def main(input, output, width, height, scale, dpi, brush, background, blend, backend, brush_folders, depth,
         max_pixels):
    """Render the painting in FILE (stdin by default) to an image.

    The canvas is resolution independent: --width 8000 paints the same
    picture as the default size, sharper.  Strokes are painted in order,
    layer by layer (the layer column), anti-aliased, with premultiplied
    alpha; the partition brushes (cone, legacy, curved) give every pixel of
    their layer to the nearest stroke.
    """
    from strokefmt.render import output_size, render
    from strokefmt.render.imageio import write_image

    painting = read_whole(input)
    w, h = output_size(painting.header, width=width, height=height, scale=scale, dpi=dpi)
    folders = list(brush_folders)
    if input not in (None, "-"):
        folders.append(os.path.dirname(os.path.abspath(input)))
    image = render(painting, w, h, backend=backend, brush=brush, background=background, blend=blend,
                   brush_folders=folders, max_pixels=max_pixels)
    write_image(output, image, blend=blend, depth=depth)
