"""The options the strokes-* commands share, each defined and validated once (README, "Common options"):
input, ``-o``, ``--text``, ``--seed``, ``--shape``, ``--where``, numbers that must be finite, colours, and
Haeberli's spice and depth cue.  Nothing here imports numpy.
"""

from __future__ import annotations

import math

import click

from strokefmt.format.errors import StrokeError


class Number(click.FloatRange):
    """A finite number in a range: click's FloatRange lets NaN and infinity through (every comparison with NaN
    is false), and one ``--scale nan`` then reaches the library."""

    name = "number"

    def convert(self, value, param, ctx):
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        return number


#: Any finite number a stroke's coordinates could use (float32 holds up to 3.4e38; 1e15 keeps sums finite).
FINITE = Number(min=-1e15, max=1e15)
#: A length or size: positive and finite.
POSITIVE = Number(min=0, max=1e15, min_open=True)

def input_argument(func):
    """``[FILE]``: a stroke stream; none or ``-`` reads stdin."""
    return click.argument("input", metavar="[FILE]", required=False, default="-")(func)


def output_option(func):
    """``-o FILE``: where to write; default stdout."""
    return click.option("-o", "--output", metavar="FILE", default="-", show_default=True,
                        help="Write here instead of stdout ('-'); written to a temporary file, then renamed.")(func)


def text_option(func):
    """``--text``: write the text encoding."""
    return click.option("--text", "as_text", is_flag=True,
                        help="Write the text encoding instead of binary (binary never goes to a terminal).")(func)


def seed_option(func):
    """``--seed N``: seed of the random generator."""
    return click.option("--seed", type=click.IntRange(min=0), default=0, show_default=True,
                        help="Random seed: the same input and seed give the same bytes.")(func)


def shape_option(default: str, help: str = "Brush name of every stroke."):
    """``--shape NAME``: a brush name of the format (checked as the brush table checks it)."""
    def check(ctx, param, value):
        from strokefmt.format.schema import check_brush_name
        try:
            check_brush_name(value)
        except StrokeError as exc:
            raise click.BadParameter(exc.message) from None
        return value
    return click.option("--shape", default=default, show_default=True, callback=check, metavar="NAME", help=help)


def where_option(default: str | None, help: str):
    """``--where EXPR``: the strokes an operation applies to (strokefmt.ops.expr; checked when it runs)."""
    return click.option("--where", default=default, show_default=default is not None, metavar="EXPR", help=help)


def spice_options(func):
    """Haeberli's spice: ``--push``, ``--saturate``, ``--image-noise``, ``--palette`` (img2strokes, img-spice)."""
    options = [
        click.option("--push", callback=push_callback, default=None, metavar="[RADIUS,]AMOUNT",
                     help="Push edges by unsharp extrapolation (radius default 9 px; amount 0.5 is Haeberli's -0.5)."),
        click.option("--saturate", type=click.FloatRange(min=0, max=100), default=1.0, show_default=True,
                     help="Extrapolate colours away from luminance 0.3r + 0.59g + 0.11b (1: unchanged)."),
        click.option("--image-noise", type=click.FloatRange(min=0, max=1), default=0.0, show_default=True,
                     help="Gaussian noise added to the image first (0..1 units)."),
        click.option("--palette", type=click.IntRange(min=0, max=256), default=0, show_default=True,
                     help="Quantize to N colours (0: off); noise first hides the contours."),
    ]
    for option in reversed(options):
        func = option(func)
    return func


def depth_options(func):
    """Haeberli's depth cue: ``--depth-cue DEPTH`` and ``--depth-amount`` (img2strokes, img-spice)."""
    func = click.option("--depth-amount", type=click.FloatRange(min=0, max=10), default=1.0, show_default=True,
                        help="Strength of the depth cue (1: a shift of 14 in a*b* at the nearest and farthest).")(func)
    return click.option("--depth-cue", default=None, metavar="DEPTH",
                        help="A grey depth image (white near, black far; stretched over the photo): near colours "
                             "warmer, far ones cooler, lightness kept (Haeberli's depth cue).")(func)



def colour_callback(ctx, param, value):
    """Click callback: a colour (CSS name, ``#rrggbb[aa]``, or 3-4 numbers in 0..1) to ``(r, g, b, a)``."""
    from strokefmt.format.colour_names import parse_colour

    if value is None:
        return None
    try:
        return parse_colour(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="/".join(param.opts)) from None


def push_callback(ctx, param, value):
    """Click callback: ``[RADIUS,]AMOUNT`` of --push to ``(radius, amount)``; radius defaults to 9."""
    if value is None:
        return None
    if "," in value:
        return tuple(parse_pair(value, "--push"))
    return (9.0, parse_pair(value, "--push", count=1)[0])


def parse_pair(text: str, what: str, sep: str = ",", count: int = 2):
    """Parse ``'A,B'`` (or ``'AxB'``) into floats, as a click error if bad."""
    parts = text.replace("x", ",").split(",") if sep == "x" else text.split(sep)
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if not all(math.isfinite(v) and abs(v) <= 1e15 for v in values):
        raise click.BadParameter(f"{text!r}: numbers must be finite", param_hint=what)
    if len(values) != count:
        raise click.BadParameter(f"{text!r}: expected {count} numbers separated by '{'x' if sep == 'x' else sep}'",
                                 param_hint=what)
    return values


class OpacityOrAuto(Number):
    """An opacity in a range, or ``auto`` (None: each shape searches its own)."""

    name = "alpha"

    def convert(self, value, param, ctx):
        if value is None or value == "auto":
            return None
        return super().convert(value, param, ctx)


def choice_list(choices):
    """Click callback of a repeatable option whose values are comma lists of ``choices``: the names, in order."""
    def check(ctx, param, value):
        names = [n.strip() for v in value for n in v.split(",") if n.strip()]
        unknown = [n for n in names if n not in choices]
        if unknown or not names:
            raise click.BadParameter(f"{', '.join(unknown) or 'none'}: use {', '.join(choices)} (or a comma list)")
        return tuple(names)
    return check


def size_callback(ctx, param, value):
    """Click callback: ``WxH`` (positive integers) to ``(w, h)``."""
    if value is None:
        return None
    parts = value.lower().split("x")
    try:
        w, h = (int(p) for p in parts)
    except ValueError:
        raise click.BadParameter(f"{value!r} is not WxH (e.g. 4961x7016)") from None
    if w <= 0 or h <= 0:
        raise click.BadParameter("width and height must be > 0")
    return w, h


def rectangle_callback(ctx, param, value):
    """Click callback: ``X,Y,W,H`` (W and H positive) to a tuple of four floats."""
    if value is None:
        return None
    x, y, w, h = parse_pair(value, "/".join(param.opts) if param is not None else "--region", count=4)
    if w <= 0 or h <= 0:
        raise click.BadParameter("width and height must be > 0", param_hint="/".join(param.opts) if param else None)
    return (x, y, w, h)

