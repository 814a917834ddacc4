"""The net model shared by every pass after the IR: places, transitions, arcs.

A :class:`Net` is immutable. Layers build nets, the merge fuses them, the
emitters write them, the PNML reader produces them and the analysers read
them; nothing changes a net in place. Dense numeric views (``pre``, ``post``,
``inhibit`` matrices) are derived lazily for the analysers.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from enum import StrEnum
from functools import cached_property
from typing import TYPE_CHECKING

from gkdsl.source.span import Span

if TYPE_CHECKING:  # imported where the matrices are built, so reading a net stays cheap
    import numpy as np


class Kind(StrEnum):
    """Transition kinds of a GSPN."""

    IMMEDIATE = "immediate"
    EXPONENTIAL = "exponential"


class Server(StrEnum):
    """How an exponential transition's rate scales with its enabling degree."""

    SINGLE = "single"
    INFINITE = "infinite"


class Layer(StrEnum):
    """The layers of the Costelha & Lima framework, plus nets read from files."""

    ENVIRONMENT = "environment"
    EXECUTOR = "executor"
    COORDINATOR = "coordinator"
    EXTERNAL = "external"


@dataclass(frozen=True, slots=True)
class Origin:
    """What a node stands for, in the words of the spec it came from."""

    text: str
    span: Span | None = None


@dataclass(frozen=True, slots=True)
class Place:
    id: str
    label: str
    initial: int = 0
    layer: Layer = Layer.EXTERNAL
    origin: Origin | None = None
    position: tuple[float, float] | None = None
    capacity: int = 0  # 0 means unlimited, as in PIPE
    # Where the name is written, from the position: the text's top-left corner.
    label_offset: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True, slots=True)
class Transition:
    id: str
    label: str
    kind: Kind
    rate: float  # the rate of an exponential transition, the weight of an immediate one
    priority: int = 1
    server: Server = Server.SINGLE
    layer: Layer = Layer.EXTERNAL
    origin: Origin | None = None
    position: tuple[float, float] | None = None
    # For an alternative of a choice point: (choice point, option), as named in the
    # spec. Every instance of the choice (a sub-task expanded twice) carries the same
    # pair, so sweeping or learning a choice point's weights changes all of them.
    decision: tuple[str, str] | None = None
    label_offset: tuple[float, float] = (0.0, 0.0)  # as for a place

    @property
    def immediate(self) -> bool:
        return self.kind is Kind.IMMEDIATE


@dataclass(frozen=True, slots=True)
class Arc:
    source: str
    target: str
    weight: int = 1
    inhibitor: bool = False
    # Bend points between the source's centre and the target's centre, in order
    # (PIPE's <arcpath> without its first and last point, which are the ends).
    points: tuple[tuple[float, float], ...] = ()


@dataclass(frozen=True)
class Net:
    """A place/transition net with GSPN annotations.

    Node order is significant: it is the order of the output files and of the
    marking vectors, so every producer sorts deterministically.
    """

    name: str
    places: tuple[Place, ...]
    transitions: tuple[Transition, ...]
    arcs: tuple[Arc, ...]
    meta: tuple[tuple[str, str], ...] = field(default=())

    # -- lookup ------------------------------------------------------------
    @cached_property
    def place_index(self) -> dict[str, int]:
        return {p.id: i for i, p in enumerate(self.places)}

    @cached_property
    def transition_index(self) -> dict[str, int]:
        return {t.id: i for i, t in enumerate(self.transitions)}

    def place(self, place_id: str) -> Place:
        return self.places[self.place_index[place_id]]

    def transition(self, transition_id: str) -> Transition:
        return self.transitions[self.transition_index[transition_id]]

    @cached_property
    def _place_by_label(self) -> dict[str, Place]:
        return {p.label: p for p in self.places}

    def place_by_label(self, label: str) -> Place | None:
        return self._place_by_label.get(label)

    # -- dense views for the analysers -------------------------------------
    @cached_property
    def initial_marking(self) -> np.ndarray:
        import numpy as np

        return np.array([p.initial for p in self.places], dtype=np.int64)

    def _matrix(self, wanted: Iterable[Arc], into_transition: bool) -> np.ndarray:
        import numpy as np

        m = np.zeros((len(self.transitions), len(self.places)), dtype=np.int64)
        for arc in wanted:
            if into_transition:
                t, p = self.transition_index[arc.target], self.place_index[arc.source]
            else:
                t, p = self.transition_index[arc.source], self.place_index[arc.target]
            m[t, p] += arc.weight
        return m

    @cached_property
    def pre(self) -> np.ndarray:
        """pre[t, p]: tokens transition t takes from place p (normal arcs)."""
        return self._matrix(
            (a for a in self.arcs if not a.inhibitor and a.target in self.transition_index),
            into_transition=True,
        )

    @cached_property
    def post(self) -> np.ndarray:
        """post[t, p]: tokens transition t puts into place p."""
        return self._matrix(
            (a for a in self.arcs if a.source in self.transition_index), into_transition=False
        )

    @cached_property
    def inhibit(self) -> np.ndarray:
        """inhibit[t, p] = k > 0: t is disabled while p holds k tokens or more."""
        import numpy as np

        m = np.zeros((len(self.transitions), len(self.places)), dtype=np.int64)
        for arc in self.arcs:
            if arc.inhibitor:
                m[self.transition_index[arc.target], self.place_index[arc.source]] = arc.weight
        return m

    @cached_property
    def incidence(self) -> np.ndarray:
        """C[t, p] = post - pre: the change in p when t fires."""
        return self.post - self.pre

    def with_nodes(
        self,
        places: tuple[Place, ...] | None = None,
        transitions: tuple[Transition, ...] | None = None,
        arcs: tuple[Arc, ...] | None = None,
    ) -> Net:
        return replace(
            self,
            places=self.places if places is None else places,
            transitions=self.transitions if transitions is None else transitions,
            arcs=self.arcs if arcs is None else arcs,
        )
