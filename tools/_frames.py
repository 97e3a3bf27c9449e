"""strokes-render's sequences, videos and render farm (kept apart so a single
image pays none of their imports)."""

from __future__ import annotations

import contextlib
import os
import sys

import click

from ._common import read_whole

NAME = "strokes-render"


def _farm(farm):
    from strokefmt.render.farm import Farm
    scheduler, workers, retries = farm
    return Farm(scheduler, workers, retries)


def render_frames(input, output, *, sequence, start, fps, farm, depth, size, debug, options, max_pixels):
    """Render a frame pattern (or one painting) to a video or an image pattern."""
    from strokefmt.format.errors import StrokeError
    from strokefmt.render import output_size
    from strokefmt.render.farm import render_window
    from strokefmt.imaging.imageio import ImageWriter
    from strokefmt.render.video import VideoWriter, frame_rgb8, is_video
    from strokefmt.format.sequence import frame_files, is_pattern, output_names
    from strokefmt.format.stream import encode

    files = frame_files(input, start) if sequence else [input]
    video = is_video(output)
    if not video and not is_pattern(output):
        raise StrokeError("usage", f"a frame sequence renders to a video (.mp4 .webm .mkv .mov .gif) or to an "
                                   f"image pattern with one %d, not to {output!r}")
    names = None if video else output_names(output, len(files))
    first = _read(files[0], debug)
    full_w, full_h = output_size(first.header, **size)
    if full_w * full_h > max_pixels:
        raise StrokeError("usage", f"{full_w} x {full_h} is more than the limit of {max_pixels} pixels")
    canvas = (first.header.width, first.header.height, first.header.units)
    if fps is None:
        fps = sequence_fps(first.header, files[0])

    def frames():
        for i, path in enumerate(files):
            painting = first if i == 0 else _read(path, debug)
            if (painting.header.width, painting.header.height, painting.header.units) != canvas:
                raise StrokeError("mismatch", f"canvas {painting.header.width}x{painting.header.height} differs "
                                              f"from the first frame's {canvas[0]}x{canvas[1]}", path)
            opts = dict(options)
            if path not in (None, "-"):
                opts["brush_folders"] = [*options["brush_folders"], os.path.dirname(os.path.abspath(path))]
            # the farm gets stroke bytes (no shared disk needed); a local render the painting itself
            yield (painting if farm is None else encode(painting.header, painting.strokes)), opts

    tasks = ((data, full_w, full_h, None, opts) for data, opts in frames())
    blend = options["blend"]
    farm_ = _farm(farm) if farm is not None else None
    try:
        if farm_ is None:
            results = (render_window(*task) for task in tasks)
        else:
            results = farm_.map_ordered(render_window, tasks, files)
        if video:
            with VideoWriter(output, full_w, full_h, fps) as writer:
                with _progress(results, f"{len(files)} frames, {full_w} x {full_h}") as bar:
                    for pixels in bar:
                        writer.write(frame_rgb8(pixels, blend))
        else:
            with _progress(results, f"{len(files)} frames, {full_w} x {full_h}") as bar:
                for name, pixels in zip(names, bar):
                    with ImageWriter(name, full_w, full_h, blend=blend, depth=depth) as writer:
                        writer.write_rows(0, pixels)
    finally:
        if farm_ is not None:
            farm_.close()


def sequence_fps(header, name) -> float:
    """The frame rate a sequence carries in its first frame's meta (``fps``), else 25."""
    from strokefmt.format.errors import StrokeError

    fps = header.meta.get("fps", 25.0)
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not 0 < fps <= 1000:
        raise StrokeError("value", f"meta fps {fps!r} is not a frame rate in (0, 1000]: give --fps", name)
    return float(fps)


def _progress(items, label):
    """A progress bar on a terminal; either way a context manager yielding the items."""
    if not sys.stderr.isatty():
        return contextlib.nullcontext(items)
    return click.progressbar(items, label=f"{NAME}: {label}", file=sys.stderr)


def _read(path, debug):
    painting = read_whole(path)
    if debug == "class":
        from strokefmt.methods.kasao.debug import classes_as_colours
        painting = classes_as_colours(painting)
    return painting


def render_bands_on_farm(painting, output, full_w, full_h, window, farm, *, band_rows, depth, options):
    """One image in row bands on a Dask cluster, written in order as they come back."""
    from strokefmt.render.farm import render_window
    from strokefmt.imaging.imageio import ImageWriter
    from strokefmt.format.stream import encode

    x0, y0, w, h = window
    with _farm(farm) as f:
        rows = band_rows or max(64, -(-h // (4 * f.workers)))
        data = f.client.scatter(encode(painting.header, painting.strokes), broadcast=True)
        bands = [(data, full_w, full_h, (x0, y0 + y, w, min(rows, h - y)), options) for y in range(0, h, rows)]
        names = [f"{output} rows {y0 + y}..{y0 + y + min(rows, h - y) - 1}" for y in range(0, h, rows)]
        with ImageWriter(output, w, h, blend=options["blend"], depth=depth) as writer:
            with _progress(f.map_ordered(render_window, bands, names), f"{w} x {h} in {len(bands)} bands") as bar:
                y = 0
                for pixels in bar:
                    writer.write_rows(y, pixels)
                    y += pixels.shape[0]
