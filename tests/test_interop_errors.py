"""The interop readers' refusals, each by its exact code, message and file: a user fixes a file from the one line
strokes-import prints, so a wrong code, a garbled message or a lost file name is a defect (make mutate found the
readers' error paths checked only by "it fails").  Every branch that refuses a file is here once."""

import io

import numpy as np
import pytest
from conftest import refusal

from strokefmt.interop.geometrize_json import read_geometrize_json
from strokefmt.interop.image_painter import read_image_painter_json
from strokefmt.interop.neural import read_actions, read_snp
from strokefmt.interop.svg_in import read_svg


def _npy(array) -> bytes:
    out = io.BytesIO()
    np.save(out, array)
    return out.getvalue()


def _npz(**arrays) -> bytes:
    out = io.BytesIO()
    np.savez(out, **arrays)
    return out.getvalue()


def refused_so(read, data: bytes, name: str, code: str, message: str) -> None:
    """``read`` refuses ``data`` with ``code`` and ``message`` naming ``name`` (a message ending in ': ' is the
    start of one that goes on with another library's words)."""
    got_code, got_message, source = refusal(read, data, name)
    assert (got_code, source) == (code, name)
    assert got_message.startswith(message) if message.endswith(": ") else got_message == message


def _svg(body: str, canvas='width="10" height="10"') -> bytes:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {canvas}>{body}</svg>'.encode()


RECT = '{"type": 1, "data": [0, 0, 4, 4], "color": [0, 0, 0, 255]}'
GEOMETRIZE = [
    ('{"shapes": 3}', "syntax", 'expected {"shapes": [...]} or a list of shapes'),
    ('"shapes"', "syntax", 'expected {"shapes": [...]} or a list of shapes'),
    ("[3]", "syntax", 'shape 0: a shape is {"type": T, "data": [...], "color": [r, g, b, a]}'),
    (f'[{RECT}, {{"type": 1, "data": [0, 0, 4], "color": [0, 0, 0, 255]}}]', "value",
     "shape 1: a rectangle has 4 data values, not 3"),
    ('[{"type": 1, "data": [0, 0, 4, 4], "color": [0, 0, 255]}]', "value",
     "shape 0: color has 3 values, not r, g, b, a"),
    ('[{"type": 1, "data": [0, 0, 4, 4], "color": [0, 0, 256, 255]}]', "value",
     "shape 0: color [0, 0, 256, 255]: each value must be in 0..255"),
    ('[{"type": 1, "data": [0, 0, 4, 1e39], "color": [0, 0, 0, 255]}]', "value",
     "shape 0: data 1e+39: beyond a 32-bit float's range"),
    ('[{"type": 1, "data": [0, 0, 4, "4"], "color": [0, 0, 0, 255]}]', "value",
     "shape 0: data and color must be finite numbers"),
    ('[{"type": 9, "data": [1, 2, 3], "color": [0, 0, 0, 255]}]', "value",
     "shape 0: shape type 9 is not one of Geometrize's"),
    ('[{"type": 64, "data": [1, 2, 3], "color": [0, 0, 0, 255]}]', "value", "shape 0: a line has 4 data values, not 3"),
    ('[{"type": 256, "data": [1, 2, 3], "color": [0, 0, 0, 255]}]', "value",
     "shape 0: a polyline needs an even number of coordinates, two points at least"),
]


@pytest.mark.parametrize("text,code,message", GEOMETRIZE)
def test_geometrize_json_refusals(text, code, message):
    refused_so(read_geometrize_json, text.encode(), "in.json", code, message)


def test_geometrize_json_that_is_not_json():
    refused_so(read_geometrize_json, b"\xff{", "in.json", "syntax",
               "not JSON: 'utf-8' codec can't decode byte 0xff in position 0: ")


