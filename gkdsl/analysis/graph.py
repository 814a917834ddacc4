"""The reachability graph: the data the checkers and the CTMC analysis share.

Markings are rows of one dense integer array (no per-state Python objects);
edges are three parallel arrays. State 0 is the initial marking.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING

from gkdsl.net.model import Net
from gkdsl.source.span import Span

if TYPE_CHECKING:  # numpy only for the annotations: `check` registers its flags from
    import numpy as np  # this module, and must not pay numpy's import to do so


class Semantics(StrEnum):
    PT = "pt"  # every enabled transition may fire
    GSPN = "gspn"  # immediate transitions first, highest priority only


@dataclass(frozen=True)
class ReachabilityGraph:
    net: Net
    semantics: Semantics
    markings: np.ndarray  # (states, places), unsigned integers
    # (edges,) state indices: int32 from build_graph while the states fit in it (always
    # below 2**31), int64 beyond; multiply them only after widening (src * n overflows)
    src: np.ndarray
    dst: np.ndarray
    transition: np.ndarray  # (edges,) index into net.transitions: int16 or int32 (build_graph)
    vanishing: np.ndarray  # (states,) bool: an immediate transition is enabled (GSPN)
    # The BFS tree of statespace.explorer.build_graph (None for graphs built elsewhere):
    # parent state and the transition fired from it, -1 for state 0. Following it back
    # from a state gives a shortest firing sequence (statespace.paths.shortest_path).
    parent: np.ndarray | None = None  # (states,) int64
    parent_transition: np.ndarray | None = None  # (states,) int32

    @property
    def states(self) -> int:
        return int(self.markings.shape[0])

    @property
    def edges(self) -> int:
        return int(self.src.shape[0])


@dataclass(frozen=True, slots=True)
class PlaceTest:
    """One literal over a marking: place holds a token (positive) or holds none."""

    place: str  # place id
    positive: bool = True


# A conjunction of place tests; the empty conjunction always holds.
Condition = tuple[PlaceTest, ...]


class PropertyKind(StrEnum):
    SAFE = "safe"
    BOUNDED = "bounded"  # with bound k
    LIVE = "live"  # every transition L4-live
    QUASI_LIVE = "quasi_live"  # every transition L1-live (fires somewhere)
    DEADLOCK_FREE = "deadlock_free"  # no dead marking except terminal ones
    REVERSIBLE = "reversible"
    ALWAYS = "always"
    NEVER = "never"
    REACHABLE = "reachable"


@dataclass(frozen=True, slots=True)
class NetProperty:
    """A property to check on the reachability graph, with where it was declared."""

    name: str  # as the user wrote it, e.g. "never BallInGoal"
    kind: PropertyKind
    bound: int | None = None
    condition: Condition | None = None
    span: Span | None = None
