"""strokes-field: turn strokes to a direction field from key curves or an example painting."""

import click

from ._common import history_line, input_argument, parse_pair, read_whole, seed_option, text_option, tool, write_painting

NAME = "strokes-field"


@tool(NAME, examples="""
strokes-field --curves curves.txt painting.strokes > turned.strokes      # tangents of key curves (RBF)
strokes-field --curves sketch.svg painting.strokes > turned.strokes
strokes-field --example starry_night.jpg --rect 560,40,192,192 painting.strokes > swirled.strokes
strokes-grid --canvas 640x480 --spacing 8 --shape rect | strokes-field --curves c.txt | strokes-render -o f.png
""")
@input_argument
@click.option("--curves", "curves_path", default=None, metavar="FILE",
              help="Key curves (text polylines, one 'x,y x,y ...' a line, or SVG paths) in canvas units.")
@click.option("--example", "example_path", default=None, metavar="PAINTING",
              help="Synthesize the field from the brush directions of this painting (compass operator).")
@click.option("--rect", default=None, metavar="X,Y,W,H",
              help="The rectangle of PAINTING to measure (its pixels) [default: a square in its middle].")
@click.option("--cell", type=click.IntRange(min=4), default=16, show_default=True,
              help="Grid cell of the measured and synthesized fields, pixels.")
@seed_option
@click.option("-o", "--output", metavar="FILE", default="-", show_default=True,
              help="Write here instead of stdout ('-'); written to a temporary file, then renamed.")
@text_option
def main(input, curves_path, example_path, rect, cell, seed, output, as_text):
    """Set the direction of every stroke in FILE (stdin by default) from a
    direction field (Guo et al.): the tangents of key curves interpolated by
    radial basis functions, or a field synthesized over the canvas from the
    brush directions measured on a rectangle of an example painting."""
    import numpy as np

    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo import direction as fields

    if (curves_path is None) == (example_path is None):
        raise StrokeError("usage", "give --curves FILE or --example PAINTING")
    painting = read_whole(input)
    s, h = painting.strokes, painting.header
    xy = np.column_stack([s["x"], s["y"]]).astype(np.float64)
    if curves_path is not None:
        from strokefmt.methods.guo.curves import check_inside, read_curves, sample_curves
        curves = read_curves(curves_path)
        check_inside(curves, h.width, h.height, curves_path)
        points, angles = sample_curves(curves, max(float(np.hypot(h.width, h.height)) / 200, 1e-6))
        s["direction"] = fields.rbf_field(points, angles, xy)
    else:
        from skimage import color
        from strokefmt.imaging.imageio import load_image
        img = load_image(example_path, 400_000_000)[..., :3]
        eh, ew = img.shape[:2]
        if rect is None:
            side = min(10 * cell, eh, ew)
            box = ((ew - side) // 2, (eh - side) // 2, side, side)
        else:
            box = parse_pair(rect, "--rect", count=4)
        angles, _ = fields.compass(color.rgb2lab(img), box, cell)
        # the canvas in cells of the example's pixels, one canvas unit one pixel
        rows = max(1, int(np.ceil(h.height / cell)))
        cols = max(1, int(np.ceil(h.width / cell)))
        grid = fields.synthesize(angles, rows, cols, seed=seed)
        s["direction"] = fields.idw(grid, (0.0, 0.0), cell, xy)
    painting.header.add_history(history_line(NAME))
    write_painting(painting, output, as_text)
