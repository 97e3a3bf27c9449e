"""img2strokes's options: the method and the settings of each (strokefmt.methods.photo), as click options,
and the PhotoJob they make."""

from __future__ import annotations

import click

from strokefmt.cli.hertzmann import hertzmann_options, style_from
from strokefmt.cli.shared_options import (
    FINITE,
    POSITIVE,
    Number,
    colour_callback,
    depth_options,
    seed_option,
    shape_option,
    spice_options,
)
from strokefmt.format.limits import MAX_PHOTO_PIXELS
from strokefmt.methods.painters import PAINTERS
from strokefmt.methods.photo import ALIASES, METHODS

#: The options, in the order --help lists them.
_OPTIONS = [
    click.option("--method", type=click.Choice([*METHODS, *ALIASES]),
                  default="haeberli",
                  show_default=True,
                  help="haeberli: the sampling painter (Haeberli 1990); kasao: the Algorithmic Painter (Kasao and "
                       "Miyata 2006: segments with their Table 1 fields, classes, merged and connected units); guo: "
                       "example-based painting (Guo et al. 2006: brushes from a library, a direction field, layers); "
                       "hertzmann: long curved strokes of several sizes (Hertzmann 1998, path strokes of format "
                       "1.2); tong: Im2Oil (Tong et al. 2022: anchors where the detail is, straight strokes searched "
                       "along the edge flow, rendered in oil paint). The names sample, algorithmic and example still "
                       "work."),
    click.option("--fineness", type=Number(min=1, max=10_000), default=4.0, show_default=True,
                  help="tong: P, the reciprocal of the largest sampling rate; the stroke count is linear in 1/P "
                       "(4 fine, 36 coarse)."),
    click.option("--example", "example_path", default=None, metavar="PAINTING",
                  help="guo: the example painting: its brush directions are synthesized over the photo's "
                       "regions and its flattest patches make the ground."),
    click.option("--library", default=None, metavar="DIR",
                  help="guo: brush library (strokes-brushes) [default: the --example painting's own, cut once and "
                       "kept in the cache (~/.cache/strokefmt), else the built-in bristle brushes]; render "
                       "with strokes-render --brushes DIR."),
    click.option("--curves", "curves_path", default=None, metavar="FILE",
                  help="guo: key curves (text polylines or SVG paths) whose tangents orient the brushes."),
    click.option("--labels", "labels_path", default=None, metavar="IMAGE",
                  help="guo: the photo's regions as a label image (each colour a region) instead of mean shift."),
    click.option("--ground-out", default=None, metavar="IMAGE",
                  help="guo: write the grounding layer here (render with strokes-render --ground IMAGE)."),
    click.option("--layers", type=click.IntRange(min=1, max=8), default=3, show_default=True,
                  help="guo: layers of brushes, each 1.6 times finer."),
    click.option("--layer", "layer_specs", multiple=True, metavar="KEY=VALUE,...",
                  help="guo: one layer's own settings (repeatable; the layers are then these): spacing (px), "
                       "size (x spacing), jitter, colour and angle (noise), field (auto, curves, example, edges), "
                       "brushes (a glob on brush names)."),
    click.option("--segments", type=click.IntRange(min=1), default=None,
                  help="kasao: number of segments [default: one per 60 pixels]."),
    click.option("--compactness", type=FINITE, default=5.0, show_default=True,
                  help="kasao: weight of position against colour in the segmentation."),
    click.option("--ta", type=Number(min=0, min_open=True), default=80.0, show_default=True,
                  help="kasao: Ta of Equation 3 (merging threshold Tc = (Cmax - Cmin) / Ta); the paper's best is 150."),
    click.option("--adaptive/--no-adaptive", default=True, show_default=True,
                  help="kasao: the adaptive condition (c1) of the merging."),
    click.option("--painter", type=click.Choice(PAINTERS), default=None,
                  help="kasao: the whole painting in a painter's style of section 4.4: vangogh (long curved strokes "
                       "along the flow and the contours), renoir (rough areas in duplicated dabs, important parts "
                       "fine), dufy (light washes off the drawing, deep curved contours)."),
    click.option("--units", type=click.Choice(["figure10", "figure11", "unconnected", "merged", "connected", "all"]),
                  default="figure11", show_default=True,
                  help="kasao: which units to write: Figure 11's combination (fine segments for edges and "
                       "contrast, connected segments elsewhere), Figure 10's (merged areas elsewhere), one unit, or all "
                       "(choose later with strokes-select on unit, class, level)."),
    click.option("--min-fill", type=Number(min=0, max=1), default=0.8, show_default=True,
                  help="kasao: cut a merged area that fills less than this of its stroke's ellipse (one that "
                       "wraps around others) in pieces; 0 draws every merged area as one stroke, as the paper does."),
    click.option("--spacing", type=POSITIVE, default=None, help="Grid spacing, image pixels [default: diagonal / 180]."),
    click.option("--count", type=click.IntRange(min=1), default=None, help="About this many coarse strokes instead."),
    click.option("--jitter", type=FINITE, default=1.0, show_default=True, help="Random offset, fraction of the spacing."),
    click.option("--size", type=POSITIVE, default=None, help="Stroke length, pixels [default: 3.5 x spacing]."),
    click.option("--size-by-detail", type=FINITE, default=0.5, show_default=True,
                  help="Shorten strokes near edges: 0 constant size, 1 up to 60 % shorter."),
    click.option("--detail", type=FINITE, default=0.8, show_default=True,
                  help="Density of the fine second pass where detail is high (0 off)."),
    click.option("--focus", "focus_path", default=None, metavar="IMAGE",
                  help="Grey image: put the fine strokes where it is bright instead of on edges."),
    click.option("--direction", type=click.Choice(["gradient", "constant", "hue", "normal"]), default="gradient",
                  show_default=True, help="Along edges of the blurred luminance, one angle, or from --direction-image."),
    click.option("--angle", type=FINITE, default=45.0, show_default=True,
                  help="Degrees: the constant direction, and the one used where edges are too weak."),
    click.option("--direction-image", default=None, metavar="IMAGE", help="Image whose hue or normals give directions."),
    click.option("--blur", type=Number(min=0, max=1e6), default=None,
                  help="Blur (pixels) before the gradient [default: the spacing]."),
    shape_option("rect"),
    click.option("--area-colour", is_flag=True, help="Average colours over each stroke instead of point sampling."),
    spice_options,
    depth_options,
    click.option("--background", callback=colour_callback, default=None, metavar="COLOUR",
                  help="Wash colour of the canvas (CSS name, #rrggbb[aa], or 0..1 numbers) [default: from the image]."),
    hertzmann_options,
    seed_option,
    click.option("--max-pixels", type=click.IntRange(min=1), default=MAX_PHOTO_PIXELS, show_default=True,
                  help="Refuse larger images."),
]