ROW = "[0, 0, 2, 3, 0, 1, 0.5, 0.5, 0.5]"
IMAGE_PAINTER = [
    ("[1, 2]", "syntax", "expected Image Painter's {\"shape\": [h, w, c], \"bg\": [...], \"Q\": [...]}"),
    ('{"shape": [8, 8, 3]}', "syntax", "expected Image Painter's {\"shape\": [h, w, c], \"bg\": [...], \"Q\": [...]}"),
    ('{"Q": []}', "syntax", "expected Image Painter's {\"shape\": [h, w, c], \"bg\": [...], \"Q\": [...]}"),
    ('{"shape": [8, 0, 3], "Q": []}', "value", "shape [8, 0, 3] is not [height, width, channels] of whole numbers in 1..1000000"),
    ('{"shape": [8], "Q": []}', "value", "shape [8] is not [height, width, channels] of whole numbers in 1..1000000"),
    ('{"shape": [8, 1000001, 3], "Q": []}', "value",
     "shape [8, 1000001, 3] is not [height, width, channels] of whole numbers in 1..1000000"),
    ('{"shape": [8, 8, 3], "Q": 5}', "syntax", "Q is not a list of strokes"),
    (f'{{"shape": [8, 8, 3], "Q": [{ROW}, [0, 0, 2]]}}', "value",
     "stroke 1: [0, 0, 2] is not 9 finite numbers [x, y, sx, sy, theta, alpha, r, g, b]"),
    (f'{{"shape": [8, 8, 3], "Q": [{ROW}, [0, 0, 2, 3, 0, 1, 0.5, 0.5, true]]}}', "value",
     "stroke 1: [0, 0, 2, 3, 0, 1, 0.5, 0.5, True] is not 9 finite numbers [x, y, sx, sy, theta, alpha, r, g, b]"),
    (f'{{"shape": [8, 8, 3], "Q": [{ROW}, [0, 0, 2, 0, 0, 1, 0.5, 0.5, 0.5]]}}', "value",
     "stroke 1: sx and sy must be above 0"),
    (f'{{"shape": [8, 8, 3], "bg": [1, 1], "Q": [{ROW}]}}', "value", "bg [1, 1] is not [r, g, b]"),
]


@pytest.mark.parametrize("text,code,message", IMAGE_PAINTER)
def test_image_painter_json_refusals(text, code, message):
    refused_so(read_image_painter_json, text.encode(), "in.json", code, message)


SVG = [
    (b"<svg", "syntax", "not an SVG document: unclosed token: line 1, column 0"),
    (b"<g/>", "syntax", "the root element is <g>, not <svg>"),
    (_svg("", 'width="10"'), "value", "<svg> has no height"),
    (_svg("", 'width="0" height="10"'), "value", "canvas 0.0 x 10.0: both sides must be positive"),
    (_svg("", 'viewBox="0 0 10"'), "value", "viewBox: '0 0 10' is not 4 finite numbers"),
    (_svg('<rect width="2" height="2" fill="#000" transform="rotate(1 2)"/>'), "value",
     "transform rotate(1 2): wrong number of values"),
    (_svg('<rect width="2" height="2" fill="plaid"/>'), "value", "fill 'plaid': expected #rrggbb, rgb(r,g,b) or a CSS name"),
    (_svg('<rect width="2" height="2" fill="rgb(1,2)"/>'), "value", "fill: '1,2' is not 3 finite numbers"),
    (_svg('<rect width="2" height="2" fill="#000" fill-opacity="x"/>'), "value", "fill-opacity: 'x' is not a finite number"),
    (_svg('<circle cx="2" fill="#000"/>'), "value", "<circle> has no r"),
    (_svg('<rect width="2px" height="two" fill="#000"/>'), "value", "<rect> height: 'two' is not a finite number"),
    (_svg('<polygon points="1 2 3" fill="#000"/>'), "value",
     "<polygon> points: an even number of coordinates, two points at least"),
    (_svg('<path d="M 1 2 L 3 4" stroke="#000"/>'), "value",
     "<path d='M 1 2 L 3 4'>: only 'M x y Q cx cy x y' (a quadratic Bezier) is read"),
    (_svg('<path d="M 1 2 Q 3 4 5" stroke="#000"/>'), "value", "<path> d: 'M 1 2 Q 3 4 5' is not 6 finite numbers"),
    (_svg("<g>" * 257 + "</g>" * 257), "limit", "groups nested more than 256 deep"),
]


