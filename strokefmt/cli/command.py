"""A strokes-* command: its --help with examples, --version and -v, its errors as one line with an exit status,
its command line for the header's history, and its progress bar.

The tools (tools/, one click command per executable) are built from this and :mod:`strokefmt.cli.shared_options`.
Nothing here imports numpy: a tool's start-up is paid at every step of a pipeline.
"""

from __future__ import annotations

import functools
import os
import shlex
import signal
import sys
import traceback
import warnings

import click

from strokefmt._version import __version__
from strokefmt.format.errors import StrokeError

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
