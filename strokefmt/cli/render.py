"""strokes-render's option groups: Guo's fusion with a photo, and rendering on a Dask cluster."""

from __future__ import annotations

import click

from strokefmt.cli.shared_options import Number
from strokefmt.render.options import EASES, LAY_BY

_FUSION = [
    click.option("--fuse", "fuse_path", default=None, metavar="PHOTO",
                  help="Fuse the painting with this photo's luminance in YCbCr (Guo et al.): brush texture, the "
                       "photo's light and colour, cluster by cluster."),
    click.option("--fuse-labels", default=None, metavar="IMAGE",
                  help="The photo's clusters as a label image (any integer image) [default: mean shift of PHOTO]."),
    click.option("--fuse-k", type=Number(min=0, max=1), default=0.7, show_default=True,
                  help="k of the fusion: how strongly the brushes' own light shows."),
    click.option("--fuse-chroma", type=Number(min=0, max=1), default=0.2, show_default=True,
                  help="m_cb = m_cr: the share of the brushes' own hue."),
    click.option("--fuse-soften", type=Number(min=0), default=None, metavar="PIXELS",
                  help="Melt the steps between the photo's cluster means over this many photo pixels, along the "
                       "photo's own edges; 0 keeps the hard cluster means [default: 1.5 % of the photo's diagonal]."),
]
_FRAMES = [
    click.option("--fps", type=Number(min=0, min_open=True), default=None,
                  help="Frame rate of a video output [default: the first frame's meta fps (video2strokes records "
                       "it), else 25]."),
    click.option("--start", type=click.IntRange(min=0), default=None,
                  help="First frame number of an input pattern [default: the lowest that exists]."),
    click.option("--laid-down", type=Number(min=0, max=86_400, min_open=True), default=None, metavar="SECONDS",
                  help="Write the painting being made: its strokes laid down in the painter's order over this "
                       "many seconds at --fps, to a video or an image pattern; the last frame is the still render."),
    click.option("--hold", type=Number(min=0, max=86_400), default=0.0, show_default=True, metavar="SECONDS",
                  help="--laid-down: show the finished painting this much longer."),
    click.option("--lay-by", type=click.Choice(LAY_BY), default="area", show_default=True,
                  help="--laid-down: share the time by the canvas each stroke reaches (a brush laying paint at an "
                       "even rate), as many strokes a frame, or each layer the same time."),
    click.option("--ease", type=click.Choice(EASES), default="linear",
                  show_default=True, help="--laid-down: start slowly (in), end slowly (out), or both."),
]
_FARM = [
    click.option("--workers", type=click.IntRange(min=1), default=None,
                  help="Render on a local Dask cluster of this many worker processes (frames, or bands of one image)."),
    click.option("--scheduler", default=None, metavar="ADDRESS",
                  help="Render on the dask.distributed cluster whose scheduler is at ADDRESS (tcp://host:8786)."),
    click.option("--retries", type=click.IntRange(min=0), default=2, show_default=True,
                  help="Farm: how often a failed task is tried again before the render fails."),
]


def fusion_options(func):
    """``--fuse PHOTO`` and its settings (strokefmt.methods.guo.fusion)."""
    for option in reversed(_FUSION):
        func = option(func)
    return func


def frame_options(func):
    """Sequences' and videos' options: ``--fps``, ``--start``, and ``--laid-down`` with its settings
    (strokefmt.render.job_frames, strokefmt.render.job_process)."""
    for option in reversed(_FRAMES):
        func = option(func)
    return func


def farm_options(func):
    """``--workers``, ``--scheduler``, ``--retries`` (strokefmt.render.farm)."""
    for option in reversed(_FARM):
        func = option(func)
    return func


def farm_from(scheduler, workers, retries):
    """The RenderJob's ``farm`` (scheduler, workers, retries) of the farm options, None for a local render."""
    if scheduler is not None and workers is not None:
        raise click.UsageError("give --workers N (a local cluster) or --scheduler ADDRESS, not both")
    return (scheduler, workers, retries) if (scheduler is not None or workers is not None) else None
