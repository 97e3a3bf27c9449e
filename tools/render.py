"""strokes-render: a painting to an image, at any resolution."""

import click

from strokefmt.cli import Number, colour_callback, input_argument, progress_bar, read_whole, tool
from strokefmt.cli.render import farm_from, farm_options, frame_options, fusion_options
from strokefmt.cli.shared_options import rectangle_callback, size_callback
from strokefmt.format.limits import MAX_RENDER_PIXELS
from strokefmt.render.backends import NAMES as BACKEND_NAMES

NAME = "strokes-render"


@tool(NAME, examples="""
strokes-render painting.strokes -o painting.png
strokes-render painting.strokes -o print.tif --width 8000 --depth 16
strokes-render painting.strokes -o print.tif --paper A2 --dpi 300   # 4961 x 7016, turned to fit
strokes-render painting.strokes -o cells.png --brush cone        # the same painting as Dirichlet domains
strokes-render painting.strokes -o painting.html     # a web page: the painting and a viewer (?width=W)
strokes-render painting.strokes -o painting.svg                # vector shapes, for Inkscape
strokes-render painting.strokes -o layers.psd                  # a layer a value of the layer column (.ora too)
strokes-render painting.strokes -o print.png --scale 8 --medium oil   # oil paint: bristles, impasto
strokes-render painting.strokes -o print.png --scale 8 --medium watercolor   # washes on paper (ink, pastel too)
img2strokes photo.jpg | strokes-render -o - > painting.png
strokes-render huge.strokes -o tile.png --width 40000 --region 0,0,100,100   # a tile (canvas units)
strokes-render 'frame-%04d.strokes' -o anim.mp4 --fps 25      # a sequence to H.264 (.webm: VP9, .gif)
strokes-render 'frame-%04d.strokes' -o 'png/frame-%04d.png'  # a sequence to images
strokes-render painting.strokes -o making-of.mp4 --laid-down 6 --hold 2 --fit 1280x720   # the painting being made
strokes-render painting.strokes -o 'step-%03d.png' --laid-down 4 --fps 5 --lay-by layers   # 20 stages
strokes-render 'frame-%04d.strokes' -o anim.mp4 --width 3840 --workers 2     # on a local Dask cluster
strokes-render print.strokes -o print.tif --width 30000 --scheduler tcp://farm:8786   # bands on a cluster
""")
@input_argument
@click.option("-o", "--output", metavar="IMAGE", required=True,
              help="Image to write; the format follows the extension (.png .tif .exr .jpg .svg, .ora .psd: a layer a "
                   "value of the layer column, .html: a page that draws it, any zoom); '-' is PNG on stdout.")
@click.option("--width", type=click.IntRange(min=1), default=None, help="Output width in pixels (height follows).")
@click.option("--height", type=click.IntRange(min=1), default=None, help="Output height in pixels (width follows).")
@click.option("--scale", type=Number(min=0, max=1e6, min_open=True), default=None,
              help="Pixels per canvas pixel (px canvases) or per dot at --dpi.")
@click.option("--fit", callback=size_callback, default=None, metavar="WxH",
              help="As large as fits in W x H pixels, the box turned to the canvas's orientation.")
@click.option("--paper", default=None, metavar="SIZE",
              help="As large as fits on this sheet at --dpi: A0-A5, letter, legal, tabloid (a print).")
@click.option("--dpi", type=Number(min=1, max=100_000), default=150.0, show_default=True,
              help="Resolution for canvases in mm, cm, in, pt, and of --paper; recorded in the image file.")
@click.option("--brush", default=None, metavar="NAME", help="Draw every stroke with this brush.")
@click.option("--background", callback=colour_callback, default=None, metavar="COLOUR",
              help="Background wash (CSS name, #rrggbb[aa], or 0..1 numbers) [default: the painting's].")
@click.option("--ground", "ground_path", default=None, metavar="IMAGE",
              help="An image under the strokes (over the background wash), stretched over the canvas.")
@fusion_options
@click.option("--blend", type=click.Choice(["linear", "srgb"]), default=None,
              help="Blend in linear light, or on sRGB values as paint programs do [default: the painting's meta "
                   "blend (strokes-relax and strokes-import record srgb), else linear].")
@click.option("--backend", type=click.Choice(BACKEND_NAMES), default="auto",
              show_default=True, help="Rasterizer of the stamp brushes: the compiled C kernels, skia, numpy.")
