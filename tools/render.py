"""strokes-render: a painting to an image, at any resolution."""

import os

import click

from ._common import colour_callback, input_argument, parse_pair, read_whole, tool

NAME = "strokes-render"




def _region(ctx, param, value):
    if value is None:
        return None
    x, y, w, h = parse_pair(value, "--region", count=4)
    if w <= 0 or h <= 0:
        raise click.BadParameter("width and height must be > 0", param_hint="--region")
    return (x, y, w, h)


@tool(NAME, examples="""
strokes-render painting.strokes -o painting.png
strokes-render painting.strokes -o print.tif --width 8000 --depth 16
strokes-render painting.strokes -o cells.png --brush cone        # the same painting as Dirichlet domains
strokes-render painting.strokes -o linear.exr --depth float
strokes-render painting.strokes -o painting.svg                # vector shapes, for Inkscape
img2strokes photo.jpg | strokes-render -o - > painting.png
strokes-render huge.strokes -o tile.png --width 40000 --region 0,0,512,512   # one tile of a print
""")
@input_argument
@click.option("-o", "--output", metavar="IMAGE", required=True,
              help="Image to write; the format follows the extension (.png .tif .exr .jpg .svg); '-' is PNG on stdout.")
@click.option("--width", type=click.IntRange(min=1), default=None, help="Output width in pixels (height follows).")
@click.option("--height", type=click.IntRange(min=1), default=None, help="Output height in pixels (width follows).")
@click.option("--scale", type=float, default=None, help="Pixels per canvas pixel (px canvases) or per dot at --dpi.")
@click.option("--dpi", type=float, default=150.0, show_default=True, help="Resolution for canvases in mm, cm, in, pt.")
@click.option("--brush", default=None, metavar="NAME", help="Draw every stroke with this brush.")
@click.option("--background", callback=colour_callback, default=None, metavar="R,G,B[,A]",
              help="Background wash, sRGB 0..1 [default: the painting's].")
@click.option("--ground", "ground_path", default=None, metavar="IMAGE",
              help="An image under the strokes (over the background wash), stretched over the canvas.")
@click.option("--blend", type=click.Choice(["linear", "srgb"]), default="linear", show_default=True,
              help="Blend in linear light, or on sRGB values as paint programs do.")
@click.option("--backend", type=click.Choice(["auto", "compiled", "skia", "numpy"]), default="auto",
              show_default=True, help="Rasterizer of the stamp brushes: a compiled (numba) kernel, skia, numpy.")
@click.option("--brushes", "brush_folders", multiple=True, metavar="DIR",
              help="Folder of texture brushes (repeatable); the stroke file's folder is searched too.")
@click.option("--depth", type=click.Choice(["8", "16", "half", "float"]), default=None,
              help="Sample type [default: 8 for PNG, TIFF, JPEG; half for EXR].")
@click.option("--region", callback=_region, default=None, metavar="X,Y,W,H",
              help="Render only this rectangle of the canvas (canvas units): the same pixels as that part of the "
                   "whole render (a tile, for rendering across machines).")
@click.option("--band-rows", type=click.IntRange(min=1), default=None, metavar="ROWS",
              help="Render and write this many rows at a time [default: bands of 256 rows above 16 Mpixel].")
@click.option("--debug", type=click.Choice(["class"]), default=None,
              help="Colour strokes by their class and merging level (Kasao and Miyata's Figure 6) instead.")
@click.option("--max-pixels", type=click.IntRange(min=1), default=4_000_000_000, show_default=True,
              help="Refuse larger images.")
def main(input, output, width, height, scale, dpi, brush, background, ground_path, blend, backend, brush_folders,
         depth, region, band_rows, debug, max_pixels):
    """Render the painting in FILE (stdin by default) to an image.

    The canvas is resolution independent: --width 8000 paints the same
    picture as the default size, sharper.  Strokes are painted in order,
    layer by layer (the layer column), anti-aliased, with premultiplied
    alpha; the partition brushes (cone, legacy, curved) give every pixel of
    their layer to the nearest stroke.
    """
    import sys

    from strokefmt.errors import StrokeError
    from strokefmt.render import output_size
    from strokefmt.render.compose import render_bands
    from strokefmt.render.imageio import ImageWriter

    painting = read_whole(input)
    if debug == "class":
        from strokefmt.analysis.debug import classes_as_colours
        painting = classes_as_colours(painting)
    full_w, full_h = output_size(painting.header, width=width, height=height, scale=scale, dpi=dpi)
    window = None
    w, h = full_w, full_h
    if region is not None:
        # the pixels of the whole render that the region covers (rounded to whole pixels)
        x, y, rw, rh = region
        per_x, per_y = full_w / painting.header.width, full_h / painting.header.height
        px0, py0 = int(round(x * per_x)), int(round(y * per_y))
        px1, py1 = int(round((x + rw) * per_x)), int(round((y + rh) * per_y))
        px0, py0, px1, py1 = max(px0, 0), max(py0, 0), min(px1, full_w), min(py1, full_h)
        if px1 <= px0 or py1 <= py0:
            raise StrokeError("usage", f"region {x},{y},{rw},{rh} lies outside the canvas "
                                       f"({painting.header.width} x {painting.header.height})")
        window = (px0, py0, px1 - px0, py1 - py0)
        w, h = window[2], window[3]
    if w * h > max_pixels:
        raise StrokeError("usage", f"{w} x {h} is {w * h} pixels, more than the limit of {max_pixels}; "
                                   "raise it with --max-pixels")
    folders = list(brush_folders)
    if input not in (None, "-"):
        folders.append(os.path.dirname(os.path.abspath(input)))
    ground = None
    if ground_path is not None:
        from strokefmt.render.imageio import load_image
        ground = load_image(ground_path, 1_000_000_000)
    if output.lower().endswith(".svg"):
        from strokefmt.render.svg import painting_to_svg
        from ._common import Output
        if region is not None or ground is not None:
            raise StrokeError("usage", "--region and --ground are for raster images, not SVG")
        data = painting_to_svg(painting, w, h, brush=brush, background=background, brush_folders=folders)
        with Output(output, binary=False) as f:
            f.write(data)
        return
    rows = band_rows or (h if w * h <= 16_000_000 else 256)
    progress = None
    if sys.stderr.isatty() and h > rows:
        def progress(bands):
            with click.progressbar(bands, label=f"{NAME}: {w} x {h}", file=sys.stderr) as bar:
                yield from bar
    with ImageWriter(output, w, h, blend=blend, depth=depth) as writer:
        render_bands(painting, full_w, full_h, writer.write_rows, band_rows=rows, progress=progress,
                     window=window, backend=backend, brush=brush, background=background, blend=blend,
                     brush_folders=folders, ground=ground)
