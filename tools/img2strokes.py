"""img2strokes: paint an image into a stroke stream."""

import click

from ._common import (colour_callback, history_line, output_option, push_callback, text_option, tool,
                      write_painting)

NAME = "img2strokes"


@tool(NAME, examples="""
img2strokes | strokes-render -o astronaut.png                 # the built-in sample (scikit-image's astronaut)
img2strokes photo.jpg -o photo.strokes
img2strokes photo.jpg --spacing 6 --shape ellipse --detail 1 | strokes-render -o p.png --width 4000
img2strokes photo.jpg --push 15,0.8 --saturate 1.4 --image-noise 0.04 --palette 10 | strokes-render -o p.png
img2strokes photo.jpg --direction constant --angle 45 --shape rect   # Haeberli's diagonal strokes
img2strokes photo.jpg --direction normal --direction-image normals.png  # ray-painting
img2strokes photo.jpg --method algorithmic | strokes-render -o segments.png --brush curved
strokes-brushes starry_night.jpg -o starry/ && img2strokes photo.jpg --method example --example starry_night.jpg \
  --library starry/ --ground-out ground.png | strokes-render -o p.png --brushes starry/ --ground ground.png --fuse photo.jpg
""")
@click.argument("image", metavar="[IMAGE]", required=False)
@click.option("--method", type=click.Choice(["sample", "algorithmic", "example"]), default="sample",
              show_default=True,
              help="Haeberli's sampling painter, the Algorithmic Painter (Kasao and Miyata: segments with "
                   "their Table 1 fields, classes, merged and connected units), or example-based painting "
                   "(Guo et al.: brushes from a library, a direction field, layers).")
@click.option("--example", "example_path", default=None, metavar="PAINTING",
              help="example: the example painting: its brush directions are synthesized over the photo's "
                   "regions and its flattest patches make the ground.")
@click.option("--library", default=None, metavar="DIR",
              help="example: brush library (strokes-brushes) [default: the --example painting's own, cut once and "
                   "kept in the cache (~/.cache/strokefmt), else the built-in bristle brushes]; render "
                   "with strokes-render --brushes DIR.")
@click.option("--curves", "curves_path", default=None, metavar="FILE",
              help="example: key curves (text polylines or SVG paths) whose tangents orient the brushes.")
@click.option("--labels", "labels_path", default=None, metavar="IMAGE",
              help="example: the photo's regions as a label image (each colour a region) instead of mean shift.")
@click.option("--ground-out", default=None, metavar="IMAGE",
              help="example: write the grounding layer here (render with strokes-render --ground IMAGE).")
@click.option("--layers", type=click.IntRange(min=1, max=8), default=3, show_default=True,
              help="example: layers of brushes, each 1.6 times finer.")
@click.option("--layer", "layer_specs", multiple=True, metavar="KEY=VALUE,...",
              help="example: one layer's own settings (repeatable; the layers are then these): spacing (px), "
                   "size (x spacing), jitter, colour and angle (noise), field (auto, curves, example, edges), "
                   "brushes (a glob on brush names).")
@click.option("--segments", type=click.IntRange(min=1), default=None,
              help="algorithmic: number of segments [default: one per 60 pixels].")
@click.option("--compactness", type=float, default=5.0, show_default=True,
              help="algorithmic: weight of position against colour in the segmentation.")
@click.option("--ta", type=click.FloatRange(min=0, min_open=True), default=80.0, show_default=True,
              help="algorithmic: Ta of Equation 3 (merging threshold Tc = (Cmax - Cmin) / Ta); the paper's best is 150.")
@click.option("--adaptive/--no-adaptive", default=True, show_default=True,
              help="algorithmic: the adaptive condition (c1) of the merging.")
