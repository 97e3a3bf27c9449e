"""img2strokes --method hertzmann: the style presets and one option for each parameter of the paper."""

import click

from strokefmt.cli.shared_options import POSITIVE, Number, parse_pair
from strokefmt.methods.hertzmann.styles import STYLES


def radii_callback(ctx, param, value):
    """``R1,R2,...`` to a tuple of radii (pixels, > 0, at most 16 of them)."""
    if value is None:
        return None
    count = value.count(",") + 1
    radii = parse_pair(value, "--radii", count=count)
    if count > 16 or min(radii) <= 0 or max(radii) > 4096:
        raise click.BadParameter(f"{value!r}: give 1 to 16 radii in (0, 4096] pixels", param_hint="--radii")
    return tuple(radii)


def triple_callback(ctx, param, value):
    """``A,B,C`` to three jitter amounts in [0, 2]."""
    if value is None:
        return None
    values = parse_pair(value, "/".join(param.opts), count=3)
    if not all(0 <= v <= 2 for v in values):
        raise click.BadParameter(f"{value!r}: jitter amounts are in [0, 2]", param_hint="/".join(param.opts))
    return tuple(values)


def hertzmann_options(f):
    options = [
        click.option("--style", type=click.Choice(sorted(STYLES)), default="impressionist", show_default=True,
                     help="hertzmann: the paper's style presets (section 4); the options below change one "
                          "parameter of the style."),
        click.option("--threshold", type=Number(min=0), default=None,
                     help="hertzmann: T, the mean colour distance (RGB 0..255) over a grid cell above which "
                          "it is painted."),
        click.option("--radii", callback=radii_callback, default=None, metavar="R1,R2,...",
                     help="hertzmann: brush radii in photo pixels, one layer each, largest first."),
        click.option("--curvature-filter", type=Number(min=0, max=1), default=None,
                     help="hertzmann: f_c: 1 follows the gradient's normal, 0 goes straight."),
        click.option("--blur-factor", type=Number(min=0, max=100), default=None,
                     help="hertzmann: f_sigma: each reference is blurred by f_sigma x its radius."),
        click.option("--opacity", type=Number(min=0, max=1), default=None, help="hertzmann: the strokes' alpha."),
        click.option("--grid-factor", type=POSITIVE, default=None, help="hertzmann: f_g: grid spacing f_g x R."),
        click.option("--min-length", type=click.IntRange(0, 1000), default=None,
                     help="hertzmann: control points before a stroke may end."),
        click.option("--max-length", type=click.IntRange(0, 1000), default=None,
                     help="hertzmann: most control points after the first."),
        click.option("--jitter-hsv", callback=triple_callback, default=None, metavar="H,S,V",
                     help="hertzmann: j_h, j_s, j_v: random hue (turns), saturation and value added to colours."),
        click.option("--jitter-rgb", callback=triple_callback, default=None, metavar="R,G,B",
                     help="hertzmann: j_r, j_g, j_b: random red, green and blue added to colours."),
    ]
    for option in reversed(options):
        f = option(f)
    return f


def style_from(style, threshold, radii, curvature_filter, blur_factor, opacity, grid_factor, min_length,
               max_length, jitter_hsv, jitter_rgb):
    """The preset ``style`` with the parameters given on the command line."""
    hsv = jitter_hsv or (None, None, None)
    rgb = jitter_rgb or (None, None, None)
    return STYLES[style].with_changes(
        threshold=threshold, radii=radii, curvature=curvature_filter, blur=blur_factor, opacity=opacity,
        grid=grid_factor, min_length=min_length, max_length=max_length, jitter_hue=hsv[0],
        jitter_saturation=hsv[1], jitter_value=hsv[2], jitter_red=rgb[0], jitter_green=rgb[1], jitter_blue=rgb[2])