@click.option("--medium", default=None, metavar="NAME[,KEY=V...]",
              help="Paint the strokes are made of: oil (bristles, impasto; oil,weave=0.5,light=90,mix=pigment), "
                   "watercolor (glazes on paper; edge=, grain=, glaze=), ink, pastel; none for flat colour "
                   "[default: the painting's meta medium, else none].  SVG stays flat.  docs/MEDIA.md.")
@click.option("--brushes", "brush_folders", multiple=True, metavar="DIR",
              help="Folder of texture brushes (repeatable); the stroke file's folder is searched too.")
@click.option("--depth", type=click.Choice(["8", "16", "half", "float"]), default=None,
              help="Sample type [default: 8 for PNG, TIFF, JPEG; half for EXR].")
@click.option("--region", callback=rectangle_callback, default=None, metavar="X,Y,W,H",
              help="Render only this rectangle of the canvas (canvas units): the same pixels as that part of the "
                   "whole render (a tile, for rendering across machines).")
@click.option("--band-rows", type=click.IntRange(min=1), default=None, metavar="ROWS",
              help="Render and write this many rows at a time [default: bands of 256 rows above 16 Mpixel].")
@click.option("--debug", type=click.Choice(["class"]), default=None,
              help="Colour strokes by their class and merging level (Kasao and Miyata's Figure 6) instead.")
@frame_options
@farm_options
@click.option("--png-level", type=click.IntRange(0, 9), default=3, show_default=True,
              help="Deflate level of 8-bit PNG and TIFF output, by zlib: 3 the fastest and smallest of 1-3 on "
                   "paintings, 9 a few % smaller than 3 and about ten times slower, 0 stored.")
@click.option("--max-pixels", type=click.IntRange(min=1), default=MAX_RENDER_PIXELS, show_default=True,
              help="Refuse larger images (a canvas can ask for any size; this is what you allow).")
def main(input, output, width, height, scale, fit, paper, dpi, brush, background, ground_path, fuse_path,
         fuse_labels, fuse_k, fuse_chroma, fuse_soften, blend, backend, medium, brush_folders,
         depth, region, band_rows, debug, fps, start, workers, scheduler, retries, png_level, max_pixels, **process):
    """Render the painting in FILE (stdin by default) to an image.

    The canvas is resolution independent: --width 8000 paints the same
    picture as the default size, sharper.  Strokes are painted in order,
    layer by layer (the layer column), anti-aliased, with premultiplied
    alpha; the partition brushes (cone, legacy, curved) give every pixel of
    their layer to the nearest stroke.

    FILE may be a frame pattern ('frame-%04d.strokes': numbered without
    gaps) and the output a video (.mp4 H.264, .webm VP9, .mkv, .mov, .gif)
    or an image pattern; a video is written under a temporary name and
    renamed when complete.  --laid-down SECONDS makes a video (or an image
    pattern) of one painting being made, stroke by stroke in the painter's
    order; its last frame is the still render.  --workers N or --scheduler ADDRESS spread frames
    (or the row bands of one image) over a Dask cluster; the bytes are those
    of a local render.
    """
    import sys

    from strokefmt.render.job import RenderJob, run

    if output == "-" and sys.stdout.isatty():
        raise click.UsageError("refusing to write an image to a terminal: give -o FILE, or a pipe")

    farm = farm_from(scheduler, workers, retries)
    dpi_asked = click.get_current_context().get_parameter_source("dpi").name != "DEFAULT"
    job = RenderJob(output, width=width, height=height, scale=scale, fit=fit, paper=paper, dpi=dpi,
                    dpi_asked=dpi_asked, brush=brush, background=background, blend=blend, backend=backend,
                    brush_folders=list(brush_folders), ground=ground_path, depth=depth, region=region,
                    band_rows=band_rows, fps=fps, start=start, farm=farm, max_pixels=max_pixels, png_level=png_level,
                    medium=medium, progress=progress_bar(NAME), **process)  # --laid-down and its options
    if debug == "class":
        from strokefmt.methods.kasao.debug import classes_as_colours
        job.prepare = classes_as_colours
    if fuse_path is not None:
        from strokefmt.methods.guo.fusion import fused_writer
        job.rows_filter = fused_writer(fuse_path, fuse_labels, fuse_k, fuse_chroma, fuse_soften)
    run(job, input, read_whole)