@pytest.mark.parametrize("data,code,message", SVG)
def test_svg_refusals(data, code, message):
    refused_so(read_svg, data, "in.svg", code, message)


def test_svg_nested_to_the_limit_is_read():
    painting = read_svg(_svg("<g>" * 256 + '<rect width="2" height="2" fill="#000"/>' + "</g>" * 256), "in.svg")
    assert len(painting.strokes) == 1


ACTIONS = [
    (b"\x93NUMPY\x01\x00\x02\x00{}", "syntax", "not a .npy array: "),
    (_npy(np.zeros((2, 12))), "value", "an array of shape (n, 13) floats is needed, not (2, 12) float64"),
    (_npy(np.zeros((2, 13), np.int32)), "value", "an array of shape (n, 13) floats is needed, not (2, 13) int32"),
    (_npy(np.zeros(13)), "value", "an array of shape (n, 13) floats is needed, not (13,) float64"),
    (_npy(np.zeros((2, 13)))[:-8], "corrupt", "the array is shorter than its header says"),
    (_npy(np.full((1, 13), np.nan)), "value", "the actions must be finite numbers"),
    (b"0 " * 13 + b"\n1 2\n", "value", "stroke 1: 2 numbers, not 13"),
    (b"0 " * 12 + b"x\n", "syntax", "not a list of numbers: could not convert string to float: 'x'"),
    (b"0 " * 12 + b"inf\n", "value", "the actions must be finite numbers"),
]


@pytest.mark.parametrize("data,code,message", ACTIONS)
def test_learning_to_paint_refusals(data, code, message):
    refused_so(read_actions, data, "a.npy", code, message)


def test_learning_to_paint_text_keeps_its_numbers_and_clips_a_little_beyond():
    actions = read_actions(b"# comment\n" + b"0.5, " * 12 + b"1.25\n\n", "a.txt")
    assert actions.shape == (1, 13) and actions[0, 0] == 0.5 and actions[0, 12] == 1.0


SNP = [
    (b"PK\x03\x04 not a zip", "syntax", "not an .npz archive: "),
    (_npz(x_ctt=np.zeros((1, 1, 5))), "value", "expected x_ctt, x_color and x_alpha arrays: "),
    (_npz(x_ctt=np.zeros((1, 2, 4)), x_color=np.zeros((1, 2, 6)), x_alpha=np.zeros((1, 2, 1))), "value",
     "shapes (2, 4), (2, 6), (2, 1) are none of the renderers oilpaintbrush, markerpen, rectangle"),
    (_npz(x_ctt=np.full((1, 2, 5), np.nan), x_color=np.zeros((1, 2, 6)), x_alpha=np.zeros((1, 2, 1))), "value",
     "the strokes must be finite numbers"),
]


@pytest.mark.parametrize("data,code,message", SNP)
def test_stylized_neural_painting_refusals(data, code, message):
    refused_so(read_snp, data, "s.npz", code, message)


def _brush(painting, i):
    return painting.header.brush_names[int(painting.strokes["shape"][i])]


