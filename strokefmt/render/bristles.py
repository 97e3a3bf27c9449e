"""A brush of bristles, the mark every medium paints with (csrc/medium.h is its compiled twin, to float rounding).

After Strassmann, "Hairy brushes" (SIGGRAPH 1986), and Baxter et al., "DAB" (SIGGRAPH 2001) and "IMPaSTo"
(NPAR 2004): a mark is made by bristles, each carrying its own paint and leaving its own track.  So, in the
stroke's own coordinates (u along from 0 at its start to 1 at its end, v across from -1 to 1):

- each track is lighter or darker and raised or grooved: octaves of a value noise across, from a few clumps to
  ``bristles`` single bristles (a real brush's few dozen to a few hundred), each fading out when it comes closer
  than about two pixels; the tone's octaves are of equal strength and the grooves' fall as 1/f, so both look the
  same at every print size;
- each track is dashed along, its paint thicker and thinner, at a phase of its own;
- it starts where its bristle touched down: a blunt, rounded start whose depth goes with the stroke's
  pressure (a value of its seed), a little ragged;
- past ``1 - 0.6 dry`` of the length the tracks break up, the lightest paint first, each one ending where its
  paint ran out, so the tail is ragged and dry;
- the sides wander, and the outer bristles splay: each outer track reaches out only as far as its own value.

A brush is made once a stroke: a table across (one entry a pixel of its width, at most ACROSS_MAX) and a lattice
along; a pixel then costs a few lookups.  Its seed is the stroke's own (medium.stroke_seeds), and every size is
the stroke's, so a render at twice the size shows the same marks, finer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.render.medium import _mix, _smooth, _step

#: A single hair's width over the canvas's longer side, the hairs' strength in the streaks, and the widths
#: (pixels) from which they show and at which in full (csrc/medium.h, MEDIUM_HAIR, MEDIUM_HAIRS,
#: MEDIUM_HAIR_FROM, MEDIUM_HAIR_TO): a real brush's hairs, which a print shows where it resolves them.
HAIR, HAIRS, HAIR_SHOWS = 1 / 2000, 1.1, (0.75, 1.75)
#: Cells across the coarsest octave of the bristles' streaks (each next octave has twice as many), a brush
#: table's most entries across, its dashes' most lattice points along (csrc/medium.h, MEDIUM_*).
CLUMPS, ACROSS_MAX, ALONG_MAX = 3.0, 1024, 4096
#: Octaves of fewer cells streak as the square root of their part of FULL: a print averaged down shows the
#: clumps, not the single bristles (csrc/medium.h, MEDIUM_FULL).
FULL = 48.0
#: A brush this part of the canvas side wide has all its ``bristles``; a narrower one as many times the square
#: root of its part of that, at least FEWEST (csrc/medium.h, MEDIUM_BROAD, MEDIUM_FEWEST).
BROAD, FEWEST = 0.2, 48.0
#: Bristles to a track: a track's start, end, dashes and splay are its own (csrc/medium.h, MEDIUM_TRACK).
TRACK = 8.0
#: A dry track skips at this many times its dashes' rate.
SKIPS = 4.0
#: A dash's length along a track over the stroke's width, and the lattice cells its phases run over.
DASH, PHASES = 0.4, 8.0
#: Of the streaks, the dashes' share (the rest the tracks'); the grooves' depth over the paint's thickness.
DASH_SHARE, GROOVE = 0.2, 0.3
#: How far the blunt start rounds in and the tail's side tracks end short (over the width), how far the sides
#: wander in and the outer part of the half width whose bristles splay (over the half width, at splay 1).
HEAD, TAIL, WOBBLE, SPLAY = 0.3, 0.35, 0.08, 0.3
#: The most the sides close in over the tail as the brush lifts, over the half width (each stroke's own part).
LIFT = 0.2
#: Widths (pixels) past which paint is no thicker, and length over width past which a stroke's dashes grow no
#: shorter (csrc/medium.h, MEDIUM_MAX_BODY, MEDIUM_MAX_ALONG): past them a height or a lattice overflows.
MAX_BODY, MAX_ALONG = 65536.0, 1.0e6
#: The salts of a brush's noises (csrc/medium.h, SALT_*).
SALT_OCTAVE, SALT_END, SALT_PHASE, SALT_SPLAY = 0x5BD1E995, 0x27D4EB2D, 0x165667B1, 0xD3A2646C
SALT_DASH, SALT_SIDE, SALT_PRESSURE, SALT_LIFT = 0xFD7046C5, 0xB55A4F09, 0x9E3779B9, 0x2545F491
SALT_HAIR = 0x68E31DA4


@dataclass(frozen=True)
class Brush:
    """One stroke's brush (csrc/medium.h, medium_brush): its table across, (n, 6) rows of tone, groove, start,
    end, phase and splay; its dashes' lattice along; and what its pixels share."""

    length: float
    width: float
    seed: np.uint32
    across: np.ndarray
    along: np.ndarray
    dash_rate: float
    side_rate: float
    wdash: float
    dry_from: float
    lift: float
    lift_from: float


