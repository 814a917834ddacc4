"""A gkdsl net as stormpy's JANI model, for the benchmarks that compare against Storm."""

from __future__ import annotations

from typing import Any

from gkdsl.net.model import Net


def storm_jani(net: Net, name: str) -> Any:
    """Every transition timed (rate 1): the explicit builder's work is the state space."""
    import stormpy.gspn as gspn

    builder = gspn.GspnBuilder()
    builder.set_gspn_name(name)
    place = {p.id: builder.add_place(capacity=None, initial_tokens=p.initial, name=p.id)
             for p in net.places}
    trans = {t.id: builder.add_timed_transition(0, 1.0, name=t.id) for t in net.transitions}
    for arc in net.arcs:
        if arc.inhibitor:
            builder.add_inhibition_arc(place[arc.source], trans[arc.target], arc.weight)
        elif arc.source in place:
            builder.add_input_arc(place[arc.source], trans[arc.target], arc.weight)
        else:
            builder.add_output_arc(trans[arc.source], place[arc.target], arc.weight)
    jani, _ = gspn.build_jani_model(builder.build_gspn())
    return jani
