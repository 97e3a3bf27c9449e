"""strokes-info: what a stroke stream holds."""

import json

import click

from strokefmt.cli import input_argument, open_reader, tool

NAME = "strokes-info"


@tool(NAME, examples="""
strokes-info painting.strokes
strokes-info --json painting.strokes | jq .count
strokes-info --validate painting.strokes && echo valid
""")
@input_argument
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object: version, encoding, canvas, count, columns (name -> type), stats, ...")
@click.option("--validate", is_flag=True, help="Only check the stream: print 'FILE: ok' or the problem; "
                                                "exit 1 on any problem.")
def main(input, as_json, validate):
    """Print the header of FILE (stdin by default), its stroke count and the
    range of every column.

    The whole stream is read and checked; a problem anywhere is an error.
    """
    from strokefmt.ops.stats import ColumnStats

    reader = open_reader(input)
    stats = ColumnStats(reader.header)
    for chunk in reader:
        stats.add(chunk)
    h = reader.header
    if validate:
        click.echo(f"{reader.name}: ok ({stats.count} strokes, format {1}.{h.minor} {reader.encoding})")
        return
    info = {
        "file": reader.name,
        "version": f"1.{h.minor}",
        "encoding": reader.encoding,
        "members": reader.members,
        "canvas": {"width": h.width, "height": h.height, "units": h.units},
        "colorspace": h.colorspace,
        "background": list(h.background),
        "count": stats.count,
        "records": stats.records,
        "columns": dict(h.columns),
        "brushes": [b.to_json() for b in h.brushes],
        "brush_counts": stats.brush_counts(),
        "stats": stats.summary(),
        "meta": h.meta,
        "history": h.history,
    }
    if h.extra:
        info["extra"] = h.extra
    if as_json:
        click.echo(json.dumps(info, indent=2, ensure_ascii=False))
        return
    click.echo(_human(info))


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


#: Brush names shown on the human-readable brushes line; --json lists them all.
SHOWN_BRUSHES = 12


def _brush_list(names) -> str:
    """The brush table on one line: all names when few, else the first ones and how many more."""
    if len(names) <= SHOWN_BRUSHES:
        return " ".join(names)
    return f"{' '.join(names[:SHOWN_BRUSHES - 2])} ... and {len(names) - SHOWN_BRUSHES + 2} more " \
           f"({len(names)} in all; --json lists them)"


def _human(info) -> str:
    c = info["canvas"]
    used = {k: v for k, v in info["brush_counts"].items() if v}
    lines = [
        f"{info['file']}: strokefmt {info['version']} {info['encoding']}, {info['count']} strokes"
        + (f" ({info['records']} records: path strokes)" if info["records"] != info["count"] else "")
        + (f" in {info['members']} members" if info["members"] > 1 else ""),
        f"canvas      {_fmt(c['width'])} x {_fmt(c['height'])} {c['units']}",
        f"colorspace  {info['colorspace']}",
        f"background  {' '.join(_fmt(v) for v in info['background'])}",
        f"brushes     {_brush_list([b['name'] for b in info['brushes']])}",
        f"used        {', '.join(f'{k} {v}' for k, v in used.items()) or '-'}",
    ]
    for key, value in info["meta"].items():
        lines.append(f"meta        {key} = {json.dumps(value, ensure_ascii=False)}")
    for i, entry in enumerate(info["history"], 1):
        lines.append(f"history {i:<3} {entry}")
    lines.append("")
    lines.append(f"{'column':<12}{'type':<6}{'min':>14}{'max':>14}{'mean':>14}")
    for name, typ in info["columns"].items():
        s = info["stats"][name]
        lines.append(f"{name:<12}{typ:<6}{_fmt(s['min']):>14}{_fmt(s['max']):>14}{_fmt(s['mean']):>14}")
    return "\n".join(lines)