def _cell(seed, i) -> np.ndarray:
    mixed = np.asarray(i).astype(np.int64).astype(np.uint32) * np.uint32(0x9E3779B1) + np.uint32(0x632BE5AB)
    return _mix(np.uint32(seed) ^ mixed) * (1.0 / 4294967296.0)  # (arrays: their uint32 products wrap)


def _noise(seed, x) -> np.ndarray:
    fx = np.floor(x)
    i = fx.astype(np.int64)
    a, b = _cell(seed, i), _cell(seed, i + 1)
    return a + (b - a) * _smooth(x - fx)


def bristle_count(params, width: float) -> float:
    """A brush's bristles: ``bristles`` for one BROAD of the canvas side wide, as many times the square root of
    its part of that when narrower, at least FEWEST (csrc/medium.c, medium_brush_init)."""
    part = np.sqrt(width / (BROAD * max(float(params[6]), 1.0)))
    return max(float(params[4]) * min(part, 1.0), FEWEST)


def _hairs(seed: np.uint32, width: float, hair: float, n: int, a: np.ndarray):
    """The single hairs' part of the tone and groove across a brush (csrc/medium.c, medium_hairs)."""
    cells = width / max(hair, 1e-9)
    fade = float(_step(*HAIR_SHOWS, min(hair, (n - 1) / cells))) * HAIRS
    if fade <= 0:
        return 0.0, 0.0
    salt, x = seed ^ np.uint32(SALT_HAIR), a * cells
    value = np.sqrt(2.0) * (_noise(salt, x) - _noise(salt, x - 1.0))  # (its mean over k hairs falls as 1/k)
    return fade * value, fade * value * CLUMPS / cells


def _across(finest: float, bristles: float, hair: float, seed: np.uint32, width: float, aspect: float,
            dry_from: float, n: int) -> np.ndarray:
    """The table across a brush (csrc/medium.c, medium_across), float32 as the kernel keeps it: the streaks'
    octaves run to ``finest`` cells, the tracks are ``bristles`` / TRACK."""
    a = np.arange(n) / (n - 1)
    v = 2.0 * a - 1.0
    tone, groove, second = np.zeros(n), np.zeros(n), np.full(n, 0.5)
    cells, scale, octaves = CLUMPS, 1.0, 0
    while cells <= finest:
        fade = float(_step(1.0, 2.5, min(width / cells, (n - 1) / cells))) * min(1.0, np.sqrt(cells / FULL))
        value = _noise(np.uint32((SALT_OCTAVE * (octaves + 1)) & 0xFFFFFFFF) ^ seed, a * cells)
        tone += fade * (2.0 * value - 1.0)
        groove += fade * (2.0 * value - 1.0) * scale
        if octaves == 2:
            second = value
        cells, scale, octaves = cells * 2.0, scale * 0.5, octaves + 1
    tone /= np.sqrt(max(octaves, 1))
    hair_tone, hair_groove = _hairs(seed, width, hair, n, a)
    tone, groove = tone + hair_tone, groove + hair_groove
    tracks = bristles / TRACK
    wb = float(_step(1.0, 2.5, min(width / tracks, (n - 1) / tracks)))
    b = np.floor(a * tracks).astype(np.int64)
    own_end, own_phase, own_splay = (wb * _cell(seed ^ np.uint32(salt), b) + (1.0 - wb) * 0.5
                                     for salt in (SALT_END, SALT_PHASE, SALT_SPLAY))
    rounded, pressure = 1.0 - np.sqrt(1.0 - v * v), float(_cell(seed ^ np.uint32(SALT_PRESSURE), np.zeros(1))[0])
    start = HEAD * (0.5 + pressure) * rounded / aspect + 0.04 * own_end / aspect
    end = 1.0 - TAIL * rounded / aspect - (1.0 - dry_from) * 0.45 * (0.4 * second + 0.6 * own_end)
    table = np.stack([tone, groove, start, np.maximum(end, start + 0.05), PHASES * own_phase, own_splay], axis=1)
    return table.astype(np.float32)