def test_stylized_neural_paintings_marker_pen_by_hand():
    from strokefmt.interop.neural import stylized_neural_painting
    # a Bezier from (0.1, 0.2) to (0.9, 0.6) of a 200 x 100 canvas, pulled to x0 + (x2 - x0) 0.5, y0 + (y2 - y0)
    # 0.25 = (0.5, 0.3); radius 1 + 0.04 * 200 / 4 = 3, so 6 px wide; colour and alpha past 0..1 clipped
    ctt = np.array([[0.1, 0.2, 0.5, 0.25, 0.9, 0.6, 0.04, 0.0]])
    p = stylized_neural_painting(ctt, np.array([[0.2, 1.4, 0.6]]), np.array([[1.5]]), "markerpen", 200, 100)
    s = p.strokes
    assert (s["x"][0], s["y"][0], s["x"][-1], s["y"][-1]) == pytest.approx((20, 20, 180, 60))
    middle = len(s) // 2  # t = 1/2: (p0 + 2 p1 + p2) / 4, p1 = (100, 30)
    assert (s["x"][middle], s["y"][middle]) == pytest.approx(((20 + 2 * 100 + 180) / 4, (20 + 2 * 30 + 60) / 4))
    assert s["size"] == pytest.approx(6) and _brush(p, 0) == "circle" and list(s["vertex"][:3]) == [0, 1, 2]
    assert (s["r"][0], s["g"][0], s["b"][0], s["a"][0]) == pytest.approx((0.2, 1.0, 0.6, 1.0))
    assert p.header.background == (0.0, 0.0, 0.0, 1.0)


def test_stylized_neural_paintings_rectangle_by_hand():
    from strokefmt.interop.neural import stylized_neural_painting
    # half sides 1 + 0.2 * 200 / 4 = 11 and 1 + 0.04 * 200 / 4 = 3, turned by pi / 6 counter-clockwise
    ctt = np.array([[0.25, 0.5, 0.2, 0.04, 1 / 6]])
    p = stylized_neural_painting(ctt, np.array([[0.1, 0.2, 0.3]]), np.array([[0.5]]), "rectangle", 200, 100)
    s = p.strokes[0]
    assert (s["x"], s["y"], s["size"], s["direction"]) == pytest.approx((50, 50, 22, 30))
    assert s["thinness"] == pytest.approx((1 - (3 / 11) ** 2) / (1 + (3 / 11) ** 2))
    assert (s["r"], s["g"], s["b"], s["a"], _brush(p, 0)) == pytest.approx((0.1, 0.2, 0.3, 0.5, "rect"))


def test_paint_transformers_strokes_by_hand():
    from strokefmt.interop.neural import paint_transformer
    # on 200 x 100: 0.1 x 0.6 of it is 20 x 60 px, taller than wide: a path along its height, turned pi / 2
    # clockwise as displayed, so it runs along x; 40 px between its ends, 20 wide
    p = paint_transformer(np.array([[0.5, 0.5, 0.1, 0.6, 0.5, 0.2, 0.4, 1.3]]), 200, 100)
    s = p.strokes
    assert len(s) == 2 and (s["x"][0], s["x"][1]) == pytest.approx((120, 80)) and s["y"] == pytest.approx(50)
    assert s["size"] == pytest.approx(20) and (s["r"][0], s["g"][0], s["b"][0], s["a"][0]) == pytest.approx((0.2, 0.4, 1, 1))
    wide = paint_transformer(np.array([[0.5, 0.5, 0.6, 0.1, 0.0, 0, 0, 0]]), 200, 100).strokes  # 120 x 10 px
    assert (wide["x"][0], wide["x"][1], wide["y"][0]) == pytest.approx((45, 155, 50))  # 55 px each side
    assert wide["size"] == pytest.approx(10)


@pytest.mark.parametrize("text, point, expected", [
    ("", (3, 4), (3, 4)),
    ("translate(10)", (3, 4), (13, 4)),
    ("translate(10, -2)", (3, 4), (13, 2)),
    ("scale(2)", (3, 4), (6, 8)),
    ("scale(2 -1)", (3, 4), (6, -4)),
    ("rotate(90)", (3, 4), (-4, 3)),  # SVG's rotate turns +x towards +y
    ("rotate(90 10 20)", (10, 21), (9, 20)),  # about (10, 20)
    ("skewX(45)", (3, 4), (7, 4)),
    ("skewY(45)", (3, 4), (3, 7)),
    ("matrix(1 2 3 4 5 6)", (1, 1), (9, 12)),
    ("translate(10 0) scale(2)", (3, 4), (16, 8)),  # the rightmost applies first
    ("scale(2) translate(10 0)", (3, 4), (26, 8)),
])
def test_svg_transforms_by_hand(text, point, expected):
    from strokefmt.interop.svg_in import apply, parse_transform
    assert apply(parse_transform(text), *point) == pytest.approx(expected)


