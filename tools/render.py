"""strokes-render: a painting to an image, at any resolution."""

import os

import click

from ._common import colour_callback, input_argument, parse_pair, read_whole, tool

NAME = "strokes-render"


def _ground(path):
    if path is None:
        return None
    from strokefmt.imaging.imageio import load_image
    return load_image(path, 1_000_000_000)


def _fused_writer(write_rows, painting, photo_path, labels_path, k, chroma, soften, options, full_w, full_h,
                  window):
    """``write_rows`` behind the YCbCr fusion with a photo (strokefmt.methods.guo.fusion)."""
    import numpy as np

    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo.fusion import Fusion
    from strokefmt.render import render
    from strokefmt.render.colour import srgb_to_linear
    from strokefmt.imaging.imageio import encode_pixels, load_image, load_labels

    photo = load_image(photo_path, 200_000_000)[..., :3]
    ph, pw = photo.shape[:2]
    if labels_path is not None:
        labels = load_labels(labels_path, 200_000_000, (ph, pw))
    else:
        from strokefmt.methods.guo.segment import mean_shift_clusters
        labels, _ = mean_shift_clusters(photo)
    blend = options["blend"]
    small = encode_pixels(render(painting, pw, ph, **options), blend, "uint8")[..., :3]
    fusion = Fusion(photo, labels, small, k, chroma, soften)
    x0, y0 = window[0], window[1]

    def write(y, rows):
        straight = encode_pixels(rows, blend, "uint8")
        alpha = straight[..., 3:4]
        fused = fusion.apply(straight[..., :3], y0 + y, x0, full_w, full_h).astype(np.float32)
        if blend == "linear":
            fused = srgb_to_linear(fused)
        write_rows(y, np.concatenate([fused * alpha, alpha], axis=-1).astype(np.float32))

    return write


