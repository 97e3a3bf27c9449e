"""What a render reads besides its options: the painting (through the job's ``prepare``, its blend and medium
taken from its meta), its brush folder, and the ground image; shared by single images (job.py) and sequences
(job_frames.py), which import it and not each other's module."""

from __future__ import annotations

import os
from typing import Callable

from strokefmt.format.limits import MAX_RENDER_PIXELS


def read_for(job, path: str, read: Callable):
    """The painting at ``path`` (``read(path)``), through the render job's ``prepare``; the job takes its blend and
    medium from the first painting's meta when it was not told them."""
    from strokefmt.render.colour import painting_blend
    from strokefmt.render.medium import medium_from

    painting = read(path)
    if job.blend is None:
        job.blend = painting_blend(painting.header)
    if job.medium is None and job.painting_medium is None and "medium" in painting.header.meta:
        job.painting_medium = medium_from(painting.header.meta["medium"], name=path)
    return painting if job.prepare is None else job.prepare(painting)


def stream_folder(path: str) -> list:
    """The stroke file's own folder, a brush folder of its painting (none for stdin)."""
    return [] if path in (None, "-") else [os.path.dirname(os.path.abspath(path))]


def load_ground(path):
    """The --ground image, or None."""
    if path is None:
        return None
    from strokefmt.imaging.imageio import load_image
    return load_image(path, MAX_RENDER_PIXELS)
