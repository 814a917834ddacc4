"""PIPE's geometry, shared by the layout, the SVG picture and the label estimate.

A position is a node's top-left corner. A place is a 30 px circle; a
transition is a 10 px wide, 30 px tall bar centred in the 30 px square its
position starts, so every node's centre is its position + 15. PIPE shows a
node's id as its name, 12 px sans-serif; a character is taken as 7 px wide.
"""

from __future__ import annotations

from gkdsl.net.model import Net, Place, Transition

SIZE = 30.0
HALF = SIZE / 2
BAR = 10.0
CHAR = 7.0  # estimated width of one character of a name
LINE = 14.0  # height of one line of a name


def label_width(text: str) -> float:
    return CHAR * len(text)


def node(net: Net, node_id: str) -> Place | Transition:
    if node_id in net.place_index:
        return net.place(node_id)
    return net.transition(node_id)


def centre(net: Net, node_id: str) -> tuple[float, float]:
    pos = node(net, node_id).position
    assert pos is not None, f"{node_id} has no position"
    return (pos[0] + HALF, pos[1] + HALF)


def nodes_of(net: Net) -> list[Place | Transition]:
    """Places, then transitions: the net's own order."""
    return [*net.places, *net.transitions]
