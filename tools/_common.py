"""What every strokes-* tool shares: options, input and output, errors.

Each option is defined once here and documented once (README, "Common
options").  Nothing here imports numpy at module level: a tool's start-up
is paid at every step of a pipeline.
"""

from __future__ import annotations

import functools
import math
import os
import shlex
import signal
import sys
import traceback
import warnings

import click

from strokefmt._version import __version__
from strokefmt.format.errors import StrokeError
from strokefmt.format.files import Output, open_reader, read_whole  # noqa: F401 - the tools use them from here
from strokefmt.format.files import write_whole as write_painting  # noqa: F401

#: Exit statuses (README, "Exit status").
EXIT_OK, EXIT_DATA, EXIT_USAGE, EXIT_PIPE, EXIT_INTERRUPT = 0, 1, 2, 141, 130

CONTEXT = {"help_option_names": ["-h", "--help"], "max_content_width": 100}


class StrokesCommand(click.Command):
    """A click command that remembers its arguments, for the header's history."""

    def make_context(self, info_name, args, parent=None, **extra):
        argv = list(args)
        ctx = super().make_context(info_name, args, parent=parent, **extra)
        ctx.meta["strokefmt.argv"] = argv
        return ctx


def tool(name: str, *, examples: str):
    """Make ``func`` a strokes-* command with --version, -v and error handling.

    Parameters
    ----------
    name : str
        The executable's name, used in messages (``NAME: error: ...``).
    examples : str
        Lines of example invocations shown under "Examples" in ``--help``.
    """
    def decorate(func):
        @functools.wraps(func)
        def run(*args, verbose: bool = False, **kwargs):
            for signum in (signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
                signal.signal(signum, _terminated)
            # numpy's overflow warnings say nothing a user can act on; the writers refuse what overflowed
            warnings.filterwarnings("ignore", category=RuntimeWarning)
            try:
                return func(*args, **kwargs)
            except StrokeError as exc:
                _fail(name, str(exc) + _option_hint(exc), EXIT_USAGE if exc.code == "usage" else EXIT_DATA, verbose)
            except BrokenPipeError:
                _quiet_pipe_exit()
            except KeyboardInterrupt:
                _fail(name, "interrupted", EXIT_INTERRUPT, verbose)
            except MemoryError:
                _fail(name, "out of memory", EXIT_DATA, verbose)
            except RecursionError:
                _fail(name, "the input is nested too deeply to read", EXIT_DATA, verbose)
            except OSError as exc:
                where = f"{exc.filename}: " if exc.filename else ""
                _fail(name, f"{where}{exc.strerror or exc}", EXIT_DATA, verbose)

        epilog = "\b\nExamples:\n" + "\n".join("  " + line for line in examples.strip().splitlines())
        command = click.command(name, cls=StrokesCommand, context_settings=CONTEXT, epilog=epilog)(run)
        command = click.option("-v", "--verbose", is_flag=True, help="Show a traceback on errors.")(command)
        command = click.version_option(__version__, "--version", prog_name=name,
                                       message="%(prog)s (strokefmt) %(version)s")(command)
        return command
    return decorate


def _option_hint(exc: StrokeError) -> str:
    """`` (--flag METAVAR)`` for a library error that names a setting this command has, else ``''``."""
    ctx = click.get_current_context(silent=True)
    if exc.option is None or ctx is None:
        return ""
    for param in ctx.command.params:
        if isinstance(param, click.Option) and f"--{exc.option}" in param.opts:
            metavar = f" {param.metavar}" if param.metavar and not param.is_flag else ""
            return f" (--{exc.option}{metavar})"
    return ""


def _terminated(signum, frame):
    # Unwind (so a partial -o file is removed), then exit as a killed process would.
    raise SystemExit(128 + signum)


def _fail(name: str, message: str, status: int, verbose: bool):
    if verbose:
        traceback.print_exc()
    click.echo(f"{name}: error: {message}", err=True)
    sys.exit(status)


def _quiet_pipe_exit():
    # The reader went away (`| head`): stop quietly, and keep Python's final
    # flush of stdout from complaining about the closed pipe.
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    sys.exit(EXIT_PIPE)


# -- shared options ------------------------------------------------------------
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


# -- what the library leaves to the tools ------------------------------------------
def progress(name: str, items=None, *, label: str = "", length: int | None = None, show=None):
    """The one progress display of the tools: a bar on stderr when it is a terminal, else nothing.

    A context manager: over ``items`` it gives the items to iterate; with ``length`` it gives
    ``update(done, item)``, ``done`` out of ``length``, ``show(item)`` the text beside the bar, or None when
    nothing is shown (so a caller skips the work of measuring its progress).
    """
    import contextlib

    @contextlib.contextmanager
    def bar():
        if not sys.stderr.isatty():
            yield items if length is None else None
            return
        title = f"{name}: {label}" if label else name
        with click.progressbar(items, length=length, label=title, file=sys.stderr, item_show_func=show) as b:
            if length is None:
                yield b
                return
            state = {"done": 0}

            def update(done, item=None):
                b.update(max(0, int(done) - state["done"]), item)
                state["done"] = max(state["done"], int(done))
            yield update
    return bar()


def progress_bar(name: str):
    """A render job's ``progress(items, label)`` (strokefmt.render.job): :func:`progress` over the items."""
    return lambda items, label: progress(name, items, label=label)


# -- input and output: strokefmt.format.files, with this command in the history ---------------------
def history_line(name: str) -> str:
    """The command line that is running, for the header's history."""
    ctx = click.get_current_context(silent=True)
    argv = ctx.meta.get("strokefmt.argv", sys.argv[1:]) if ctx is not None else sys.argv[1:]
    return " ".join([name, *(shlex.quote(a) for a in argv)])


def stream_through(name: str, reader, header, transform, output: str, as_text: bool) -> None:
    """Write ``transform(chunk)`` for every chunk of ``reader`` under ``header``, with this command appended to
    its history: the body of a streaming tool."""
    from strokefmt.format.files import stream_chunks
    header = header.copy()
    header.add_history(history_line(name))
    stream_chunks(reader, header, transform, output, as_text)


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
