"""Dufy's contour lines (Kasao and Miyata 4.4.3: "contours of objects are expressed with curved lines"): the
photo's outlines traced into long, smooth lines of a varying width, as a hand draws them.

Raoul Dufy drew long, loose contours in ink over his colour washes.  The lines here are the photo's own
outlines (Canny's edges at sigma OUTLINE_SIGMA, where the photo changes by MIN_CONTRAST or more), so they lie on
the objects' contours:

1. the edge pixels are cut at their junctions into simple chains, each walked in order;
2. chains whose ends meet, near and heading the same way, are joined into one line (a hand does not lift the
   pen where an edge detector breaks a contour);
3. each line is smoothed along itself (a Gaussian of SMOOTH of the diagonal) and resampled every SPACING of the
   diagonal, so it flows instead of stepping from pixel to pixel;
4. the longest are kept, each keeping off the lines drawn before it, so no two run side by side;
5. each is drawn wider where the photo changes more across it, and tapers at its ends.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

#: Canny's sigma for the photo's outlines (pixels), and the least ΔE across 4 pixels that makes an outline.
OUTLINE_SIGMA, MIN_CONTRAST = 3.0, 11.0
#: As fractions of the canvas diagonal: how far apart two chains' ends may be joined, the smoothing along a
#: line, the spacing of its points, the shortest line drawn, and how far a line keeps off the lines before it.
JOIN, SMOOTH, SPACING, SHORTEST, KEEP_OFF = 0.06, 0.006, 0.012, 0.08, 0.012
#: The most two joined chains may turn at the join (degrees).
JOIN_TURN = 55.0


def outline_chains(edges: np.ndarray) -> list:
    """The edge pixels of ``edges`` (a thin boolean image, as Canny's) as ordered chains of (x, y) pixel
    centres, cut at junctions (pixels of three neighbours or more).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    count = ndimage.convolve(edges.astype(np.int32), np.ones((3, 3), np.int32), mode="constant") - 1
    simple = edges & (count <= 2)
    labels, n = ndimage.label(simple, structure=np.ones((3, 3), bool))
    chains = []
    for k, box in enumerate(ndimage.find_objects(labels), start=1):
        ys, xs = np.nonzero(labels[box] == k)
        ys, xs = ys + box[0].start, xs + box[1].start
        if len(xs) >= 3:
            chains.append(_walk(xs, ys))
    return chains


def _walk(xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """A simple chain's pixels in order along it, from one end (or anywhere on a loop)."""
    at = {(int(x), int(y)): i for i, (x, y) in enumerate(zip(xs, ys))}
    steps = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)]  # 4-neighbours first

    def around(p):
        return [at[(p[0] + dx, p[1] + dy)] for dx, dy in steps if (p[0] + dx, p[1] + dy) in at]

    ends = [i for i, p in enumerate(zip(xs, ys)) if len(around((int(p[0]), int(p[1])))) <= 1]
    current = ends[0] if ends else 0
    seen = np.zeros(len(xs), bool)
    order = []
    while current is not None:
        seen[current] = True
        order.append(current)
        nxt = [j for j in around((int(xs[current]), int(ys[current]))) if not seen[j]]
        current = nxt[0] if nxt else None
    return np.column_stack([xs[order] + 0.5, ys[order] + 0.5]).astype(np.float64)


def _heading(chain: np.ndarray, at_end: bool, reach: int = 6) -> np.ndarray:
    """The unit direction a chain leaves by at its end (``at_end``) or its start, over ``reach`` points."""
    k = min(reach, len(chain) - 1)
    d = chain[-1] - chain[-1 - k] if at_end else chain[0] - chain[k]
    return d / max(float(np.hypot(*d)), 1e-9)