@click.option("--units", type=click.Choice(["figure10", "figure11", "unconnected", "merged", "connected", "all"]),
              default="figure11", show_default=True,
              help="algorithmic: which units to write: Figure 11's combination (fine segments for edges and "
                   "contrast, connected segments elsewhere), Figure 10's (merged areas elsewhere), one unit, or all "
                   "(choose later with strokes-select on unit, class, level).")
@click.option("--min-fill", type=click.FloatRange(min=0, max=1), default=0.8, show_default=True,
              help="algorithmic: cut a merged area that fills less than this of its stroke's ellipse (one that "
                   "wraps around others) in pieces; 0 draws every merged area as one stroke, as the paper does.")
@click.option("--spacing", type=float, default=None, help="Grid spacing, image pixels [default: diagonal / 180].")
@click.option("--count", type=click.IntRange(min=1), default=None, help="About this many coarse strokes instead.")
@click.option("--jitter", type=float, default=1.0, show_default=True, help="Random offset, fraction of the spacing.")
@click.option("--size", type=float, default=None, help="Stroke length, pixels [default: 3.5 x spacing].")
@click.option("--size-by-detail", type=float, default=0.5, show_default=True,
              help="Shorten strokes near edges: 0 constant size, 1 up to 60 % shorter.")
@click.option("--detail", type=float, default=0.8, show_default=True,
              help="Density of the fine second pass where detail is high (0 off).")
@click.option("--focus", "focus_path", default=None, metavar="IMAGE",
              help="Grey image: put the fine strokes where it is bright instead of on edges.")
@click.option("--direction", type=click.Choice(["gradient", "constant", "hue", "normal"]), default="gradient",
              show_default=True, help="Along edges of the blurred luminance, one angle, or from --direction-image.")
@click.option("--angle", type=float, default=45.0, show_default=True,
              help="Degrees: the constant direction, and the one used where edges are too weak.")
@click.option("--direction-image", default=None, metavar="IMAGE", help="Image whose hue or normals give directions.")
@click.option("--blur", type=float, default=None, help="Blur (pixels) before the gradient [default: the spacing].")
@click.option("--shape", default="rect", show_default=True, help="Brush name of every stroke.")
@click.option("--area-colour", is_flag=True, help="Average colours over each stroke instead of point sampling.")
@click.option("--push", callback=push_callback, default=None, metavar="[RADIUS,]AMOUNT",
              help="Push edges by unsharp extrapolation (radius default 9 px; amount 0.5 is Haeberli's -0.5).")
@click.option("--saturate", type=float, default=1.0, show_default=True,
              help="Extrapolate colours away from luminance (1: unchanged).")
@click.option("--image-noise", type=float, default=0.0, show_default=True,
              help="Gaussian noise added to the image before sampling (0..1 units).")
@click.option("--palette", type=click.IntRange(min=0), default=0, show_default=True,
              help="Quantize to N colours (0: off).")
@click.option("--background", callback=colour_callback, default=None, metavar="COLOUR",
              help="Wash colour of the canvas (CSS name, #rrggbb[aa], or 0..1 numbers) [default: from the image].")
@click.option("--seed", type=click.IntRange(min=0), default=0, show_default=True, help="Random seed.")
@click.option("--max-pixels", type=click.IntRange(min=1), default=200_000_000, show_default=True,
              help="Refuse larger images.")
