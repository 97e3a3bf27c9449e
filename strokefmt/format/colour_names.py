"""Colours written by people: CSS names, hex, or numbers in 0..1 (one parser for every colour option).

Accepted forms, all read as sRGB with straight alpha:

- a CSS Color Module Level 4 name (``white``, ``rebeccapurple``, ``transparent``), in any case;
- ``#rgb``, ``#rgba``, ``#rrggbb``, ``#rrggbbaa`` (the ``#`` may be left out of the last two);
- three or four numbers in 0..1 separated by commas or spaces (``0.2,0.4,0.6`` or ``1 1 1 0.5``);
- one number in 0..1, a grey.

Numbers out of 0..1 are refused rather than guessed at: ``255,0,255`` is
not read as 8-bit values (write ``#ff00ff``).  No numpy here: the plumbing
tools import this at start-up.
"""

from __future__ import annotations

import math
import re

#: CSS Color Module Level 4 named colours (sRGB hex).
CSS_NAMES = {
    "aliceblue": "f0f8ff", "antiquewhite": "faebd7", "aqua": "00ffff", "aquamarine": "7fffd4", "azure": "f0ffff",
    "beige": "f5f5dc", "bisque": "ffe4c4", "black": "000000", "blanchedalmond": "ffebcd", "blue": "0000ff",
    "blueviolet": "8a2be2", "brown": "a52a2a", "burlywood": "deb887", "cadetblue": "5f9ea0", "chartreuse": "7fff00",
    "chocolate": "d2691e", "coral": "ff7f50", "cornflowerblue": "6495ed", "cornsilk": "fff8dc", "crimson": "dc143c",
    "cyan": "00ffff", "darkblue": "00008b", "darkcyan": "008b8b", "darkgoldenrod": "b8860b", "darkgray": "a9a9a9",
    "darkgreen": "006400", "darkgrey": "a9a9a9", "darkkhaki": "bdb76b", "darkmagenta": "8b008b",
    "darkolivegreen": "556b2f", "darkorange": "ff8c00", "darkorchid": "9932cc", "darkred": "8b0000",
    "darksalmon": "e9967a", "darkseagreen": "8fbc8f", "darkslateblue": "483d8b", "darkslategray": "2f4f4f",
    "darkslategrey": "2f4f4f", "darkturquoise": "00ced1", "darkviolet": "9400d3", "deeppink": "ff1493",
    "deepskyblue": "00bfff", "dimgray": "696969", "dimgrey": "696969", "dodgerblue": "1e90ff",
    "firebrick": "b22222", "floralwhite": "fffaf0", "forestgreen": "228b22", "fuchsia": "ff00ff",
    "gainsboro": "dcdcdc", "ghostwhite": "f8f8ff", "gold": "ffd700", "goldenrod": "daa520", "gray": "808080",
    "green": "008000", "greenyellow": "adff2f", "grey": "808080", "honeydew": "f0fff0", "hotpink": "ff69b4",
    "indianred": "cd5c5c", "indigo": "4b0082", "ivory": "fffff0", "khaki": "f0e68c", "lavender": "e6e6fa",
    "lavenderblush": "fff0f5", "lawngreen": "7cfc00", "lemonchiffon": "fffacd", "lightblue": "add8e6",
    "lightcoral": "f08080", "lightcyan": "e0ffff", "lightgoldenrodyellow": "fafad2", "lightgray": "d3d3d3",
    "lightgreen": "90ee90", "lightgrey": "d3d3d3", "lightpink": "ffb6c1", "lightsalmon": "ffa07a",
    "lightseagreen": "20b2aa", "lightskyblue": "87cefa", "lightslategray": "778899", "lightslategrey": "778899",
    "lightsteelblue": "b0c4de", "lightyellow": "ffffe0", "lime": "00ff00", "limegreen": "32cd32", "linen": "faf0e6",
    "magenta": "ff00ff", "maroon": "800000", "mediumaquamarine": "66cdaa", "mediumblue": "0000cd",
    "mediumorchid": "ba55d3", "mediumpurple": "9370db", "mediumseagreen": "3cb371", "mediumslateblue": "7b68ee",
    "mediumspringgreen": "00fa9a", "mediumturquoise": "48d1cc", "mediumvioletred": "c71585",
    "midnightblue": "191970", "mintcream": "f5fffa", "mistyrose": "ffe4e1", "moccasin": "ffe4b5",
    "navajowhite": "ffdead", "navy": "000080", "oldlace": "fdf5e6", "olive": "808000", "olivedrab": "6b8e23",
    "orange": "ffa500", "orangered": "ff4500", "orchid": "da70d6", "palegoldenrod": "eee8aa", "palegreen": "98fb98",
    "paleturquoise": "afeeee", "palevioletred": "db7093", "papayawhip": "ffefd5", "peachpuff": "ffdab9",
    "peru": "cd853f", "pink": "ffc0cb", "plum": "dda0dd", "powderblue": "b0e0e6", "purple": "800080",
    "rebeccapurple": "663399", "red": "ff0000", "rosybrown": "bc8f8f", "royalblue": "4169e1",
    "saddlebrown": "8b4513", "salmon": "fa8072", "sandybrown": "f4a460", "seagreen": "2e8b57", "seashell": "fff5ee",
    "sienna": "a0522d", "silver": "c0c0c0", "skyblue": "87ceeb", "slateblue": "6a5acd", "slategray": "708090",
    "slategrey": "708090", "snow": "fffafa", "springgreen": "00ff7f", "steelblue": "4682b4", "tan": "d2b48c",
    "teal": "008080", "thistle": "d8bfd8", "tomato": "ff6347", "turquoise": "40e0d0", "violet": "ee82ee",
    "wheat": "f5deb3", "white": "ffffff", "whitesmoke": "f5f5f5", "yellow": "ffff00", "yellowgreen": "9acd32",
}

