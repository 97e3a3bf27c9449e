"""Im2Oil's options (img2strokes --method tong), apart from its numpy work so that a tool can build them
without loading it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TongOptions:
    """``img2strokes --method tong`` (``--fineness``, ``--seed``).

    Parameters
    ----------
    fineness : float
        P, the reciprocal of the largest sampling rate: the stroke count is linear in 1 / P (4 fine, 36
        coarse; Im2Oil's --p).
    seed : int
        The anchors' random draw and the order of equal strokes.
    medium : str or None
        The medium the painting asks strokes-render for (``meta medium``).

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, sections 3.1-3.3.
    """

    fineness: float = 4.0
    seed: int = 0
    medium: str | None = "oil"