def brush(params, seed: float, length: float, width: float) -> Brush:
    """The brush of a stroke of ``length`` x ``width`` pixels (csrc/medium.h, medium_brush_init)."""
    length, width = max(float(length), 1e-9), max(float(width), 1e-9)
    aspect = min(length / width, MAX_ALONG)
    s = np.uint32(int(seed))
    dry_from = 1.0 - 0.6 * float(params[3]) * (3.0 / aspect if aspect > 3.0 else 1.0)  # at most 1.8 widths dry
    n = min(int(np.ceil(min(width, MAX_BODY))) + 2, ACROSS_MAX)
    dash_rate = min(aspect / DASH, (ALONG_MAX - 3.0 * PHASES - 3.0) / SKIPS)
    nl = int(np.ceil(dash_rate * SKIPS + 3.0 * PHASES)) + 2
    along = _cell(s ^ np.uint32(SALT_DASH), np.arange(nl)).astype(np.float32)
    hair = HAIR * max(float(params[6]), 1.0)
    table = _across(float(params[4]), bristle_count(params, width), hair, s, width, aspect, dry_from, n)
    return Brush(length, width, s, table, along, dash_rate,
                 min(2.0 * aspect, ALONG_MAX - 3.0),
                 float(_step(1.0, 2.5, width * DASH)), dry_from,
                 LIFT * float(_cell(s ^ np.uint32(SALT_LIFT), np.zeros(1))[0]),
                 1.0 - 0.45 * (3.0 / aspect if aspect > 3.0 else 1.0))


def _lookup(table: np.ndarray, f: np.ndarray):
    """Rows of ``table`` at fractional indices ``f`` (linear; the last entry clamped as the kernel does)."""
    i = np.minimum(f.astype(np.int64), len(table) - 2)
    t = (f - i)[..., None] if table.ndim == 2 else f - i
    lo, hi = table[i].astype(np.float64), table[i + 1].astype(np.float64)
    return lo + (hi - lo) * t


