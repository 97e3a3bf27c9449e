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
        return renoir(photo)  # deterministic: no seed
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
    from strokefmt.methods.kasao.style_operators import flow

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
    painting = shaded_by_thinness(painting, flowed.strokes)
    painting.header.meta["painter"] = "vangogh"
    return painting


#: Van Gogh's three renderings (4.4.1): rim where the segment under a stroke has F above RIM, relief where it is
#: above RELIEF, flat otherwise.
RIM, RELIEF = 0.93, 0.85


def shaded_by_thinness(painting, segments):
    """``painting`` (path strokes) with a ``shade`` column: each stroke takes the rendering of 4.4.1 that the
    thinness F of the segment nearest its first point calls for: "(1) pixel brightness is raised gradually as
    we move toward the boundary of the region, when 0.93 < F_j; (2) the upper part of the region is
    highlighted and the lower part is shaded, when 0.85 < F_j < 0.93; (3) the ordinal rendering process is
    applied for other cases".

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.1.
    """
    import numpy as np
    from scipy.spatial import cKDTree

    from strokefmt.format.painting import Painting
    from strokefmt.format.paths import owner, runs
    from strokefmt.format.schema import Header, default_columns

    src = painting.header
    header = Header(columns=default_columns(("layer", "vertex", "shade")), width=src.width, height=src.height,
                    background=src.background, meta=dict(src.meta))
    header.brushes = list(src.brushes)
    strokes = np.zeros(len(painting.strokes), header.dtype)
    for name in painting.strokes.dtype.names:
        strokes[name] = painting.strokes[name]
    starts, _ = runs(strokes)
    _, nearest = cKDTree(np.column_stack([segments["x"], segments["y"]])).query(
        np.column_stack([strokes["x"][starts], strokes["y"][starts]]))
    f = segments["thinness"][nearest]
    mode = np.where(f > RIM, 1, np.where(f > RELIEF, 2, 0))
    strokes["shade"] = mode[owner(strokes)]
    return Painting(header, strokes)
