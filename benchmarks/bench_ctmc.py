"""Benchmark of gkdsl.analysis.quantitative.ctmc on GSPNs of 10^4 to 10^6 tangible markings.

Run by hand: ``python benchmarks/bench_ctmc.py [--sizes 4 5 6] [--no-storm]``.

The net is a closed ring of ``stations`` queues sharing ``customers`` tokens; the
first station routes each served customer by an immediate choice (weights 0.7 /
0.3) to the next station or the one after, so every service there passes through
a vanishing marking, and the last station is an infinite server ("think time").
Its tangible markings are the ways of spreading the customers over the queues,
C(customers + stations - 1, stations - 1), so the size can be picked.

Beside each gkdsl solution the script builds the same net with stormpy's GSPN
builder (a Markov automaton, solved for a long-run average by Storm) and the same
tangible CTMC through stormpy's sparse matrix builder (solved by Storm's steady
state routine), and prints times, residuals and the largest differences.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gkdsl.analysis.graph import PlaceTest, Semantics  # noqa: E402
from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain, tangible_chain  # noqa: E402
from gkdsl.analysis.quantitative.ctmc.longrun import probability, throughput  # noqa: E402
from gkdsl.analysis.quantitative.ctmc.steady import steady_state  # noqa: E402
from gkdsl.analysis.statespace.explorer import build_graph  # noqa: E402
from gkdsl.net.model import Arc, Kind, Net, Place, Server, Transition  # noqa: E402

STATIONS = 6
# customers giving about 10^4, 10^5 and 10^6 tangible markings with 6 stations
CUSTOMERS = {4: 14, 5: 23, 6: 39}


def ring_net(customers: int, stations: int = STATIONS) -> Net:
    places = [Place(f"q{i}", f"q{i}", customers if i == 0 else 0) for i in range(stations)]
    places.append(Place("route", "route"))
    transitions: list[Transition] = []
    arcs: list[Arc] = []
    for i in range(stations):
        think = i == stations - 1  # an infinite server, slower per customer
        rate = (1.0 + 0.5 * i) / (5.0 if think else 1.0)
        server = Server.INFINITE if think else Server.SINGLE
        transitions.append(Transition(f"T{i}", f"serve{i}", Kind.EXPONENTIAL, rate, server=server))
        target = "route" if i == 0 else f"q{(i + 1) % stations}"
        arcs += [Arc(f"q{i}", f"T{i}"), Arc(f"T{i}", target)]
    for name, weight, target in (("next", 0.7, "q1"), ("skip", 0.3, "q2")):
        transitions.append(Transition(name, name, Kind.IMMEDIATE, weight))
        arcs += [Arc("route", name), Arc(name, target)]
    return Net(f"ring{customers}", tuple(places), tuple(transitions), tuple(arcs))


def tangible_count(customers: int, stations: int = STATIONS) -> int:
    return math.comb(customers + stations - 1, stations - 1)


# -- storm ---------------------------------------------------------------------


def storm_ctmc(chain: TangibleChain) -> tuple[np.ndarray, float, float]:
    """Storm's steady-state distribution of the same tangible CTMC, with the
    seconds spent handing the matrix over and the seconds Storm spent solving."""
    import stormpy
    import stormpy.analysis
    import stormpy.datastructures as ds
    import stormpy.models

    q = chain.generator.tocsr().copy()
    q.setdiag(0.0)
    q.eliminate_zeros()
    q.sort_indices()
    start = time.perf_counter()
    n = q.shape[0]
    builder = ds.SparseMatrixBuilder[float](rows=n, columns=n, entries=q.nnz)
    rows = np.repeat(np.arange(n), np.diff(q.indptr))
    builder.add_next_values(rows.tolist(), q.indices.tolist(), q.data.tolist(), [])
    labeling = stormpy.models.StateLabeling(n)
    labeling.add_label("init")
    labeling.add_label_to_state("init", int(np.argmax(chain.initial)))
    components = stormpy.models.SparseModelComponents(
        transition_matrix=builder.build(), state_labeling=labeling, rate_transitions=True
    )
    model = stormpy.models.SparseCtmc(components)
    built = time.perf_counter()
    result = stormpy.analysis.compute_steady_state_distribution(model, environment=_storm_env())
    pi = np.array(result.get_value_vector())
    return pi, built - start, time.perf_counter() - built


def _storm_env() -> Any:
    """Storm's gmm++ linear solver (GMRES with ILU, precision 1e-6, not settable
    from stormpy 2.0). The default "sound" environment runs for minutes on a
    3,000-state chain, its Eigen solver takes 2 minutes at 10^5 states, and its
    native Jacobi/Gauss-Seidel return NaN on these steady-state systems."""
    import stormpy.environments as env

    environment = env.Environment()
    environment.solver().set_linear_equation_solver_type(env.EquationSolverType.GMMXX)
    return environment


def storm_gspn(net: Net) -> tuple[float, float, int]:
    """Storm's GSPN engine on the same net: long-run P(queue 1 busy)."""
    import stormpy
    import stormpy.gspn as sg

    start = time.perf_counter()
    builder = sg.GspnBuilder()
    builder.set_gspn_name(net.name)
    ids = {
        p.id: builder.add_place(capacity=None, initial_tokens=p.initial, name=p.id)
        for p in net.places
    }
    for t in net.transitions:
        if t.immediate:
            tid = builder.add_immediate_transition(t.priority, t.rate, t.id)
        else:
            servers = None if t.server is Server.INFINITE else 1
            tid = builder.add_timed_transition(0, t.rate, servers, t.id)
        for a in net.arcs:
            if a.target == t.id:
                builder.add_input_arc(ids[a.source], tid, a.weight)
            elif a.source == t.id:
                builder.add_output_arc(tid, ids[a.target], a.weight)
    jani, _ = sg.build_jani_model(builder.build_gspn())
    props = stormpy.parse_properties("LRAmax=? [ q1 > 0 ]", jani)
    model = stormpy.build_model(jani, props)
    result = stormpy.model_checking(model, props[0], environment=_storm_env())
    value = float(result.get_value(model.initial_states[0]))
    return value, time.perf_counter() - start, int(model.nr_states)