_HEX = re.compile(r"#?([0-9a-fA-F]{3,4}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})")


def parse_colour(text: str) -> tuple[float, float, float, float]:
    """Return ``(r, g, b, a)`` in 0..1 for a colour as people write it.

    Raises
    ------
    ValueError
        With a message saying which forms are accepted, for anything else.

    Examples
    --------
    >>> parse_colour("white")
    (1.0, 1.0, 1.0, 1.0)
    >>> parse_colour("#ff000080")
    (1.0, 0.0, 0.0, 0.5019607843137255)
    >>> parse_colour("0.2,0.4,0.6")
    (0.2, 0.4, 0.6, 1.0)
    """
    value = text.strip()
    name = value.lower()
    if name == "transparent":
        return (0.0, 0.0, 0.0, 0.0)
    if name in CSS_NAMES:
        return _from_hex(CSS_NAMES[name])
    match = _HEX.fullmatch(value)
    if match and (value.startswith("#") or len(match.group(1)) in (6, 8)):
        return _from_hex(match.group(1))
    return _from_numbers(value)


def _from_hex(digits: str) -> tuple[float, float, float, float]:
    if len(digits) in (3, 4):
        digits = "".join(c * 2 for c in digits)
    if len(digits) == 6:
        digits += "ff"
    return tuple(int(digits[i:i + 2], 16) / 255.0 for i in range(0, 8, 2))


def _from_numbers(value: str) -> tuple[float, float, float, float]:
    parts = [p for p in re.split(r"[,\s]+", value) if p]
    try:
        numbers = [float(p) for p in parts]
    except ValueError:
        numbers = []
    if len(numbers) not in (1, 3, 4):
        raise ValueError(f"{value!r} is not a colour: give a CSS name (white), #rrggbb[aa], or 3 or 4 numbers "
                         "in 0..1 (0.2,0.4,0.6[,1])")
    bad = [p for p, v in zip(parts, numbers) if not (math.isfinite(v) and 0.0 <= v <= 1.0)]
    if bad:
        raise ValueError(f"{value!r}: {bad[0]} is outside 0..1 (colour numbers are fractions; "
                         "for 8-bit values write #rrggbb)")
    if len(numbers) == 1:
        numbers = numbers * 3
    if len(numbers) == 3:
        numbers.append(1.0)
    return tuple(numbers)
