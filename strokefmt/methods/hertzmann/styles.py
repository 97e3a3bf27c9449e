"""The parameters of Hertzmann's painter and the four styles of the paper's section 4.

References
----------
Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 4
("Rendering Styles") and its parameter list (section 3.3).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace


@dataclass(frozen=True)
class Style:
    """One painting style: every parameter of the algorithm.

    Attributes
    ----------
    threshold : float
        T, the approximation threshold: a grid cell is painted when its mean colour distance (RGB, 0..255)
        between canvas and reference exceeds it.
    radii : tuple of float
        R_1 > ... > R_n, the brush radii in photo pixels, one layer each.
    curvature : float
        f_c, the curvature filter: 1 follows the gradient's normal, 0 goes straight on.
    blur : float
        f_sigma: the reference of radius R is the photo blurred by a Gaussian of f_sigma R.
    opacity : float
        alpha, the strokes' opacity.
    grid : float
        f_g: the grid spacing is f_g R.
    min_length, max_length : int
        Control points a stroke has at least (before the colour test may end it) and at most, after the first.
    jitter_hue, jitter_saturation, jitter_value, jitter_red, jitter_green, jitter_blue : float
        j_h, j_s, j_v, j_r, j_g, j_b: random amounts added to a stroke's colour (uniform within +-j/2 of the
        component's range).

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, sections 3.3 and 4.
    """

    threshold: float = 100.0
    radii: tuple = (8.0, 4.0, 2.0)
    curvature: float = 1.0
    blur: float = 0.5
    opacity: float = 1.0
    grid: float = 1.0
    min_length: int = 4
    max_length: int = 16
    jitter_hue: float = 0.0
    jitter_saturation: float = 0.0
    jitter_value: float = 0.0
    jitter_red: float = 0.0
    jitter_green: float = 0.0
    jitter_blue: float = 0.0

    def with_changes(self, **changes) -> "Style":
        """This style with the parameters given (None: keep this style's).

        References
        ----------
        Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 3.3.
        """
        return replace(self, **{k: v for k, v in changes.items() if v is not None})


#: The paper's four styles (section 4), with its parameter values.
STYLES = {
    "impressionist": Style(),
    "expressionist": Style(threshold=50, curvature=0.25, opacity=0.7, min_length=10, jitter_value=0.5),
    "colorist-wash": Style(threshold=200, opacity=0.5, jitter_red=0.3, jitter_green=0.3, jitter_blue=0.3),
    "pointillist": Style(radii=(4.0, 2.0), grid=0.5, min_length=0, max_length=0, jitter_value=1.0,
                         jitter_hue=0.3),
}

PARAMETERS = tuple(f.name for f in fields(Style))