# -- the run -------------------------------------------------------------------


def run(exponent: int, with_storm: bool) -> dict[str, Any]:
    customers = CUSTOMERS[exponent]
    net = ring_net(customers)
    t0 = time.perf_counter()
    graph = build_graph(net, Semantics.GSPN)
    t1 = time.perf_counter()
    chain = tangible_chain(graph)
    t2 = time.perf_counter()
    steady = steady_state(chain)
    t3 = time.perf_counter()
    busy = probability(steady, (PlaceTest("q1"),))
    thr = throughput(steady)
    out: dict[str, Any] = {
        "customers": customers,
        "states": graph.states,
        "tangible": chain.size,
        "expected": tangible_count(customers),
        "explore_s": t1 - t0,
        "eliminate_s": t2 - t1,
        "solve_s": t3 - t2,
        "residual": steady.residual,
        "method": steady.method,
        "busy1": busy,
        "flow_check": abs(
            thr[net.transition_index["T0"]]
            - thr[net.transition_index["next"]]
            - thr[net.transition_index["skip"]]
        ),
    }
    if with_storm:
        pi, handover, secs = storm_ctmc(chain)
        out["storm_ctmc_build_s"] = handover
        out["storm_ctmc_solve_s"] = secs
        out["storm_ctmc_maxdiff"] = float(np.max(np.abs(pi - steady.distribution)))
        out["storm_ctmc_residual"] = float(np.max(np.abs(chain.generator.T @ pi)))
        value, secs, states = storm_gspn(net)
        out["storm_gspn_s"] = secs
        out["storm_gspn_states"] = states
        out["storm_gspn_busy1_diff"] = abs(value - busy)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--sizes", type=int, nargs="+", default=[4, 5, 6], choices=sorted(CUSTOMERS)
    )
    parser.add_argument("--no-storm", action="store_true")
    args = parser.parse_args()
    for exponent in args.sizes:
        result = run(exponent, not args.no_storm)
        print(
            f"10^{exponent}: " + ", ".join(f"{k}={_fmt(v)}" for k, v in result.items()), flush=True
        )


def _fmt(value: object) -> str:
    return f"{value:.3g}" if isinstance(value, float) else str(value)


if __name__ == "__main__":
    main()
