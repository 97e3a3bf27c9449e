"""strokes-render --laid-down: one painting to a process video or an image pattern of its making
(strokefmt.render.process draws the frames; this part times them, holds the end, and writes them, here or on
the farm)."""

from __future__ import annotations

from strokefmt.format.errors import StrokeError

#: Most bytes of frames one farm task sends back at once.
CHUNK_BYTES = 192 * 2 ** 20


def render_process(job, input: str, read) -> None:
    """Lay down the painting ``input`` over ``job.laid_down`` seconds, then hold it ``job.hold`` seconds."""
    from strokefmt.format.sequence import is_pattern, output_names
    from strokefmt.render.job_frames import DEFAULT_FPS, write_images, write_video
    from strokefmt.render.job_inputs import load_ground, read_for, stream_folder
    from strokefmt.render.process import LaidDown, stroke_counts
    from strokefmt.render.sizing import check_pixels, output_size
    from strokefmt.render.video import is_video

    if input not in (None, "-") and is_pattern(input):
        raise StrokeError("usage", "--laid-down lays down one painting: give one stroke file, not a frame pattern")
    if job.region is not None:
        raise StrokeError("usage", "a region is for one image, not a process video")
    video = is_video(job.output)
    if not video and not is_pattern(job.output):
        raise StrokeError("usage", f"--laid-down writes a video (.mp4 .webm .mkv .mov .gif) or an image pattern "
                                   f"with one %d, not {job.output!r}")
    painting = read_for(job, input, read)
    w, h = output_size(painting.header, **job.size())
    check_pixels(w, h, job.max_pixels)
    fps = job.fps if job.fps is not None else DEFAULT_FPS
    frames = max(1, round(job.laid_down * fps))
    held = round(job.hold * fps)
    options = job.options([*job.brush_folders, *stream_folder(input)], load_ground(job.ground))
    painter = LaidDown(painting, w, h, options)
    counts = stroke_counts(painter.weights(job.lay_by), frames, job.ease)
    label = f"{painter.total} strokes in {frames + held} frames, {w} x {h}"
    if job.farm is None:
        results = _held(painter.frames(counts, job.blend, video), held, copy=not video)
    else:
        del painter  # (its canvas: the farm draws)
        results = _held(_laid_down_on_farm(job, painting, w, h, options, counts, video), held, copy=not video)
    if video:
        write_video(job, results, w, h, fps, label, rgb8=True)
    else:
        write_images(job, results, output_names(job.output, frames + held), w, h, label)


def _held(frames, held: int, copy: bool):
    """The frames, then the last one ``held`` times more (a copy of it when the frames are a live canvas)."""
    last = None
    for last in frames:
        yield last
    if held and copy:
        last = last.copy()
    for _ in range(held):
        yield last


def _laid_down_on_farm(job, painting, w: int, h: int, options, counts, rgb8: bool):
    """The frames drawn on the farm in stretches of frames, a stretch a task: each task lays down the strokes
    before its stretch at once (the same pixels as one by one), so the bytes are a local render's."""
    from strokefmt.format.stream import encode
    from strokefmt.render.job_frames import farm_of
    from strokefmt.render.process import laid_down_chunk

    farm = farm_of(job.farm)
    try:
        per_frame = w * h * (3 if rgb8 else 16)
        size = max(1, min(-(-len(counts) // (2 * farm.workers)), CHUNK_BYTES // per_frame))
        data = farm.client.scatter(encode(painting.header, painting.strokes), broadcast=True)
        stretches = [counts[i:i + size] for i in range(0, len(counts), size)]
        tasks = [(data, w, h, options, list(s), job.blend, rgb8) for s in stretches]
        names = [f"{job.output} frames {i}..{min(i + size, len(counts)) - 1}" for i in range(0, len(counts), size)]
        for frames in farm.map_ordered(laid_down_chunk, tasks, names):
            yield from frames
    finally:
        farm.close()
