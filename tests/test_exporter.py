"""strokes-export: Geometrize's JSON, read back by strokes-import to the same shapes; SVG."""

import json

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import ROOT

from strokefmt import Painting, decode
from strokefmt.render import render
from strokefmt_tools.exporter import main as export_main
from strokefmt_tools.importer import main as import_main

DATA = ROOT / "tests" / "data" / "interop"


def test_geometrize_json_round_trips_through_import(tmp_path):
    strokes = tmp_path / "p.strokes"
    assert CliRunner().invoke(import_main, [str(DATA / "geometrize.json"), "--canvas", "200x100", "-o",
                                            str(strokes)]).exit_code == 0
    out = tmp_path / "shapes.json"
    result = CliRunner().invoke(export_main, [str(strokes), "-o", str(out)])
    assert result.exit_code == 0, result.stderr
    doc = json.loads(out.read_text())
    types = [e["type"] for e in doc["shapes"]]
    # rect -> rotated rectangle; triangle; ellipses -> rotated ellipses; circle; line, Bezier, polyline -> polylines
    assert types == [2, 4, 16, 16, 32, 256, 256, 256]
    assert "left out" not in result.stderr
    back = tmp_path / "back.strokes"
    assert CliRunner().invoke(import_main, [str(out), "--canvas", "200x100", "-o", str(back)]).exit_code == 0
    a, b = decode(strokes.read_bytes()), decode(back.read_bytes())
    pa, pb = Painting(*a), Painting(*b)
    pa.header.background = pb.header.background  # the JSON has no background
    diff = np.abs(render(pa, 200, 100) - render(pb, 200, 100))
    assert diff.mean() < 0.002  # colours rounded to 8 bits, the curve as a polyline of its points


def test_brushes_geometrize_lacks_are_left_out_and_counted(tmp_path):
    from conftest import make_painting

    from strokefmt import encode
    p = make_painting(10, seed=3)
    p.strokes["shape"] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]  # circle ellipse rect line points polygon curve cone...
    path = tmp_path / "p.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(export_main, [str(path), "-o", str(tmp_path / "s.json")])
    assert result.exit_code == 0
    assert "7 strokes of brushes Geometrize has no shape for were left out" in result.stderr
    assert len(json.loads((tmp_path / "s.json").read_text())["shapes"]) == 3


def test_svg_and_bad_names(tmp_path):
    strokes = tmp_path / "p.strokes"
    CliRunner().invoke(import_main, [str(DATA / "primitive.svg"), "-o", str(strokes)])
    result = CliRunner().invoke(export_main, [str(strokes), "-o", str(tmp_path / "p.svg")])
    assert result.exit_code == 0
    svg = (tmp_path / "p.svg").read_text()
    assert svg.count("<polygon") == 2 and svg.count("<path") == 1
    bad = CliRunner().invoke(export_main, [str(strokes), "-o", str(tmp_path / "p.txt")])
    assert bad.exit_code == 2 and "--to" in bad.stderr


@pytest.mark.parametrize("colorspace", ["lab"])
def test_geometrize_needs_srgb(tmp_path, colorspace):
    from conftest import make_painting

    from strokefmt import encode
    p = make_painting(3, colorspace=colorspace)
    p.strokes["r"] = 50
    p.strokes["g"] = p.strokes["b"] = 0
    path = tmp_path / "p.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(export_main, [str(path), "-o", str(tmp_path / "s.json")])
    assert result.exit_code == 2 and "sRGB" in result.stderr


def test_a_four_cornered_polygon_goes_to_geometrize_as_two_triangles(tmp_path):
    """strokes-relax's polygons: one that does not cross itself becomes the two triangles either side of its
    diagonal, and renders as it did (to the rim of the shared edge); a crossed one is left out and counted."""
    from strokefmt import encode
    from strokefmt.interop import shapes
    colour = dict(r=0.2, g=0.4, b=0.8, a=1.0)
    simple = shapes.polygon([(20, 20), (150, 30), (170, 90), (40, 80)], colour)
    crossed = shapes.polygon([(20, 20), (150, 80), (150, 20), (20, 80)], colour)
    p = shapes.to_painting(simple + crossed, 200, 100)
    path = tmp_path / "p.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    out = tmp_path / "s.json"
    result = CliRunner().invoke(export_main, [str(path), "-o", str(out)])
    assert result.exit_code == 0 and "1 strokes of brushes Geometrize has no shape for were left out" in result.stderr
    assert [e["type"] for e in json.loads(out.read_text())["shapes"]] == [4, 4]
    back = tmp_path / "back.strokes"
    assert CliRunner().invoke(import_main, [str(out), "--canvas", "200x100", "-o", str(back)]).exit_code == 0
    one = shapes.to_painting(simple, 200, 100)
    pb = Painting(*decode(back.read_bytes()))
    pb.header.background = one.header.background
    diff = np.abs(render(one, 200, 100, blend="srgb") - render(pb, 200, 100, blend="srgb"))
    assert diff.mean() < 0.002