def joined(chains: list, reach: float) -> list:
    """Chains joined end to end where two ends lie within ``reach`` pixels and the line goes on straight enough
    (each heading and the gap within JOIN_TURN degrees of each other); nearest pairs first.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    ends = [(c, e) for c in range(len(chains)) for e in (0, 1)]
    if len(ends) < 2:
        return chains
    points = np.array([chains[c][-1] if e else chains[c][0] for c, e in ends])
    heads = np.array([_heading(chains[c], bool(e)) for c, e in ends])
    from scipy.spatial import cKDTree
    pairs = sorted(cKDTree(points).query_pairs(reach, output_type="ndarray").tolist(),
                   key=lambda ij: float(np.hypot(*(points[ij[0]] - points[ij[1]]))))
    cos_turn = np.cos(np.radians(JOIN_TURN))
    link = {}
    root = list(range(len(chains)))

    def find(c):
        while root[c] != c:
            root[c] = root[root[c]]
            c = root[c]
        return c
    for i, j in pairs:
        (ci, _), (cj, _) = ends[i], ends[j]
        if ci == cj or i in link or j in link or find(ci) == find(cj):
            continue
        gap = points[j] - points[i]
        norm = float(np.hypot(*gap))
        gap = gap / norm if norm > 1e-9 else heads[i]
        if heads[i] @ gap >= cos_turn and -heads[j] @ gap >= cos_turn and -heads[i] @ heads[j] >= cos_turn:
            link[i], link[j] = j, i
            root[find(ci)] = find(cj)
    return _follow(chains, ends, link)


def _follow(chains: list, ends: list, link: dict) -> list:
    """The chains strung along their links into lines."""
    index = {end: k for k, end in enumerate(ends)}
    used = np.zeros(len(chains), bool)
    lines = []
    for start in range(len(chains)):
        if used[start] or (index[(start, 0)] in link and index[(start, 1)] in link):
            continue  # (begin at a free end; chains all linked in a loop are taken below)
        for first_end in (0, 1):
            if index[(start, first_end)] not in link:
                break
        parts, c, entered = [], start, first_end
        while c is not None and not used[c]:
            used[c] = True
            parts.append(chains[c] if entered == 0 else chains[c][::-1])
            out = index[(c, 1 - entered)]
            nxt = link.get(out)
            c, entered = (ends[nxt][0], ends[nxt][1]) if nxt is not None else (None, 0)
        lines.append(np.concatenate(parts))
    lines.extend(chains[c] for c in np.flatnonzero(~used))
    return lines


def smoothed(line: np.ndarray, sigma: float, spacing: float) -> np.ndarray:
    """``line`` smoothed by a Gaussian of ``sigma`` pixels along itself (its ends held) and resampled every
    ``spacing`` pixels of its length.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    out = ndimage.gaussian_filter1d(line, sigma, axis=0, mode="nearest")
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(out, axis=0).T))])
    if arc[-1] <= 0:
        return out[:1]
    at = np.linspace(0.0, arc[-1], max(2, int(round(arc[-1] / spacing)) + 1))
    return np.column_stack([np.interp(at, arc, out[:, 0]), np.interp(at, arc, out[:, 1])])


def kept_apart(lines: list, shape, keep_off: float, least: float) -> list:
    """The lines, longest first, each cut where it comes within ``keep_off`` pixels of one kept before it, and
    its pieces kept when at least ``least`` pixels long.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    h, w = shape
    taken = np.zeros((h, w), bool)
    r = int(np.ceil(keep_off))
    yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
    disc = yy ** 2 + xx ** 2 <= keep_off ** 2
    out = []
    for line in sorted(lines, key=_length, reverse=True):
        if _length(line) < least:
            break
        xi = np.clip(line[:, 0].astype(np.int64), 0, w - 1)
        yi = np.clip(line[:, 1].astype(np.int64), 0, h - 1)
        free = ~taken[yi, xi]
        bounds = np.flatnonzero(np.diff(np.concatenate([[0], free.astype(np.int8), [0]])))
        for a, b in zip(bounds[::2], bounds[1::2]):
            piece = line[a:b]
            if len(piece) >= 2 and _length(piece) >= least:
                out.append(piece)
                for x, y in zip(xi[a:b], yi[a:b]):
                    y0, y1, x0, x1 = max(0, y - r), min(h, y + r + 1), max(0, x - r), min(w, x + r + 1)
                    taken[y0:y1, x0:x1] |= disc[y0 - y + r:y1 - y + r, x0 - x + r:x1 - x + r]
    return out


def _length(line: np.ndarray) -> float:
    return float(np.hypot(*np.diff(line, axis=0).T).sum()) if len(line) > 1 else 0.0


def contour_lines(grey: np.ndarray, change: np.ndarray) -> list:
    """Dufy's lines over a photo: its outlines (Canny of ``grey``, 0..1) where ``change`` (the ΔE across 4
    pixels, Kasao's contrast) is at least MIN_CONTRAST, traced, joined, smoothed and kept apart; a list of (m, 2)
    point arrays (x, y in pixels), longest first.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    from skimage.feature import canny

    h, w = grey.shape
    diagonal = float(np.hypot(w, h))
    edges = canny(grey, sigma=OUTLINE_SIGMA) & (change >= MIN_CONTRAST)
    lines = joined(outline_chains(edges), JOIN * diagonal)
    lines = [smoothed(line, SMOOTH * diagonal, SPACING * diagonal) for line in lines]
    return kept_apart(lines, (h, w), KEEP_OFF * diagonal, SHORTEST * diagonal)


def line_widths(line: np.ndarray, change: np.ndarray, width: float) -> np.ndarray:
    """A line's width at each of its points: ``width`` times 0.7 to 1.4 as the photo changes across it
    (``change`` against twice MIN_CONTRAST), tapering to half at its ends over a fifth of its length.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    h, w = change.shape
    xi = np.clip(line[:, 0].astype(np.int64), 0, w - 1)
    yi = np.clip(line[:, 1].astype(np.int64), 0, h - 1)
    strength = np.clip(change[yi, xi] / (2 * MIN_CONTRAST), 0.7, 1.4)
    strength = ndimage.uniform_filter1d(strength, 5, mode="nearest")
    t = np.linspace(0.0, 1.0, len(line))
    taper = 0.5 + 0.5 * np.clip(np.minimum(t, 1 - t) / 0.2, 0.0, 1.0)
    return width * strength * taper
