"""img-spice: Haeberli's "spice" for images, before painting."""

import click

from ._common import seed_option, spice_options, tool

NAME = "img-spice"


@tool(NAME, examples="""
img-spice photo.jpg spiced.png --push 15,0.8 --saturate 1.4
img-spice photo.jpg flat.png --image-noise 0.04 --palette 10 --seed 2
img-spice photo.jpg spiced.png --saturate 1.5 && img2strokes spiced.png | strokes-render -o p.png
""")
@click.argument("source", metavar="IN")
@click.argument("target", metavar="OUT")
@spice_options
@seed_option
def main(source, target, push, saturate, image_noise, palette, seed):
    """Spice an image (Video-Sodium Glutamate): push edges, saturate, add
    noise, restrict the palette, in that order; write OUT (the format
    follows its extension), atomically.
    """
    from strokefmt.imaging.imageio import load_image, write_image
    from strokefmt.imaging.spice import spice_image

    spiced = spice_image(load_image(source, 400_000_000), push=push if push else (9.0, 0.0), saturation=saturate,
                         noise=image_noise, palette=palette, seed=seed)
    # sRGB values as they are: "blended in sRGB" tells the writer not to re-encode them
    write_image(target, spiced, blend="srgb")
