"""The command line shared by the tools: what makes a function a strokes-* command (:mod:`.command`), the
options they share (:mod:`.options`) and option groups of the methods (:mod:`.hertzmann`).

The tools (tools/, installed as ``strokefmt_tools``) parse with these and call the library.  This package sits
above the library's layers and imports only click, the standard library and strokefmt.format at import: a
plumbing tool loads it at every step of a pipeline (tests/test_architecture.py).
"""

from strokefmt.cli.command import (  # noqa: F401
    EXIT_DATA,
    EXIT_INTERRUPT,
    EXIT_OK,
    EXIT_PIPE,
    EXIT_USAGE,
    history_line,
    progress,
    progress_bar,
    stream_through,
    tool,
)
from strokefmt.cli.shared_options import (  # noqa: F401
    FINITE,
    POSITIVE,
    Number,
    colour_callback,
    depth_options,
    input_argument,
    output_option,
    parse_pair,
    push_callback,
    seed_option,
    shape_option,
    spice_options,
    text_option,
    where_option,
)
from strokefmt.format.files import Output, open_reader, read_whole  # noqa: F401
from strokefmt.format.files import write_whole as write_painting  # noqa: F401
