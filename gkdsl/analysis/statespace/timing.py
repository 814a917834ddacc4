"""GSPN semantics: the immediate/priority annotations as arrays and the precedence they impose.

Under GSPN semantics a marking enabling an immediate transition is vanishing and
fires only its highest-priority immediate transitions; PT semantics interleaves
every enabled transition but still marks vanishing markings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.graph import Semantics
from gkdsl.net.model import Transition


@dataclass(frozen=True)
class Timing:
    """The GSPN annotations as arrays."""

    immediate: np.ndarray  # (T,) bool
    priority: np.ndarray  # (T,) int64
    graded: bool  # immediate transitions have more than one priority level


def timing_of(transitions: tuple[Transition, ...]) -> Timing:
    immediate = np.array([t.immediate for t in transitions], dtype=bool)
    priority = np.array([t.priority for t in transitions], dtype=np.int64)
    levels = np.unique(priority[immediate]) if immediate.any() else priority[:0]
    return Timing(immediate, priority, levels.size > 1)


def select_firings(enabled: np.ndarray, timing: Timing, semantics: Semantics) -> np.ndarray:
    """Apply GSPN precedence in place of PT interleaving; return the vanishing flags."""
    if not timing.immediate.any():
        return np.zeros(enabled.shape[0], dtype=bool)
    instant = enabled & timing.immediate
    vanishing: np.ndarray = instant.any(axis=1)
    if semantics is not Semantics.GSPN or not vanishing.any():
        return vanishing
    if timing.graded:
        floor = np.iinfo(np.int64).min
        level = np.where(instant, timing.priority, floor)
        instant &= level == level.max(axis=1, keepdims=True)
    enabled[vanishing] = instant[vanishing]
    return vanishing
