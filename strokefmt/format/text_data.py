"""The data lines of the text encoding (spec 3): blocks of whole lines parsed on two threads, in stream order,
with line numbers in every error.
"""

from __future__ import annotations

import collections
import os
import re

import numpy as np

from strokefmt.format.decimal import finish_numbers, parse_decimals, tokenize
from strokefmt.format.errors import StrokeError
from strokefmt.format.jsontext import shown
from strokefmt.format.schema import FLOAT_TYPES, TYPES, Header
from strokefmt.format.values import check_values

#: Bytes of data lines parsed at once.
BLOCK = 1 << 20
#: Longest line a reader accepts.
MAX_LINE = 1 << 20

_END_RE = re.compile(rb"^#end(?:[ \t]+(\d{1,20}))?[ \t\r]*$")


class _DataParser:
    """Turn blocks of complete data lines into record arrays."""

    def __init__(self, header: Header, name: str):
        self.header = header
        self.name = name
        self.dtype = header.dtype
        self.ncols = len(header.columns)
        names = np.array(header.brush_names, dtype="S")
        self.order = np.argsort(names, kind="stable")
        self.sorted_names = names[self.order]

    def parse(self, block: bytes, first_line: int) -> np.ndarray:
        buf = np.frombuffer(block, np.uint8)
        starts, ends = tokenize(buf)
        newlines = np.flatnonzero(buf == 10)
        per_line = np.bincount(np.searchsorted(newlines, starts), minlength=len(newlines) + 1)
        if ((per_line != 0) & (per_line != self.ncols)).any():
            i = int(np.argmax((per_line != 0) & (per_line != self.ncols)))
            raise StrokeError("syntax", f"line {first_line + i}: {per_line[i]} values, the header names "
                                        f"{self.ncols} columns", self.name)
        n = len(starts) // self.ncols
        values, plain, fraction = parse_decimals(buf, starts, ends)
        records = np.empty(n, self.dtype)
        for j, (name, typ) in enumerate(self.header.columns):
            sl = slice(j, None, self.ncols)
            cs, ce = starts[sl], ends[sl]

            def token(i, cs=cs, ce=ce):
                return block[cs[i]:ce[i]]
            if name == "shape":
                col = np.array([block[a:b] for a, b in zip(cs.tolist(), ce.tolist())], dtype="S")
                records[name] = self._shapes(col, block, first_line)
                continue
            try:
                if typ in FLOAT_TYPES:
                    records[name] = finish_numbers(values[sl], plain[sl], fraction[sl], token, np.dtype(TYPES[typ]))
                else:
                    wide = finish_numbers(values[sl], plain[sl], fraction[sl], token,
                                   np.dtype(np.int64 if typ != "u64" else np.uint64))
                    info = np.iinfo(TYPES[typ])
                    bad = (wide < info.min) | (wide > info.max)
                    if bad.any():
                        i = int(np.argmax(bad))
                        raise StrokeError("value", f"line {self._line_of(block, first_line, i)}: {name} = "
                                                   f"{token(i).decode()} does not fit {typ}", self.name)
                    records[name] = wide
            except OverflowError:
                self._too_large([token(i) for i in range(n)], j, typ, block, first_line)
            except ValueError:
                self._bad_token([token(i) for i in range(n)], j, typ, block, first_line)
        return records

    def _shapes(self, col, block, first_line):
        pos = np.searchsorted(self.sorted_names, col)
        pos = np.minimum(pos, len(self.sorted_names) - 1)
        bad = self.sorted_names[pos] != col
        if bad.any():
            i = int(np.argmax(bad))
            raise StrokeError("shape", f"line {self._line_of(block, first_line, i)}: brush "
                                       f"{col[i].decode(errors='replace')!r} is not in the brush table "
                                       f"({', '.join(self.header.brush_names)})", self.name)
        return self.order[pos]

    def _too_large(self, tokens, j, typ, block, first_line):
        """The first integer token of column ``j`` that its type cannot hold, as a 'value' error."""
        name = self.header.columns[j][0]
        info = np.iinfo(TYPES[typ])
        for i, token in enumerate(tokens):
            try:
                fits = info.min <= int(token) <= info.max
            except ValueError:
                continue
            if not fits:
                raise StrokeError("value", f"line {self._line_of(block, first_line, i)}: {name} = "
                                           f"{shown(int(token))} does not fit {typ}", self.name)
        self._bad_token(tokens, j, typ, block, first_line)

    def _bad_token(self, tokens, j, typ, block, first_line):
        name = self.header.columns[j][0]
        conv = float if typ in FLOAT_TYPES else int
        for i, token in enumerate(tokens):
            try:
                conv(token)
            except ValueError:
                kind = "a number" if typ in FLOAT_TYPES else "an integer"
                raise StrokeError("syntax", f"line {self._line_of(block, first_line, i)}: {name} = "
                                            f"{token.decode(errors='replace')!r} is not {kind}", self.name) from None
        raise StrokeError("syntax", f"column {name}: a value cannot be read as {typ}", self.name)

    def _line_of(self, block, first_line, i):
        """Line number of the i-th non-blank data line of ``block``."""
        k = -1
        for lineno, line in enumerate(block.split(b"\n"), first_line):
            if line.strip():
                k += 1
                if k == i:
                    return lineno
        return first_line