def test_svg_vectors_turn_but_do_not_move():
    from strokefmt.interop.svg_in import parse_transform, vector
    assert vector(parse_transform("translate(5 5) rotate(90) scale(3)"), 1, 0) == pytest.approx((0, 3))


def _shape(kind, data, colour=(10, 20, 30, 255)):
    return {"type": kind, "data": list(data), "color": list(colour)}


BACKGROUND = _shape(1, (0, 0, 200, 100))


@pytest.mark.parametrize("entries, canvas", [
    ([], None), ([3], None), ([_shape(1, (0, 0, 200))], None),
    ([BACKGROUND, _shape(32, (50.5, 40.25, 3))], (200, 100)),  # the C++ front end's: the far corner as it is
    ([_shape(1, (0, 0, 199, 99)), _shape(4, (0, 0, 199, 50, 10, 99))], (200, 100)),  # a port's: w - 1 and h - 1
    ([_shape(1, (0, 0, 199, 99)), _shape(4, (0, 0, 150, 50, 10, 60))], (199, 99)),  # no shape reaches the corner
    ([_shape(2, (0, 0, 200, 100, 180)), _shape(32, (5.5, 5, 3))], (200, 100)),  # turned half a turn: still level
    ([_shape(2, (0, 0, 200, 100, 30))], None), ([_shape(1, (1, 0, 200, 100))], None),
    ([_shape(1, (0, 1, 200, 100))], None), ([_shape(1, (0, 0, 200, 100), (1, 2, 3, 254))], None),
    ([_shape(1, (0, 0, 0.5, 100))], None), ([{"type": 1, "data": [0, 0, 200, 100], "color": "red"}], None),
])
def test_geometrizes_canvas_from_its_background_by_hand(entries, canvas):
    from strokefmt.interop.geometrize_json import canvas_of
    assert canvas_of(entries) == canvas


def test_geometrize_json_without_a_background_takes_its_shapes_extent():
    import json
    p = read_geometrize_json(json.dumps([_shape(32, (40, 30, 5)), _shape(32, (10, 70, 4))]).encode(), "in.json")
    assert (p.header.width, p.header.height) == (45, 74)  # x + r and y + r at most (a circle's size is 2 r)


def test_image_painters_json_written_by_hand():
    import json

    from conftest import make_painting

    from strokefmt.interop.image_painter import write_image_painter_json
    p = make_painting(3, width=1.2, height=0.4, extra=("thinness",))
    p.strokes["shape"] = [p.header.brush_names.index(n) for n in ("rect", "line", "circle")]
    p.strokes["x"], p.strokes["y"], p.strokes["size"], p.strokes["direction"] = [0.5, 0, 0.75], [0.25, 0, 0.5], 2, 90
    p.strokes["thinness"] = [0.6, 0, 0.6]
    data, left_out = write_image_painter_json(p)
    doc = json.loads(data)
    # a canvas under 1 px is 1 px; x and y from its centre pixel, y up; sx and sy a quarter of length and width
    # (a rect of thinness 0.6 is half as wide as long; a circle is round); theta is the direction turned clockwise
    assert doc["shape"] == [1, 1, 3] and left_out == 1  # the line is not one of its shapes
    (x, y, sx, sy, theta, *_), (cx, cy, csx, csy, *_) = doc["Q"]
    assert (x, y, sx, sy, theta) == pytest.approx((0.0, 0.25, 0.5, 0.25, -np.pi / 2))
    assert (cx, cy, csx, csy) == pytest.approx((0.25, 0.0, 0.5, 0.5))
    lab = make_painting(2, colorspace="lab")
    assert refusal(write_image_painter_json, lab) == (
        "usage", "Image Painter's colours are sRGB; convert the lab painting first (strokes-cat --colorspace srgb)",
        None)
