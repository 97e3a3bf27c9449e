"""Relaxing a given painting, whatever its brushes (Haeberli 1990, Figure 10).

"These two paintings were created by stochastically perturbing the
attributes of the brush strokes, while minimizing the root mean squared
difference between the original image and the painted representation."
Haeberli's Figure 10 relaxes Dirichlet domains (cones) as well as
strokes, so a painting handed to strokes-relax keeps its brushes, its
count, its columns and its order: only position, size, direction and (in
sRGB paintings) colour move.  Each step renders the whole painting with
strokes-render's own renderer at the working size, so what is optimised
is what is drawn, and the error is measured on sRGB pixels, as an image is
judged.
"""

from __future__ import annotations

import time

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb
from strokefmt.format.painting import Painting


def relax_given(target_small: np.ndarray, painting: Painting, *, iterations: int | None, deadline: float | None,
                rng, history=None) -> Painting:
    """Perturb the strokes of ``painting`` one at a time, keeping each change that lowers the RMS error.

    Parameters
    ----------
    target_small : (h, w, 3) float array
        The target in sRGB at the working size.
    painting : Painting
        Any painting on the target's canvas; it is not changed.
    iterations, deadline : int or None, float or None
        Stop after this many steps, or at this ``time.perf_counter()``.
    rng : numpy Generator
    history : list, optional
        Gets the working RMSE after every accepted step.

    Returns
    -------
    Painting
        The same header, count, brushes and column values but for ``x``,
        ``y``, ``size``, ``direction`` (and ``r``, ``g``, ``b`` for sRGB);
        meta ``rmse`` the working RMSE reached.

    References
    ----------
    Haeberli, "Paint By Numbers", SIGGRAPH 1990, section "Relaxation", Figure 10.
    """
    header = painting.header
    strokes = painting.strokes.copy()
    n = len(strokes)
    h, w = target_small.shape[:2]
    error = _error(header, strokes, w, h, target_small)
    step = 0
    while n and (iterations is None or step < iterations) and (deadline is None or time.perf_counter() < deadline):
        step += 1
        i = int(rng.integers(0, n))
        saved = strokes[i].copy()
        _perturb(strokes, i, header, target_small, rng)
        trial = _error(header, strokes, w, h, target_small)
        if trial < error:
            error = trial
            if history is not None:
                history.append(float(np.sqrt(error / (w * h * 3))))
        else:
            strokes[i] = saved
    result = Painting(header.copy(), strokes)
    result.header.meta["rmse"] = round(float(np.sqrt(error / (w * h * 3))), 6)
    return result


def _error(header, strokes, w, h, target) -> float:
    """The squared error of the painting as strokes-render draws it, blended as it says (meta ``blend``)."""
    from strokefmt.render.colour import painting_blend
    from strokefmt.render.compose import render

    blend = painting_blend(header)
    pixels = render(Painting(header, strokes), w, h, blend=blend)[..., :3]
    return float((((pixels if blend == "srgb" else linear_to_srgb(pixels)) - target) ** 2).sum())


def _perturb(strokes, i, header, target, rng) -> None:
    """Move record ``i`` a little: position by a tenth of its size (at least a hundredth of the canvas: a
    corner of a filled polygon has no size), size by about 10 %, direction by about 15 degrees; in sRGB
    paintings, half the time the colour is taken from the target at the new position."""
    s = strokes[i]
    step = max(0.1 * float(s["size"]), 0.01 * max(header.width, header.height))
    s["x"] = np.clip(s["x"] + rng.normal(0, step), 0, header.width)
    s["y"] = np.clip(s["y"] + rng.normal(0, step), 0, header.height)
    s["size"] = float(s["size"]) * np.exp(rng.normal(0, 0.1))
    s["direction"] = (float(s["direction"]) + rng.normal(0, 15.0)) % 360.0
    if header.colorspace != "srgb":
        return
    if rng.random() < 0.5:
        th, tw = target.shape[:2]
        px = min(int(s["x"] / header.width * tw), tw - 1)
        py = min(int(s["y"] / header.height * th), th - 1)
        colour = target[py, px]
    else:
        colour = np.array([s["r"], s["g"], s["b"]], np.float64) + rng.normal(0, 0.04, 3)
    s["r"], s["g"], s["b"] = np.clip(colour, 0, 1)