def _frames(src, first_line: int):
    """Yield ``(data, lineno)``: blocks of whole data lines and the number of
    their first line; return ``(declared count or None, lineno)`` at ``#end``."""
    lineno = first_line + 1
    while True:
        block = src.read_block(BLOCK)
        if not block:
            raise StrokeError("truncated", f"line {lineno}: stream ends without '#end': was it cut or its "
                                           "writer killed?", src.name)
        end = None
        # a '#' line ends the data: find the first one
        if block.startswith(b"#"):
            end = 0
        else:
            k = block.find(b"\n#")
            if k >= 0:
                end = k + 1
        if end is not None:
            data, rest = block[:end], block[end:]
        else:
            cut = block.rfind(b"\n") + 1
            if cut == 0:
                src.unread(_whole_line(src, block, lineno))
                continue
            data, rest = block[:cut], block[cut:]
        if len(data) > MAX_LINE:
            _check_line_lengths(data, lineno, src.name)
        if data:
            yield data, lineno
            lineno += data.count(b"\n")
        src.unread(rest)
        if end is not None:
            line = src.readline(MAX_LINE)
            if not line.endswith(b"\n"):
                raise StrokeError("truncated", f"line {lineno}: stream ends inside the line after the data "
                                               "(no complete '#end')", src.name)
            m = _END_RE.match(line.rstrip(b"\n"))
            if not m:
                raise StrokeError("syntax", f"line {lineno}: {line[:40].decode(errors='replace').rstrip()!r}: "
                                            "only '#end' may follow the data", src.name)
            return (None if m.group(1) is None else int(m.group(1))), lineno


def _whole_line(src, block: bytes, lineno: int) -> bytes:
    """``block`` (no LF in it) and what follows up to a piece with an LF, joined once: a long line that arrives
    a few bytes at a time costs its length, not its square."""
    pieces, size = [block], len(block)
    while True:
        if size > MAX_LINE:
            raise StrokeError("limit", f"line {lineno} is longer than {MAX_LINE} bytes: not a line of strokes",
                              src.name)
        more = src.read_block(BLOCK)
        if not more:
            raise StrokeError("truncated", f"line {lineno}: stream ends inside a line (no '#end')", src.name)
        pieces.append(more)
        size += len(more)
        if b"\n" in more:
            return b"".join(pieces)


def _check_line_lengths(data: bytes, lineno: int, name) -> None:
    """Refuse a line of more than MAX_LINE bytes before its LF (spec 7) in a block of whole lines."""
    ends = np.flatnonzero(np.frombuffer(data, np.uint8) == 10)
    lengths = np.diff(np.concatenate([[-1], ends])) - 1
    if lengths.size and lengths.max() > MAX_LINE:
        k = int(np.argmax(lengths > MAX_LINE))
        raise StrokeError("limit", f"line {lineno + k} is longer than {MAX_LINE} bytes: not a line of strokes",
                          name)


#: Blocks parsed at once: numpy releases the GIL in its loops, so two threads
#: use both cores of a small machine.
PARSE_THREADS = max(1, min(2, os.cpu_count() or 1))


def _result(future, offset: int):
    try:
        return future.result()
    except StrokeError as exc:
        if exc.stroke is not None:
            exc.stroke += offset  # the worker counted from its block's first stroke
        raise


def iter_chunks(src, header: Header, first_line: int, *, validate: bool = True):
    """Yield record arrays of one text member, then check its ``#end`` line.

    Blocks are framed in order by this thread and parsed by a small pool;
    results and errors come back in stream order.
    """
    parser = _DataParser(header, src.name)

    def parse(data, lineno, first):
        records = parser.parse(data, lineno)
        if validate:
            try:
                check_values(records, header, 0, starts_stream=first)
            except StrokeError as exc:
                line = parser._line_of(data, lineno, exc.stroke)
                raise StrokeError(exc.code, f"line {line}: {exc.message.split(': ', 1)[1]}", src.name,
                                  stroke=exc.stroke) from None
        return records

    frames = _frames(src, first_line)
    total = 0
    pending = collections.deque()
    ending = framing_error = None
    blocks = 0
    from concurrent.futures import ThreadPoolExecutor  # (here: 6 ms of start-up, with logging, for big files)

    with ThreadPoolExecutor(max_workers=PARSE_THREADS) as pool:
        while True:
            try:
                data, lineno = next(frames)
            except StopIteration as stop:
                ending = stop.value
                break
            except StrokeError as exc:
                framing_error = exc  # reported after the blocks before it, in stream order
                break
            pending.append(pool.submit(parse, data, lineno, not blocks))
            blocks += 1
            while len(pending) > PARSE_THREADS:
                records = _result(pending.popleft(), total)
                total += len(records)
                if len(records):
                    yield records
        while pending:
            records = _result(pending.popleft(), total)
            total += len(records)
            if len(records):
                yield records
    if framing_error is not None:
        raise framing_error
    declared, lineno = ending
    if declared is not None and declared != total:
        raise StrokeError("count", f"line {lineno}: '#end {declared}' but the stream holds {total} strokes "
                                   "(write a bare '#end' after filtering lines by hand)", src.name)
