"""strokes-render's sequences, videos and render farm: frame patterns to a video or to image patterns, and the
row bands of one image on a Dask cluster (kept apart so a single image pays none of their imports)."""

from __future__ import annotations

from strokefmt.format.errors import StrokeError

#: Frame rate of a video when neither the user nor the sequence says.
DEFAULT_FPS = 25.0
#: Most frames drawn at once (each holds its canvas: four 4K frames are half a gigabyte).
MAX_FRAMES_AT_ONCE = 4


def farm_of(farm):
    from strokefmt.render.farm import Farm
    scheduler, workers, retries = farm
    return Farm(scheduler, workers, retries)


def sequence_fps(header, name) -> float:
    """The frame rate a sequence carries in its first frame's meta (``fps``), else 25."""
    fps = header.meta.get("fps", DEFAULT_FPS)
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not 0 < fps <= 1000:
        raise StrokeError("value", f"meta fps {fps!r} is not a frame rate in (0, 1000]: give one", name)
    return float(fps)


def render_frames(job, input: str, sequence: bool, read) -> None:
    """Render a frame pattern (or one painting) to a video or an image pattern."""
    from strokefmt.format.sequence import frame_files, is_pattern, output_names
    from strokefmt.render.job_inputs import load_ground, read_for
    from strokefmt.render.sizing import check_pixels, output_size
    from strokefmt.render.video import is_video

    files = frame_files(input, job.start) if sequence else [input]
    video = is_video(job.output)
    if not video and not is_pattern(job.output):
        raise StrokeError("usage", f"a frame sequence renders to a video (.mp4 .webm .mkv .mov .gif) or to an "
                                   f"image pattern with one %d, not to {job.output!r}")
    names = None if video else output_names(job.output, len(files))
    first = read_for(job, files[0], read)
    full_w, full_h = output_size(first.header, **job.size())
    check_pixels(full_w, full_h, job.max_pixels)
    fps = job.fps if job.fps is not None else sequence_fps(first.header, files[0])
    ground = load_ground(job.ground)
    frames = _frames(job, files, first, read, ground)
    results = _rendered(job, frames, files, full_w, full_h)
    label = f"{len(files)} frames, {full_w} x {full_h}"
    if video:
        write_video(job, results, full_w, full_h, fps, label)
    else:
        write_images(job, results, names, full_w, full_h, label)


def _frames(job, files, first, read, ground):
    """``(painting or its bytes, options)`` of each frame: bytes for the farm (no shared disk needed)."""
    from strokefmt.format.stream import encode
    from strokefmt.render.job_inputs import read_for, stream_folder

    canvas = (first.header.width, first.header.height, first.header.units)
    for i, path in enumerate(files):
        painting = first if i == 0 else read_for(job, path, read)
        if (painting.header.width, painting.header.height, painting.header.units) != canvas:
            raise StrokeError("mismatch", f"canvas {painting.header.width}x{painting.header.height} differs "
                                          f"from the first frame's {canvas[0]}x{canvas[1]}", path)
        options = job.options([*job.brush_folders, *stream_folder(path)], ground)
        yield (painting if job.farm is None else encode(painting.header, painting.strokes)), options


def _rendered(job, frames, files, full_w, full_h):
    """The frames' pixels, in order: rendered here, or on the farm."""
    from strokefmt.render.farm import render_window

    if job.farm is None:
        yield from _rendered_here(frames, full_w, full_h)
        return
    tasks = ((data, full_w, full_h, None, options) for data, options in frames)
    farm = farm_of(job.farm)
    try:
        yield from farm.map_ordered(render_window, tasks, files)
    finally:
        farm.close()


def _rendered_here(frames, full_w, full_h):
    """Frames drawn side by side, each on its share of the cores, and yielded in order: a frame's Python
    and the ends of its bands leave cores idle that the next frame's drawing takes up.  A frame like the one
    before it is not drawn again."""
    from collections import deque
    from concurrent.futures import ThreadPoolExecutor

    from strokefmt.kernels import thread_share, threads
    from strokefmt.render.farm import render_window

    side_by_side = max(1, min(threads(), MAX_FRAMES_AT_ONCE))
    share = max(1, threads() // side_by_side)

    def draw(data, options):
        with thread_share(share):
            return render_window(data, full_w, full_h, None, options)

    with ThreadPoolExecutor(side_by_side, thread_name_prefix="frame") as pool:
        drawing, previous = deque(), None
        for data, options in frames:
            if previous is not None and _unchanged(previous[0], data, previous[1], options):
                drawing.append(previous[2])
            else:
                previous = (data, options, pool.submit(draw, data, options))
                drawing.append(previous[2])
            if len(drawing) > side_by_side:
                yield drawing.popleft().result()
        while drawing:
            yield drawing.popleft().result()


def _unchanged(a, b, options_a, options_b) -> bool:
    """Whether two frames' paintings and render options are the same (the second renders as the first)."""
    if a.header != b.header or a.strokes.dtype != b.strokes.dtype or a.strokes.tobytes() != b.strokes.tobytes():
        return False
    return options_a.same_as(options_b)


def write_video(job, results, full_w, full_h, fps, label, rgb8=False):
    """Encode each frame (to 8 bits, then H.264) on a thread of its own while the next is drawn: the kernels
    and the encoder let go of the GIL.  ``rgb8``: the frames come as 8-bit sRGB already."""
    from concurrent.futures import ThreadPoolExecutor

    from strokefmt.render.video import VideoWriter, frame_rgb8

    def encode(pixels):
        writer.write(pixels if rgb8 else frame_rgb8(pixels, job.blend))

    with VideoWriter(job.output, full_w, full_h, fps) as writer, ThreadPoolExecutor(1) as encoder:
        pending = None
        with job.progress(results, label) as bar:
            for pixels in bar:
                if pending is not None:
                    pending.result()  # in order, one frame ahead at most; an encoder error surfaces here
                pending = encoder.submit(encode, pixels)
        if pending is not None:
            pending.result()


def write_images(job, results, names, full_w, full_h, label):
    from strokefmt.imaging.imageio import ImageWriter

    with job.progress(results, label) as bar:
        for name, pixels in zip(names, bar):
            with ImageWriter(name, full_w, full_h, blend=job.blend, depth=job.depth, png_level=job.png_level) as writer:
                writer.write_rows(0, pixels)


def render_bands_on_farm(job, painting, full_w, full_h, window, options) -> None:
    """One image in row bands on a Dask cluster, written in order as they come back."""
    from strokefmt.format.stream import encode
    from strokefmt.imaging.imageio import ImageWriter
    from strokefmt.render.farm import render_window

    x0, y0, w, h = window
    with farm_of(job.farm) as f:
        rows = job.band_rows or max(64, -(-h // (4 * f.workers)))
        data = f.client.scatter(encode(painting.header, painting.strokes), broadcast=True)
        bands = [(data, full_w, full_h, (x0, y0 + y, w, min(rows, h - y)), options) for y in range(0, h, rows)]
        names = [f"{job.output} rows {y0 + y}..{y0 + y + min(rows, h - y) - 1}" for y in range(0, h, rows)]
        with ImageWriter(job.output, w, h, blend=job.blend, depth=job.depth, png_level=job.png_level) as writer:
            with job.progress(f.map_ordered(render_window, bands, names), f"{w} x {h} in {len(bands)} bands") as bar:
                y = 0
                for pixels in bar:
                    writer.write_rows(y, pixels)
                    y += pixels.shape[0]
