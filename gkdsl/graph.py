"""The reachability graph: the data the checkers and the CTMC analysis share.

Markings are rows of one dense integer array (no per-state Python objects);
edges are three parallel arrays. State 0 is the initial marking.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np

from gkdsl.net import Net


class Semantics(str, Enum):
    PT = "pt"  # every enabled transition may fire
    GSPN = "gspn"  # immediate transitions first, highest priority only


@dataclass(frozen=True)
class ReachabilityGraph:
    net: Net
    semantics: Semantics
    markings: np.ndarray  # (states, places), unsigned integers
    src: np.ndarray  # (edges,) int64 state index
    dst: np.ndarray  # (edges,) int64 state index
    transition: np.ndarray  # (edges,) int32 index into net.transitions
    vanishing: np.ndarray  # (states,) bool: an immediate transition is enabled (GSPN)

    @property
    def states(self) -> int:
        return int(self.markings.shape[0])

    @property
    def edges(self) -> int:
        return int(self.src.shape[0])