def photo_options(func):
    """Decorate an img2strokes command with every method's options (see :func:`photo_job`)."""
    for option in reversed(_OPTIONS):
        func = option(func)
    return func


def photo_job(*, image_noise, push, saturate, palette, depth_cue, depth_amount, seed, max_pixels, method,
              painter, **o):
    """The PhotoJob of img2strokes's options (their click parameter names), for methods.photo.paint_photo."""
    from strokefmt.methods.guo.options import ExampleOptions, Layer
    from strokefmt.methods.haeberli.options import SampleOptions
    from strokefmt.methods.kasao.options import AlgorithmicOptions
    from strokefmt.methods.photo import Images, PhotoJob
    from strokefmt.methods.tong.options import TongOptions

    if painter is not None and method not in ("kasao", "algorithmic"):
        raise click.UsageError(f"--painter {painter} paints with --method kasao (section 4.4), not {method}")
    radius, amount = push if push else (9.0, 0.0)
    haeberli = SampleOptions(
        spacing=o["spacing"], count=o["count"], jitter=o["jitter"], size=o["size"], size_by_detail=o["size_by_detail"],
        detail=o["detail"], direction=o["direction"], angle=o["angle"], blur=o["blur"], shape=o["shape"],
        area_colour=o["area_colour"], push=amount, push_radius=radius, saturation=saturate, noise=image_noise,
        palette=palette, background=o["background"], seed=seed)
    kasao = AlgorithmicOptions(segments=o["segments"], compactness=o["compactness"], ta=o["ta"],
                               adaptive=o["adaptive"], units=o["units"], min_fill=o["min_fill"])
    guo = ExampleOptions(layers=o["layers"], spacing=o["spacing"], seed=seed,
                         layer_settings=tuple(Layer.parse(t) for t in o["layer_specs"]))
    style = style_from(o["style"], o["threshold"], o["radii"], o["curvature_filter"], o["blur_factor"], o["opacity"],
                       o["grid_factor"], o["min_length"], o["max_length"], o["jitter_hsv"], o["jitter_rgb"])
    images = Images(focus=o["focus_path"], direction=o["direction_image"], depth=depth_cue, example=o["example_path"],
                    library=o["library"], curves=o["curves_path"], labels=o["labels_path"], ground_out=o["ground_out"])
    # rect is the sampler's default shape; the segments have their own
    return PhotoJob(method=method, max_pixels=max_pixels, haeberli=haeberli, kasao=kasao,
                    kasao_shape=None if o["shape"] == "rect" else o["shape"], painter=painter, guo=guo,
                    hertzmann=(style, seed), tong=TongOptions(fineness=o["fineness"], seed=seed),
                    depth_amount=depth_amount, images=images)
