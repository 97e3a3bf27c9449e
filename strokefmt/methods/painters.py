"""The painters' styles of the Algorithmic Painter (Kasao and Miyata 2006, section 4.4), whole: what
``img2strokes --method kasao --painter NAME`` paints.

- ``vangogh`` (4.4.1): the segments' directions carried from the most conspicuous ones through the
  homogeneous areas (the flow, 100 iterations, F > 0.9 dropped), spread into a field that also follows the
  photo's contours (kasao/field.py); then long curved strokes along that field, layer by layer from a large
  brush to a fine one, as Hertzmann's painter grows them.  One curved segment cannot run along a contour or
  swirl over a background; these strokes do.
- ``renoir`` (4.4.2): kasao/renoir.py.
- ``dufy`` (4.4.3): kasao/dufy.py.

This module sits above the method folders because Van Gogh's strokes need two of them (importing it loads
no numpy: img2strokes --help reads the painters' names).
"""

from __future__ import annotations

from strokefmt.format.errors import StrokeError

PAINTERS = ("vangogh", "renoir", "dufy")
#: The Van Gogh strokes at 512 pixels (scaled with the photo): Hertzmann's expressionist style with brushes of
#: radius 10, 5 and 2.5 px, long strokes that bend half way to the field at each step, a little jitter of
#: value (Van Gogh's strokes lie side by side in close tones), T = 60.
VANGOGH = dict(radii=(10.0, 5.0, 2.5), threshold=60.0, curvature=0.5, opacity=0.9, min_length=6, max_length=24,
               jitter_value=0.15)


def paint_painter(photo, name: str, *, seed: int = 0):
    """``photo`` (h, w, 3 in [0, 1]) painted in the style of painter ``name`` (one of :data:`PAINTERS`).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.
    """
    if name == "vangogh":
        return vangogh(photo, seed=seed)
    if name == "renoir":
        from strokefmt.methods.kasao.renoir import renoir
        return renoir(photo, seed=seed)
    if name == "dufy":
        from strokefmt.methods.kasao.dufy import dufy
        return dufy(photo, seed=seed)
    raise StrokeError("usage", f"painter {name!r}: use one of {', '.join(PAINTERS)}", option="painter")


def vangogh(photo, *, seed: int = 0):
    """Van Gogh (4.4.1): long curved strokes along the flow of the conspicuous segments and the contours.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.1; Hertzmann,
    "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 2.
    """
    import numpy as np

    from strokefmt.format.colorspace import LUMA_WEIGHTS
    from strokefmt.format.painting import Painting
    from strokefmt.methods.hertzmann.painter import paint
    from strokefmt.methods.hertzmann.styles import STYLES
    from strokefmt.methods.kasao.field import flow_field
    from strokefmt.methods.kasao.painter import AlgorithmicOptions
    from strokefmt.methods.kasao.painter import paint as analyse
    from strokefmt.methods.kasao.styles import flow

    rgb = np.asarray(photo, np.float64)[..., :3]
    analysis = analyse(rgb, AlgorithmicOptions(ta=150, units="all"))
    s = analysis.strokes
    # the paper's selection: fine segments for edges and contrast, connected ones in the homogeneous areas
    chosen = Painting(analysis.header, s[((s["unit"] == 0) & (s["class"] != 2)) | (s["unit"] == 2)])
    flowed = flow(chosen, chosen.strokes["class"] == 2, iterations=100, neighbours=4, max_thinness=0.9)
    field = flow_field(flowed.strokes, rgb @ np.asarray(LUMA_WEIGHTS))
    scale = max(rgb.shape[:2]) / 512.0
    settings = dict(VANGOGH, radii=tuple(r * scale for r in VANGOGH["radii"]))
    painting = paint(rgb, STYLES["expressionist"].with_changes(**settings), seed=seed, field=field)
    painting.header.meta["painter"] = "vangogh"
    return painting
