"""A render as a whole process: what strokes-render does, from a stroke file to an image file.

The tool parses its options into a :class:`RenderJob` and calls :func:`run`;
everything after that is here: the output size (and a print's resolution),
the region of a tile, the band policy, SVG, the farm, and sequences and
videos (strokefmt.render.job_frames).  What a painting method adds to a
render (Kasao's class colours, Guo's fusion with a photo) comes in as the
job's ``prepare`` and ``rows_filter``, so this layer imports no method.
"""

from __future__ import annotations

import contextlib
import sys
from dataclasses import dataclass, field
from typing import Callable

from strokefmt.format.errors import StrokeError
from strokefmt.format.limits import MAX_RENDER_PIXELS
from strokefmt.render.job_frames import render_bands_on_farm, render_frames
from strokefmt.render.job_inputs import load_ground, read_for, stream_folder

#: Renders above this many pixels are drawn and written in bands of at most BAND_PIXELS pixels (16 bytes each
#: while drawn): memory is bounded by the band's area, so a canvas very wide and low is cut as finely as a tall one.
BAND_THRESHOLD = 16_000_000
BAND_PIXELS = 4_000_000
#: The default limit of a render's pixels (strokes-render --max-pixels; README and spec/FORMAT.md section 12).


def band_rows(w: int, h: int, asked: int | None = None) -> int:
    """Rows drawn and written at once: what was asked, the whole image up to BAND_THRESHOLD pixels, else as many
    rows as BAND_PIXELS holds (at least one)."""
    if asked:
        return asked
    if w * h <= BAND_THRESHOLD:
        return h
    return max(1, min(h, BAND_PIXELS // w))


@dataclass
class RenderJob:
    """What to render and how; see ``strokes-render --help`` for each field.

    ``progress(items, label)`` wraps an iterable in a progress display and
    returns a context manager yielding the items (the tool's is a bar on a
    terminal); the default shows nothing.  ``prepare(painting)`` changes
    each painting read before it is drawn; ``rows_filter(write_rows,
    painting, options, full_w, full_h, window)`` returns the function that
    takes the rendered bands instead of the image writer's own.
    """

    output: str
    width: int | None = None
    height: int | None = None
    scale: float | None = None
    fit: tuple | None = None
    paper: str | None = None
    dpi: float = 150.0
    dpi_asked: bool = False
    brush: str | None = None
    background: tuple | None = None
    blend: str | None = None  # None: the painting's (strokefmt.render.colour.painting_blend)
    backend: str = "auto"
    brush_folders: list = field(default_factory=list)
    ground: str | None = None
    prepare: Callable | None = None
    rows_filter: Callable | None = None
    depth: str | None = None
    region: tuple | None = None
    band_rows: int | None = None
    fps: float | None = None
    start: int | None = None
    farm: tuple | None = None
    max_pixels: int = MAX_RENDER_PIXELS
    png_level: int = 3
    medium: str | None = None  # --medium's text; None: the painting's meta medium
    painting_medium: object = None  # the medium read from the first painting's meta (read_for)
    progress: Callable = lambda items, label: contextlib.nullcontext(items)
    laid_down: float | None = None  # seconds: a process video of the painting (strokefmt.render.job_process)
    hold: float = 0.0  # seconds the finished painting is held after it is laid down
    lay_by: str = "area"  # strokefmt.render.process.LAY_BY
    ease: str = "linear"  # strokefmt.render.process.EASES

    def size(self) -> dict:
        """The output-size arguments of strokefmt.render.output_size (--paper made a box)."""
        fit = self.fit
        if self.paper is not None:
            from strokefmt.render.sizing import paper_box
            if fit is not None:
                raise StrokeError("usage", "give a box to fit or a paper size, not both")
            fit = paper_box(self.paper, self.dpi)
        return dict(width=self.width, height=self.height, scale=self.scale, dpi=self.dpi, fit=fit)

    def options(self, folders, ground):
        """The RenderOptions of every renderer call."""
        from strokefmt.render.options import RenderOptions
        return RenderOptions(backend=self.backend, brush=self.brush, background=self.background, blend=self.blend,
                             brush_folders=tuple(folders), ground=ground, medium=self.chosen_medium())

    def chosen_medium(self):
        """The medium asked for: --medium, else the painting's meta medium, else none."""
        from strokefmt.render.medium import parse_option
        if self.medium is not None:
            return parse_option(self.medium)
        return self.painting_medium


def run(job: RenderJob, input: str, read: Callable) -> None:
    """Render the stroke file ``input`` (a path, ``-``, or a frame pattern) as ``job`` says.

    ``read(path)`` reads a whole painting (the tool's reader, which refuses
    a terminal on stdin).
    """
    from strokefmt.format.sequence import is_pattern
    from strokefmt.render.video import is_video

    if job.laid_down is not None:
        from strokefmt.render.job_process import render_process
        return render_process(job, input, read)
    sequence = input not in (None, "-") and is_pattern(input)
    if sequence or is_video(job.output) or is_pattern(job.output):
        if job.region is not None:
            raise StrokeError("usage", "a region is for one image, not a sequence or video")
        return render_frames(job, input, sequence, read)
    painting = read_for(job, input, read)
    render_image(job, painting, [*job.brush_folders, *stream_folder(input)])


def pixel_window(header, full_w: int, full_h: int, region):
    """The pixels ``(x0, y0, w, h)`` of the whole render that a canvas ``region`` (x, y, w, h) covers, rounded to
    whole pixels, so tiles rendered apart give the pixels of the whole; None for no region."""
    if region is None:
        return None
    x, y, rw, rh = region
    per_x, per_y = full_w / header.width, full_h / header.height
    px0, py0 = int(round(x * per_x)), int(round(y * per_y))
    px1, py1 = int(round((x + rw) * per_x)), int(round((y + rh) * per_y))
    px0, py0, px1, py1 = max(px0, 0), max(py0, 0), min(px1, full_w), min(py1, full_h)
    if px1 <= px0 or py1 <= py0:
        raise StrokeError("usage", f"region {x},{y},{rw},{rh} lies outside the canvas "
                                   f"({header.width} x {header.height})")
    return (px0, py0, px1 - px0, py1 - py0)


def render_image(job: RenderJob, painting, folders) -> None:
    """One painting to one image file (PNG, TIFF, EXR, JPEG or SVG), or to its bands on the farm."""
    from strokefmt.render.compose import render_bands
    from strokefmt.render.sizing import check_pixels, output_size, print_resolution

    full_w, full_h = output_size(painting.header, **job.size())
    window = pixel_window(painting.header, full_w, full_h, job.region)
    w, h = (full_w, full_h) if window is None else window[2:]
    check_pixels(w, h, job.max_pixels)
    ground = load_ground(job.ground)
    if job.output.lower().endswith(".svg"):
        return write_svg(job, painting, w, h, folders, ground)
    if job.output.lower().endswith(".html"):
        return write_html(job, painting, w, folders)
    from strokefmt.render.layered import is_layered
    if is_layered(job.output):
        return write_layered(job, painting, w, h, folders)
    options = job.options(folders, ground)
    if job.farm is not None:
        if job.rows_filter is not None:
            raise StrokeError("usage", "fusion with a photo is not done on the farm yet: render locally")
        return render_bands_on_farm(job, painting, full_w, full_h, window or (0, 0, w, h), options)
    from strokefmt.imaging.imageio import ImageWriter

    rows = band_rows(w, h, job.band_rows)
    resolution = print_resolution(painting.header, full_w, job.dpi, dpi_asked=job.dpi_asked or job.paper is not None)
    with ImageWriter(job.output, w, h, blend=job.blend, depth=job.depth, dpi=resolution,
                     png_level=job.png_level) as writer:
        write_rows = writer.write_rows
        if job.rows_filter is not None:
            write_rows = job.rows_filter(write_rows, painting, options, full_w, full_h, window or (0, 0, w, h))
            rendered = getattr(write_rows, "rendered", None)  # a filter that had to render the whole image
            if rendered is not None and rows >= h:
                write_rows(0, rendered)  # (one band: the same pixels render_bands would draw)
                return

        def progress(bands):
            with job.progress(bands, f"{w} x {h}") as bar:
                yield from bar
        render_bands(painting, full_w, full_h, write_rows, options, band_rows=rows,
                     progress=progress if h > rows else None, window=window,
                     reuse=job.rows_filter is None)  # (the writers keep no band: they encode it)


def write_svg(job: RenderJob, painting, w: int, h: int, folders, ground) -> None:
    """The painting as SVG, written atomically (``-``: stdout)."""
    from strokefmt.render.svg import painting_to_svg

    if job.region is not None or ground is not None or job.rows_filter is not None:
        raise StrokeError("usage", "a region, a ground image and fusion are for raster images, not SVG")
    write_bytes(job.output, painting_to_svg(painting, w, h, brush=job.brush, background=job.background,
                                            brush_folders=folders))


def write_bytes(output: str, data: bytes) -> None:
    """A whole file's bytes to ``output`` atomically (``-``: stdout)."""
    from strokefmt.format.atomic import AtomicOutput

    if output == "-":
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return
    with AtomicOutput(output) as out:
        out.write(data)


def write_html(job: RenderJob, painting, w: int, folders) -> None:
    """The painting as one web page holding it and the JavaScript viewer (strokefmt.render.html), atomically."""
    import os

    from strokefmt.format.stream import encode
    from strokefmt.render.colour import painting_blend
    from strokefmt.render.html import brush_images, painting_page

    if job.region is not None or job.ground is not None or job.rows_filter is not None or job.medium not in (None, "none"):
        raise StrokeError("usage", "a region, a ground image, fusion and a medium are for raster images; the web page "
                                   "draws the painting flat")
    if job.brush is not None or job.background is not None:
        raise StrokeError("usage", "the web page draws the painting's own brushes and background: leave out --brush "
                                   "and --background")
    # the page blends as the painting asks (its meta) unless told otherwise: only another blend goes in the page
    other = job.blend if job.blend != painting_blend(painting.header) else None
    page = painting_page(encode(painting.header, painting.strokes), os.path.basename(job.output), w,
                         brush_images(painting.header, folders), other)
    write_bytes(job.output, page)


def write_layered(job: RenderJob, painting, w: int, h: int, folders) -> None:
    """The painting as an OpenRaster or PSD file, a layer a value of its layer column, written atomically."""
    from strokefmt.format.atomic import AtomicOutput
    from strokefmt.render.layered import layered_bytes

    if job.region is not None or job.ground is not None or job.rows_filter is not None or job.farm is not None:
        raise StrokeError("usage", "a region, a ground image, fusion and the farm are for flat images, not layered "
                                   "files (.ora, .psd)")
    if job.output == "-":
        raise StrokeError("usage", "a layered file (.ora, .psd) is written to a file, not stdout")
    if job.medium not in (None, "none"):
        raise StrokeError("usage", "a medium lights all the layers together and is not drawn into layered files: "
                                   "render it to a flat image, or leave out --medium")
    data = layered_bytes(job.output, painting, w, h, job.options(folders, None))
    with AtomicOutput(job.output) as out:
        out.write(data)