def _fit(ctx, param, value):
    if value is None:
        return None
    parts = value.lower().split("x")
    try:
        w, h = (int(p) for p in parts)
    except ValueError:
        raise click.BadParameter(f"{value!r} is not WxH (e.g. 4961x7016)") from None
    if w <= 0 or h <= 0:
        raise click.BadParameter("width and height must be > 0")
    return w, h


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
strokes-render painting.strokes -o print.tif --paper A2 --dpi 300   # 4961 x 7016, turned to fit
strokes-render painting.strokes -o cells.png --brush cone        # the same painting as Dirichlet domains
strokes-render painting.strokes -o linear.exr --depth float
strokes-render painting.strokes -o painting.svg                # vector shapes, for Inkscape
img2strokes photo.jpg | strokes-render -o - > painting.png
strokes-render huge.strokes -o tile.png --width 40000 --region 0,0,512,512   # one tile of a print
strokes-render 'frame-%04d.strokes' -o anim.mp4 --fps 25      # a sequence to H.264 (.webm: VP9, .gif)
strokes-render 'frame-%04d.strokes' -o 'png/frame-%04d.png'  # a sequence to images
strokes-render 'frame-%04d.strokes' -o anim.mp4 --width 3840 --workers 2     # on a local Dask cluster
strokes-render print.strokes -o print.tif --width 40000 --scheduler tcp://farm:8786   # bands on a cluster
""")
@input_argument
@click.option("-o", "--output", metavar="IMAGE", required=True,
              help="Image to write; the format follows the extension (.png .tif .exr .jpg .svg); '-' is PNG on stdout.")
@click.option("--width", type=click.IntRange(min=1), default=None, help="Output width in pixels (height follows).")
@click.option("--height", type=click.IntRange(min=1), default=None, help="Output height in pixels (width follows).")
@click.option("--scale", type=float, default=None, help="Pixels per canvas pixel (px canvases) or per dot at --dpi.")
@click.option("--fit", callback=_fit, default=None, metavar="WxH",
              help="As large as fits in W x H pixels, the box turned to the canvas's orientation.")
@click.option("--paper", default=None, metavar="SIZE",
              help="As large as fits on this sheet at --dpi: A0-A5, letter, legal, tabloid (a print).")
@click.option("--dpi", type=click.FloatRange(min=1, max=100_000), default=150.0, show_default=True,
              help="Resolution for canvases in mm, cm, in, pt, and of --paper; recorded in the image file.")
@click.option("--brush", default=None, metavar="NAME", help="Draw every stroke with this brush.")
@click.option("--background", callback=colour_callback, default=None, metavar="COLOUR",
              help="Background wash (CSS name, #rrggbb[aa], or 0..1 numbers) [default: the painting's].")
@click.option("--ground", "ground_path", default=None, metavar="IMAGE",
              help="An image under the strokes (over the background wash), stretched over the canvas.")
@click.option("--fuse", "fuse_path", default=None, metavar="PHOTO",
              help="Fuse the painting with this photo's luminance in YCbCr (Guo et al.): brush texture, the "
                   "photo's light and colour, cluster by cluster.")
@click.option("--fuse-labels", default=None, metavar="IMAGE",
              help="The photo's clusters as a label image (any integer image) [default: mean shift of PHOTO].")
@click.option("--fuse-k", type=click.FloatRange(min=0, max=1), default=0.7, show_default=True,
              help="k of the fusion: how strongly the brushes' own light shows.")
@click.option("--fuse-chroma", type=click.FloatRange(min=0, max=1), default=0.2, show_default=True,
              help="m_cb = m_cr: the share of the brushes' own hue.")
@click.option("--fuse-soften", type=click.FloatRange(min=0), default=None, metavar="PIXELS",
              help="Melt the small steps between the photo's cluster means with a Gaussian of this many photo "
                   "pixels; 0 keeps the hard cluster means [default: 1 % of the photo's diagonal].")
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
@click.option("--fps", type=click.FloatRange(min=0, min_open=True), default=None,
              help="Frame rate of a video output [default: the first frame's meta fps (video2strokes records it), "
                   "else 25].")
@click.option("--start", type=click.IntRange(min=0), default=None,
              help="First frame number of an input pattern [default: the lowest that exists].")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Render on a local Dask cluster of this many worker processes (frames, or bands of one image).")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Render on the dask.distributed cluster whose scheduler is at ADDRESS (tcp://host:8786).")
@click.option("--retries", type=click.IntRange(min=0), default=2, show_default=True,
              help="Farm: how often a failed task is tried again before the render fails.")
@click.option("--max-pixels", type=click.IntRange(min=1), default=4_000_000_000, show_default=True,
              help="Refuse larger images.")
def main(input, output, width, height, scale, fit, paper, dpi, brush, background, ground_path, fuse_path,
         fuse_labels, fuse_k, fuse_chroma, fuse_soften, blend, backend, brush_folders,
         depth, region, band_rows, debug, fps, start, workers, scheduler, retries, max_pixels):
    """Render the painting in FILE (stdin by default) to an image.

    The canvas is resolution independent: --width 8000 paints the same
    picture as the default size, sharper.  Strokes are painted in order,
    layer by layer (the layer column), anti-aliased, with premultiplied
    alpha; the partition brushes (cone, legacy, curved) give every pixel of
    their layer to the nearest stroke.

    FILE may be a frame pattern ('frame-%04d.strokes': numbered without
    gaps) and the output a video (.mp4 H.264, .webm VP9, .mkv, .mov, .gif)
    or an image pattern; a video is written under a temporary name and
    renamed when complete.  --workers N or --scheduler ADDRESS spread frames
    (or the row bands of one image) over a Dask cluster; the bytes are those
    of a local render.
    """
    import sys

    from strokefmt.format.errors import StrokeError
    from strokefmt.render import output_size
    from strokefmt.render.compose import render_bands
    from strokefmt.imaging.imageio import ImageWriter

    from strokefmt.render.video import is_video
    from strokefmt.format.sequence import is_pattern

    if scheduler is not None and workers is not None:
        raise StrokeError("usage", "give --workers N (a local cluster) or --scheduler ADDRESS, not both")
    if paper is not None:
        from strokefmt.render.compose import paper_box
        if fit is not None:
            raise StrokeError("usage", "give --fit or --paper, not both")
        fit = paper_box(paper, dpi)
    farm = (scheduler, workers, retries) if (scheduler is not None or workers is not None) else None
    sequence = input not in (None, "-") and is_pattern(input)
    if sequence or is_video(output) or is_pattern(output):
        if region is not None:
            raise StrokeError("usage", "--region is for one image, not a sequence or video")
        from ._frames import render_frames
        return render_frames(input, output, sequence=sequence, start=start, fps=fps, farm=farm, depth=depth,
                             size=dict(width=width, height=height, scale=scale, dpi=dpi, fit=fit), debug=debug,
                             options=dict(backend=backend, brush=brush, background=background, blend=blend,
                                          brush_folders=list(brush_folders), ground=_ground(ground_path)),
                             max_pixels=max_pixels)
    painting = read_whole(input)
    if debug == "class":
        from strokefmt.methods.kasao.debug import classes_as_colours
        painting = classes_as_colours(painting)
    full_w, full_h = output_size(painting.header, width=width, height=height, scale=scale, dpi=dpi, fit=fit)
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
    ground = _ground(ground_path)
    if output.lower().endswith(".svg"):
        from strokefmt.render.svg import painting_to_svg
        from ._common import Output
        if region is not None or ground is not None or fuse_path is not None:
            raise StrokeError("usage", "--region, --ground and --fuse are for raster images, not SVG")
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
    options = dict(backend=backend, brush=brush, background=background, blend=blend, brush_folders=folders,
                   ground=ground)
    if farm is not None and fuse_path is not None:
        raise StrokeError("usage", "--fuse is not done on the farm yet: render locally")
    if farm is not None:
        from ._frames import render_bands_on_farm
        return render_bands_on_farm(painting, output, full_w, full_h, window or (0, 0, w, h), farm,
                                    band_rows=band_rows, depth=depth, options=options)
    from strokefmt.render.compose import print_resolution

    dpi_asked = paper is not None or click.get_current_context().get_parameter_source("dpi").name != "DEFAULT"
    resolution = print_resolution(painting.header, full_w, dpi, dpi_asked=dpi_asked)
    with ImageWriter(output, w, h, blend=blend, depth=depth, dpi=resolution) as writer:
        write_rows = writer.write_rows
        if fuse_path is not None:
            write_rows = _fused_writer(writer.write_rows, painting, fuse_path, fuse_labels, fuse_k, fuse_chroma,
                                       fuse_soften, options, full_w, full_h, window or (0, 0, w, h))
        render_bands(painting, full_w, full_h, write_rows, band_rows=rows, progress=progress,
                     window=window, backend=backend, brush=brush, background=background, blend=blend,
                     brush_folders=folders, ground=ground)
