"""Benchmark of gkdsl's reachability-graph builder against stormpy and pm4py.

Run by hand: ``python benchmarks/bench_statespace.py [--repeat 5] [--pm4py-budget 180]
[--no-storm] [--no-pm4py] [--scale 6]``.

Nets: the two largest Model Checking Contest nets in tests/data/mcc
(Philosophers-PT-000010: 59,049 markings; RobotManipulation-PT-00005: 184,756),
plus RobotManipulation scaled up by its parameter (``--scale N`` gives initial
marking 2N, 2N, 2N+1, as the MCC family does) to show a net of millions of markings.

Each measurement runs in a fresh child process, so that one tool's memory does not
count against another's: the time is the best of ``--repeat`` builds (the machine
may be shared), the peak is the growth of the child's maximum resident set during
its first build. For gkdsl the script also reports tracemalloc's peak (numpy's
arrays are traced) and the bytes the exploration holds per stored marking.

Peers, both optional: stormpy builds the net as a GSPN with every transition timed
(rate 1, unbounded places), translated to JANI outside the timing, then
``stormpy.build_model`` (the sparse, explicit builder) is timed; its CTMC merges
parallel edges and adds self-loops on dead markings, so its transition count
differs. pm4py's ``construct_reachability_graph`` is pure Python; it runs under a
time budget and, if it does not finish, its rate over the markings it expanded is
shown instead, marked as such.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import multiprocessing as mp
import resource
import sys
import time
import tracemalloc
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from _mcc_loader import MCC_DIR, load  # noqa: E402

from gkdsl.net.model import Net  # noqa: E402

NETS = ("Philosophers-PT-000010", "RobotManipulation-PT-00005")


@dataclass
class Result:
    tool: str
    net: str
    states: int = 0
    edges: int = 0
    seconds: float = 0.0
    peak_mb: float = 0.0
    note: str = ""
    finished: bool = True
    traced_mb: float = 0.0
    per_marking: float = 0.0
    cpu: float = 0.0  # best process CPU time: steadier than wall time on a shared machine


def _net(name: str) -> Net:
    if name.startswith("RobotManipulation-x"):
        n = int(name.rsplit("x", 1)[1])
        base = load(MCC_DIR / "RobotManipulation-PT-00005.pnml")
        start = {"r_stopped": 2 * n, "access": 2 * n, "p_i1": 2 * n + 1}
        places = tuple(dataclasses.replace(p, initial=start.get(p.id, 0)) for p in base.places)
        return base.with_nodes(places=places)
    return load(MCC_DIR / f"{name}.pnml")


def _status_mb(key: str) -> float | None:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(key + ":"):
                return int(line.split()[1]) / 1024.0  # kB
    except OSError:
        pass
    return None


def _peak_start() -> float:
    """Start a peak-memory window; return the resident size it starts from (MB)."""
    with contextlib.suppress(OSError):  # Linux: "5" resets the RSS high-water mark
        Path("/proc/self/clear_refs").write_text("5")
    rss = _status_mb("VmRSS")
    return rss if rss is not None else _max_rss_mb()


def _peak_since(start: float) -> float:
    """Growth of the resident high-water mark since :func:`_peak_start` (MB)."""
    hwm = _status_mb("VmHWM")
    return (hwm if hwm is not None else _max_rss_mb()) - start


def _max_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


# -- the measurements, each run in a child process -------------------------------------


def _gkdsl(name: str, repeat: int) -> Result:
    from gkdsl.analysis.graph import Semantics
    from gkdsl.analysis.statespace.bounds import place_bounds
    from gkdsl.analysis.statespace.explorer import Explorer, build_graph

    net = _net(name)
    place_bounds(net)  # warm scipy's import, outside the timing
    base = _peak_start()
    best, cpu, peak = float("inf"), float("inf"), 0.0
    for i in range(repeat):
        start, cpu_start = time.perf_counter(), time.process_time()
        # The explorer is build_graph's body; it also tells its footprint.
        explorer = Explorer(net, Semantics.PT, 50_000_000, None)
        graph = explorer.run()
        best = min(best, time.perf_counter() - start)
        cpu = min(cpu, time.process_time() - cpu_start)
        if i == 0:
            peak = _peak_since(base)
    tracemalloc.start()
    build_graph(net, max_states=50_000_000)
    traced = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    return Result(
        "gkdsl",
        name,
        graph.states,
        graph.edges,
        best,
        peak,
        traced_mb=traced,
        per_marking=explorer.footprint / graph.states,
        cpu=cpu,
    )


def _stormpy(name: str, repeat: int) -> Result:
    import stormpy
    from storm_net import storm_jani

    jani = storm_jani(_net(name), name)
    base = _peak_start()
    best, cpu, peak = float("inf"), float("inf"), 0.0
    for i in range(repeat):
        start, cpu_start = time.perf_counter(), time.process_time()
        model = stormpy.build_model(jani)
        best = min(best, time.perf_counter() - start)
        cpu = min(cpu, time.process_time() - cpu_start)
        if i == 0:
            peak = _peak_since(base)
    note = f"CTMC, {model.nr_transitions:,} matrix entries"
    edges = int(model.nr_transitions)
    return Result("stormpy", name, model.nr_states, edges, best, peak, note, cpu=cpu)


def _pm4py(name: str, budget: float) -> Result:
    from pm4py.objects.petri_net.obj import Marking, PetriNet
    from pm4py.objects.petri_net.utils import petri_utils
    from pm4py.objects.petri_net.utils import reachability_graph as rg

    net = _net(name)
    pn = PetriNet(name)
    nodes: dict[str, Any] = {}
    for p in net.places:
        nodes[p.id] = PetriNet.Place(p.id)
        pn.places.add(nodes[p.id])
    for t in net.transitions:
        nodes[t.id] = PetriNet.Transition(t.id, t.label)
        pn.transitions.add(nodes[t.id])
    for arc in net.arcs:
        petri_utils.add_arc_from_to(nodes[arc.source], nodes[arc.target], pn, weight=arc.weight)
    marking = Marking()
    for p in net.places:
        if p.initial:
            marking[nodes[p.id]] = p.initial
    base = _peak_start()
    start, cpu_start = time.perf_counter(), time.process_time()
    # construct_reachability_graph is exactly these two calls; split so that a run cut
    # short by the budget can be told from a finished one.
    params = {rg.Parameters.MAX_ELAB_TIME: budget}
    incoming, outgoing, _ = rg.marking_flow_petri(pn, marking, parameters=params)
    finished = len(outgoing) == len(incoming)
    edges = sum(len(v) for v in outgoing.values())
    if finished:
        rg.construct_reachability_graph_from_flow(incoming, outgoing, parameters=params)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    note = "" if finished else f"did not finish in {budget:.0f} s: rate over expanded markings"
    peak = _peak_since(base)
    return Result("pm4py", name, len(outgoing), edges, seconds, peak, note, finished, cpu=cpu)


def _child(kind: str, name: str, arg: float, queue: Any) -> None:
    try:
        if kind == "gkdsl":
            queue.put(_gkdsl(name, int(arg)))
        elif kind == "stormpy":
            queue.put(_stormpy(name, int(arg)))
        else:
            queue.put(_pm4py(name, arg))
    except Exception as exc:  # a peer missing or failing must not stop the table
        queue.put(Result(kind, name, note=f"failed: {type(exc).__name__}: {exc}", finished=False))


def measure(kind: str, name: str, arg: float) -> Result:
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(kind, name, arg, queue))
    proc.start()
    result: Result = queue.get()
    proc.join()
    return result


# -- the report ----------------------------------------------------------------------------


def _available(module: str) -> bool:
    try:
        __import__(module)
    except ImportError:
        return False
    return True


def _row(r: Result) -> str:
    rate = r.states / r.seconds if r.seconds else 0.0
    extra = ""
    if r.tool == "gkdsl":
        extra = f"  traced peak {r.traced_mb:7.1f} MB, {r.per_marking:5.1f} B/marking held"
    if r.note:
        extra += f"  ({r.note})"
    return (
        f"{r.net:28s} {r.tool:8s} {r.states:>11,} {r.edges:>12,} {r.seconds:9.3f} "
        f"{r.cpu:8.3f} {rate:>12,.0f} {r.peak_mb:9.1f}{extra}"
    )


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="builds per tool, best time kept")
    ap.add_argument("--pm4py-budget", type=float, default=180.0, help="seconds per net")
    ap.add_argument("--no-storm", action="store_true")
    ap.add_argument("--no-pm4py", action="store_true")
    ap.add_argument(
        "--scale", type=int, nargs="*", default=[6], help="RobotManipulation parameters to add"
    )
    args = ap.parse_args(argv)
    storm = not args.no_storm and _available("stormpy")
    pm4py = not args.no_pm4py and _available("pm4py")
    if not args.no_storm and not storm:
        print("stormpy is not installed (pip install stormpy): skipped")
    if not args.no_pm4py and not pm4py:
        print("pm4py is not installed (pip install pm4py): skipped")
    nets = list(NETS) + [f"RobotManipulation-x{n}" for n in args.scale]
    head = f"{'net':28s} {'tool':8s} {'states':>11s} {'edges':>12s} {'seconds':>9s}"
    print(f"{head} {'cpu s':>8s} {'states/s':>12s} {'peak MB':>9s}")
    results: list[Result] = []
    pm4py_failed = False
    for name in nets:
        row = [measure("gkdsl", name, args.repeat)]
        if storm:
            row.append(measure("stormpy", name, args.repeat))
        skipped = pm4py and name in NETS and pm4py_failed
        if pm4py and name in NETS and not pm4py_failed:
            r = measure("pm4py", name, args.pm4py_budget)
            pm4py_failed = not r.finished  # the larger nets would not finish either
            row.append(r)
        for r in row:
            print(_row(r), flush=True)
        if skipped:
            print(f"{name:28s} pm4py    skipped: it did not finish the smaller net")
        results.extend(row)
    _ratios(results)


def _ratios(results: list[Result]) -> None:
    print("\nratios (peer / gkdsl: wall time, CPU time, peak memory):")
    ours = {r.net: r for r in results if r.tool == "gkdsl"}
    for r in results:
        mine = ours[r.net]
        if r.tool == "gkdsl" or not r.seconds or r.note.startswith("failed"):
            continue
        if r.finished:
            speed, cpu = r.seconds / mine.seconds, r.cpu / mine.cpu
            tag = ""
        else:  # compare rates: the peer explored only part of the net
            speed = (mine.states / mine.seconds) / (r.states / r.seconds)
            cpu = (mine.states / mine.cpu) / (r.states / r.cpu)
            tag = " (by states/s; the peer did not finish)"
        memory = r.peak_mb / mine.peak_mb if mine.peak_mb > 0 else float("nan")
        print(
            f"  {r.net:28s} vs {r.tool:8s} {speed:7.1f}x faster (wall), {cpu:7.1f}x (CPU),"
            f" memory {memory:5.2f}x{tag}"
        )


if __name__ == "__main__":
    main()
