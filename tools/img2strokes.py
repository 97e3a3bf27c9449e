"""img2strokes: paint an image into a stroke stream."""

import click

from strokefmt.cli import history_line, output_option, text_option, tool, write_painting
from strokefmt.cli.method_options import photo_job, photo_options

NAME = "img2strokes"


@tool(NAME, examples="""
img2strokes | strokes-render -o astronaut.png                 # the built-in sample (scikit-image's astronaut)
img2strokes photo.jpg -o photo.strokes
img2strokes photo.jpg --spacing 6 --shape ellipse --detail 1 | strokes-render -o p.png --width 4000
img2strokes photo.jpg --push 15,0.8 --saturate 1.4 --image-noise 0.04 --palette 10 | strokes-render -o p.png
img2strokes photo.jpg --direction constant --angle 45 --shape rect   # Haeberli's diagonal strokes
img2strokes photo.jpg --direction normal --direction-image normals.png  # ray-painting
img2strokes photo.jpg --method kasao | strokes-render -o segments.png --brush curved
img2strokes photo.jpg --method kasao --painter vangogh | strokes-render -o vangogh.png   # also renoir, dufy
img2strokes photo.jpg --method hertzmann --style expressionist | strokes-render -o p.png --width 4000
img2strokes photo.jpg --method tong --fineness 4 | strokes-render -o oil.png --scale 8   # Im2Oil, in oil paint
img2strokes photo.jpg --method hertzmann --radii 16,8,4,2 --curvature-filter 0.5 -o curved.strokes
strokes-brushes starry_night.jpg -o starry/ && img2strokes photo.jpg --method guo --example starry_night.jpg \
  --library starry/ --ground-out ground.png | strokes-render -o p.png --brushes starry/ --ground ground.png --fuse photo.jpg
""")
@click.argument("image", metavar="[IMAGE]", required=False)
@photo_options
@output_option
@text_option
def main(image, output, as_text, **options):
    """Paint IMAGE (any format OpenImageIO reads; default: scikit-image's
    astronaut) into strokes, by point sampling at jittered grid locations.

    The canvas is the image's size in pixels, so strokes-render gives back
    the image's size by default and any other size on request.
    """
    from strokefmt.methods.photo import paint_photo

    painting = paint_photo(photo_job(**options), image)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
