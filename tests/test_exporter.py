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
    # the background; rect -> rotated rectangle; triangle; ellipses -> rotated ellipses; circle; line, Bezier,
    # polyline -> polylines
    assert types == [1, 2, 4, 16, 16, 32, 256, 256, 256]
    assert doc["shapes"][0]["data"] == [0, 0, 200, 100] and doc["shapes"][0]["color"][3] == 255
    assert "left out" not in result.stderr
    back = tmp_path / "back.strokes"
    assert CliRunner().invoke(import_main, [str(out), "--canvas", "200x100", "-o", str(back)]).exit_code == 0
    a, b = decode(strokes.read_bytes()), decode(back.read_bytes())
    pa, pb = Painting(*a), Painting(*b)
    assert len(pb.strokes) == len(pa.strokes)
    assert pb.header.background == pytest.approx(pa.header.background, abs=0.5 / 255)  # the first shape's colour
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
    assert len(json.loads((tmp_path / "s.json").read_text())["shapes"]) == 1 + 3  # the background, 3 shapes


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
    assert [e["type"] for e in json.loads(out.read_text())["shapes"]] == [1, 4, 4]
    back = tmp_path / "back.strokes"
    assert CliRunner().invoke(import_main, [str(out), "--canvas", "200x100", "-o", str(back)]).exit_code == 0
    one = shapes.to_painting(simple, 200, 100)
    pb = Painting(*decode(back.read_bytes()))
    pb.header.background = one.header.background
    diff = np.abs(render(one, 200, 100, blend="srgb") - render(pb, 200, 100, blend="srgb"))
    assert diff.mean() < 0.002


def test_a_geometrize_document_round_trips_with_every_shape(tmp_path):
    """Geometrize's C++ layout (issue 37): the background rectangle to (w, h), then its shapes; imported and
    exported again, the document has every shape (151 came back as 150), each with its data to 1e-4 and its
    colour; a shape at y = 256 on an image 256 wide is not taken for one that reaches the right edge."""
    shapes = [{"type": 1, "data": [0, 0, 256, 300], "color": [141, 105, 96, 255], "score": 0},
              {"type": 2, "data": [227, 256, 245, 276, 346], "color": [0, 0, 0, 128], "score": 0.1},
              {"type": 16, "data": [100, 120, 30, 12, 33], "color": [200, 30, 30, 128], "score": 0.1},
              {"type": 32, "data": [128, 150, 20], "color": [0, 0, 200, 128], "score": 0.1},
              {"type": 4, "data": [10, 20, 200, 40, 100, 299], "color": [9, 99, 199, 128], "score": 0.1}]
    (tmp_path / "g.json").write_text(json.dumps({"shapes": shapes}))
    strokes = tmp_path / "g.strokes"
    result = CliRunner().invoke(import_main, [str(tmp_path / "g.json"), "-o", str(strokes)])
    assert result.exit_code == 0, result.stderr
    h, s = decode(strokes.read_bytes())[:2]
    assert (h.width, h.height) == (256, 300) and len(s) == 6  # the triangle is a fill path of three records
    out = tmp_path / "back.json"
    result = CliRunner().invoke(export_main, [str(strokes), "-o", str(out)])
    assert result.exit_code == 0, result.stderr
    back = json.loads(out.read_text())["shapes"]
    assert [e["type"] for e in back] == [1, 2, 16, 32, 4]
    assert [e["color"] for e in back] == [e["color"] for e in shapes]
    assert back[0]["data"] == [0, 0, 256, 300]
    assert back[2]["data"][:4] == pytest.approx([100, 120, 30, 12], abs=1e-4)
    assert back[2]["data"][4] % 180 == pytest.approx(33, abs=1e-4)
    assert back[3]["data"] == pytest.approx([128, 150, 20], abs=1e-4)
    assert back[4]["data"] == pytest.approx(shapes[4]["data"], abs=1e-4)
    assert _corners(back[1]["data"]) == pytest.approx(_corners(shapes[1]["data"]), abs=1e-3)  # (its long side first)


def _corners(data):
    """A rotated rectangle's corners as Geometrize's rasterizer.cpp makes them (with pi, not its 3.141), sorted."""
    import math
    x1, y1, x2, y2, angle = data
    cx, cy, t = (x1 + x2) / 2, (y1 + y2) / 2, math.radians(angle)
    points = [((x - cx) * math.cos(t) - (y - cy) * math.sin(t) + cx, (x - cx) * math.sin(t) + (y - cy) * math.cos(t) + cy)
              for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2))]
    return [v for p in sorted(points) for v in p]