@output_option
@text_option
def main(image, method, example_path, library, curves_path, labels_path, ground_out, layers, layer_specs, segments, compactness, ta, adaptive, units, min_fill, spacing, count, jitter, size, size_by_detail, detail, focus_path, direction, angle,
         direction_image, blur, shape, area_colour, push, saturate, image_noise, palette, background, seed,
         max_pixels, output, as_text):
    """Paint IMAGE (any format OpenImageIO reads; default: scikit-image's
    astronaut) into strokes, by point sampling at jittered grid locations.

    The canvas is the image's size in pixels, so strokes-render gives back
    the image's size by default and any other size on request.
    """
    from strokefmt.methods.haeberli.sample import SampleOptions, paint

    pixels = _load(image, max_pixels)
    if method == "example":
        painting = _paint_example(pixels, example_path, library, curves_path, labels_path, ground_out, layers,
                                  layer_specs, spacing, seed, max_pixels)
        painting.header.meta["source"] = image or "skimage.data.astronaut"
        painting.header.add_history(history_line(NAME))
        write_painting(painting, output, as_text)
        return
    if method == "algorithmic":
        from strokefmt.methods.kasao.painter import AlgorithmicOptions
        from strokefmt.methods.kasao.painter import paint as analyse
        painting = analyse(pixels[..., :3], AlgorithmicOptions(segments=segments, compactness=compactness, ta=ta,
                                                               adaptive=adaptive, units=units,
                                                               min_fill=min_fill))
        if shape != "rect":  # rect is the sampling painter's default; segments default to legacy
            painting.strokes["shape"] = painting.header.brush_index(shape, add=True)
        painting.header.meta["source"] = image or "skimage.data.astronaut"
        painting.header.add_history(history_line(NAME))
        write_painting(painting, output, as_text)
        return
    focus = _load(focus_path, max_pixels)[..., :3].mean(axis=2) if focus_path else None
    if focus is not None and focus.shape != pixels.shape[:2]:
        from scipy import ndimage
        focus = ndimage.zoom(focus, (pixels.shape[0] / focus.shape[0], pixels.shape[1] / focus.shape[1]), order=1)
    dimage = _load(direction_image, max_pixels) if direction_image else None
    radius, amount = push if push else (9.0, 0.0)
    options = SampleOptions(spacing=spacing, count=count, jitter=jitter, size=size, size_by_detail=size_by_detail,
                            detail=detail, direction=direction, angle=angle, blur=blur, shape=shape,
                            area_colour=area_colour, push=amount, push_radius=radius, saturation=saturate,
                            noise=image_noise, palette=palette, background=background, seed=seed)
    painting = paint(pixels, options, focus=focus, direction_image=dimage)
    painting.header.meta["source"] = image or "skimage.data.astronaut"
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)

def _paint_example(pixels, example_path, library_dir, curves_path, labels_path, ground_out, layers, layer_specs,
                   spacing, seed, max_pixels):
    import numpy as np

    from strokefmt.methods.guo import brushes
    from strokefmt.methods.guo.painter import ExampleOptions, Layer, paint

    example = _load(example_path, max_pixels)[..., :3] if example_path else None
    if library_dir:
        library = brushes.read_library(library_dir)
    elif example_path:
        from strokefmt.methods.guo.library_cache import library_for_example
        library, prefix = library_for_example(example_path, example, seed)
        library.path_prefix = prefix
    else:
        library = brushes.builtin_library()
    h, w = pixels.shape[:2]
    curves = None
    if curves_path:
        from strokefmt.methods.guo.curves import check_inside, read_curves
        curves = read_curves(curves_path)
        check_inside(curves, w, h, curves_path, slack=1.0, what="photo")
    labels = None
    if labels_path:
        from strokefmt.imaging.imageio import load_labels
        labels = load_labels(labels_path, max_pixels, (h, w))
    painting, ground, _ = paint(pixels[..., :3], library, example=example, curves=curves, labels=labels,
                                options=ExampleOptions(layers=layers, spacing=spacing, seed=seed,
                                                       layer_settings=tuple(Layer.parse(t) for t in layer_specs)))
    if ground_out:
        from strokefmt.imaging.imageio import write_image
        write_image(ground_out, np.dstack([ground, np.ones(ground.shape[:2])]).astype(np.float32), blend="srgb")
    return painting


def _load(path, max_pixels):
    """The image to paint: the file, or the built-in sample when ``path`` is None."""
    if path is None:
        import numpy as np
        from skimage import data
        return data.astronaut().astype(np.float32) / 255.0
    from strokefmt.imaging.imageio import load_image
    return load_image(path, max_pixels)
