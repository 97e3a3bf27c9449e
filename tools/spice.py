"""img-spice: Haeberli's "spice" for images, before painting."""

import click

from strokefmt.cli import depth_options, seed_option, spice_options, tool
from strokefmt.format.limits import MAX_IMAGE_PIXELS

NAME = "img-spice"


@tool(NAME, examples="""
img-spice photo.jpg spiced.png --push 15,0.8 --saturate 1.4
img-spice photo.jpg flat.png --image-noise 0.04 --palette 10 --seed 2
img-spice photo.jpg spiced.png --saturate 1.5 && img2strokes spiced.png | strokes-render -o p.png
img-spice photo.jpg cued.png --depth-cue depth.png     # near warmer, far cooler (white near, black far)
""")
@click.argument("source", metavar="IN")
@click.argument("target", metavar="OUT")
@spice_options
@depth_options
@seed_option
def main(source, target, push, saturate, image_noise, palette, depth_cue, depth_amount, seed):
    """Spice an image (Video-Sodium Glutamate): push edges, saturate, cue
    depth, add noise, restrict the palette, in that order; write OUT (the
    format follows its extension), atomically.
    """
    from strokefmt.imaging.imageio import load_image, write_image
    from strokefmt.imaging.spice import depth_for, spice_image

    image = load_image(source, MAX_IMAGE_PIXELS)
    depth = depth_for(load_image(depth_cue, MAX_IMAGE_PIXELS), image.shape) if depth_cue else None
    spiced = spice_image(image, push=push if push else (9.0, 0.0), saturation=saturate, noise=image_noise,
                         palette=palette, seed=seed, depth=depth, depth_amount=depth_amount)
    # sRGB values as they are: "blended in sRGB" tells the writer not to re-encode them
    write_image(target, spiced, blend="srgb")
