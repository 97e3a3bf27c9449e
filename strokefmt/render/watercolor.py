"""Watercolour (csrc/watercolor.c is its compiled twin), after Curtis et al., "Computer-Generated Watercolor"
(SIGGRAPH 1997) and Bousseau et al., "Interactive watercolor rendering with temporal coherence and
abstraction" (NPAR 2006).

Every stroke, whatever its brush, is a transparent wash laid on white paper:

- **glazes**: a wash is transparent pigment, painted in optical density (render/pigment.py: Kubelka-Munk's
  transparent layer, as Curtis et al. compose glazes, section 4.5), so washes over each other darken and mix as
  layers of pigment do (yellow over blue is green), never as opaque paint: a wash can darken a colour, never
  lighten it, and at full strength over white it is its own colour.  A painting made for opaque paint, though,
  lays ten or more strokes over a place, each meant to cover the last, and its light strokes late over dark
  ones: as pure glazes they stack to black.  So a wash at alpha a hides ``hide`` a of the pigment under it (0: a
  pure glaze; 1: body colour, as opaque as "over"), and of its own pigment ``glaze`` is added in full and the
  rest only up to its own density where what is left under it holds less (a wet wash takes up the dry pigment
  it meets).  ``hide=0,glaze=1`` are a glazing painter's thin layers, which commute;
- **edge darkening**: as a wash dries its pigment flows to the edge of the wet area and gathers there (Curtis
  4.3.3): the density rises by ``edge`` at the edge, falling off as (1 - d / 3 rim)^3 over three ``rim`` of
  the half width inside it;
- **wobbling edges**: the wash's edge wanders in by up to ``wobble`` of the half width (Bousseau 4.2), a noise
  along the stroke fixed to it;
- **flow**: the pigment is a little denser and thinner across the wash, a slow noise of its own (Bousseau's
  turbulence, 4.1), by ``flow``;
- **granulation**: pigment settles into the paper's valleys (render/paper.py, fixed to the canvas, so two washes
  over one place granulate alike), by ``grain``.

Blooms (a wash run back into a drying one) need the wet layer that spreads, which a stroke-at-a-time renderer
does not keep: not built.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.render.media import SALT_FLOW, SALT_WOBBLE, WATERCOLOR, OwnParameters, wash


@dataclass(frozen=True)
class Watercolor(OwnParameters):
    """Watercolour's parameters (``--medium watercolor,KEY=V``)."""

    name: str = "watercolor"
    edge: float = 0.9
    rim: float = 0.14
    grain: float = 0.35
    flow: float = 0.2
    wobble: float = 0.05
    glaze: float = 0.15
    hide: float = 0.5

    kind = WATERCOLOR
    space = "density"
    ground = 0.0
    ranges = {"edge": (0, 4), "rim": (0.01, 1), "grain": (0, 1), "flow": (0, 1), "wobble": (0, 0.5),
              "glaze": (0, 1), "hide": (0, 1)}



#: The wash's noises (csrc/watercolor.c, watercolor_init): each one's salt and its scales along (in widths) and
#: across, the edge's wobble's and the flow's.
NOISES = ((SALT_WOBBLE, 2.5, 1.5), (SALT_FLOW, 1.2, 0.8))


def row(params: np.ndarray, mark, u, v, inside, alpha, paper):
    """csrc/watercolor.c, wash_row: the density factor (tone) and alpha of a stroke's pixels."""
    return wash(params, mark, u, v, inside, alpha, paper, NOISES)