def _lattice(along: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The value noise of the lattice ``along`` at ``x`` >= 0 (smoothstep between its points)."""
    fx = np.floor(x)
    j = np.clip(fx.astype(np.int64), 0, len(along) - 2)
    lo, hi = along[j].astype(np.float64), along[j + 1].astype(np.float64)
    return lo + (hi - lo) * _smooth(x - fx)


def paint(params: np.ndarray, seed: float, length: float, width: float, u, v, rgb, alpha, height):
    """One stroke's pixels in the medium (csrc/medium.h, medium_paint, to float rounding).

    Parameters
    ----------
    params : (6,) float64
        Medium.kernel_params(): streak, thickness, cover, dry, bristles, splay, and the canvas's longer side in
        pixels.
    seed, length, width : float
        The stroke's seed, and its length and width in pixels.
    u, v : arrays
        Where each pixel lies along the stroke (0 at its start, 1 at its end) and across it (-1..1).
    rgb : (..., 3) array
        Straight colours in the blending space.
    alpha : array
        Coverage times the stroke's alpha.
    height : float32 array
        The paint under the stroke, updated in place.

    Returns
    -------
    (rgb, alpha)
        The streaked colours, and the alpha the bristles' tracks leave.
    """
    streak_k, thickness, cover, _, _, splay, _ = (float(x) for x in params[:7])
    br = brush(params, seed, length, width)
    u, v = np.clip(u, 0.0, 1.0), np.clip(v, -1.0, 1.0)
    entry = _lookup(br.across, (v + 1.0) * 0.5 * (len(br.across) - 1))
    tone_, groove, start, end, phase, own_splay = (entry[..., k] for k in range(6))
    dash = _lattice(br.along, u * br.dash_rate + phase)
    streak = (1.0 - DASH_SHARE) * tone_ + DASH_SHARE * br.wdash * (2.0 * dash - 1.0)
    tone = 1.0 + streak_k * streak
    if params[8] > 0.5:  # paint mixed as pigment: its K/S streaked, lighter where the colour is (csrc/medium.c)
        tone = 1.0 / (tone * tone)
    rgb = rgb * tone[..., None]
    shape = np.clip(0.5 + (u - start) * br.length, 0, 1) * np.clip(0.5 + (end - u) * br.length, 0, 1)
    span = np.where(end > br.dry_from + 1e-6, end - br.dry_from, 1e-6)
    d = (u - br.dry_from) / span
    skip = _lattice(br.along, u * br.dash_rate * SKIPS + phase * 3.0)
    wet = 0.5 + 0.5 * (0.5 * (2.0 * skip - 1.0) + 0.3 * (2.0 * dash - 1.0) + 0.2 * tone_)
    shape = np.where(u > br.dry_from, shape * _step(1.1 * d - 0.2, 1.1 * d, wet), shape)
    shape = shape * _sides(br, splay, u, np.abs(v), own_splay, skip)
    alpha = alpha * shape
    taper = _step(0.0, 0.12, u) * (1.0 - 0.85 * _step(0.8, 1.0, u))
    profile = 1.0 - v * v
    first = np.where(u < 0.3, (1.0 - u / 0.3) ** 3, 0.0)
    load = (1.0 - 0.5 * u * u) * (1.0 + 0.3 * first) * taper
    laid = thickness * min(br.width, MAX_BODY) * load * (profile + GROOVE * groove)
    covered = alpha * cover * profile * taper
    height[...] = (height * (1.0 - covered) + alpha * np.maximum(laid, 0.0)).astype(np.float32)
    return rgb, alpha


def _sides(br: Brush, splay: float, u, av, own_splay, skip):
    """The sides' wander and close, and the outer bristles' splay (csrc/medium.c, medium_chunk)."""
    band = SPLAY * splay
    wander = _noise(br.seed ^ np.uint32(SALT_SIDE), u * br.side_rate)
    envelope = 1.0 - WOBBLE * splay * 2.0 * wander - br.lift * _step(br.lift_from, 1.0, u)
    out = np.clip(0.5 + (envelope - av) * br.width * 0.5, 0.0, 1.0)
    far = (av - envelope + band) / band if band > 0 else np.zeros(np.shape(av))
    return np.where(far > 0, out * _step(far - 0.1, far + 0.1, 0.4 * own_splay + 0.6 * skip), out)


def paint_window(params: np.ndarray, mark, u, v, rgb, alpha, height: np.ndarray):
    """:func:`paint` on the pixels of a stamp's or path's window that it covers (``alpha > 0``), ``mark`` its
    (seed, length, width); ``height`` the layer's window, updated in place.  Returns the window's colours and
    alpha, as the kernels leave them."""
    covered = alpha > 0
    rgb = np.array(np.broadcast_to(np.asarray(rgb, np.float64), np.shape(alpha) + (3,)))
    alpha = np.asarray(alpha, np.float64).copy()
    laid = height[covered]
    rgb[covered], alpha[covered] = paint(params, *mark, u[covered], v[covered], rgb[covered], alpha[covered], laid)
    height[covered] = laid
    return rgb, alpha
