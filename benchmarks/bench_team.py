"""How a team's state space grows with its robots, and what symmetry would save.

Run by hand: ``python benchmarks/bench_team.py [--budget 900] [--max-states 30000000]
[--only keeper team] [--symmetry]``.

Teams: the keeper alone (specs/goalkeeper.gk, its whole role GKTask), the keeper
and one defender (specs/team.gk), the keeper and two defenders
(benchmarks/team_two_defenders.gk). For each, ``gkdsl check --format json`` and
``gkdsl analyze --format json`` run as the user runs them, each in its own child
under ``/usr/bin/time``: markings and edges of the reachability graph, wall
seconds and the child's peak resident memory. A command that runs past
``--budget`` seconds or its state limit (``--max-states`` for check,
``--analyze-max-states`` for analyze, lower because the chain and its LU take
about 2 KB per marking) is reported as such.

``--symmetry``: where two robots play one role, swapping them maps the team's
graph onto itself; a symmetry reduction would store one marking per orbit.
Counted on the graph (the markings and their swapped images, as place vectors),
for the test team tests/data/team/duo.gk (A and B play Chaser) and, when it fits,
the two defenders. The turn order (the first robot moves first) is not symmetric
for vanishing markings, so the count is given for tangible markings, where it is
exact, and for all markings.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TEAMS = {
    "keeper": ("keeper alone", "specs/goalkeeper.gk"),
    "team": ("keeper + defender", "specs/team.gk"),
    "three": ("keeper + 2 defenders", "benchmarks/team_two_defenders.gk"),
}


def _run(command: str, spec: str, budget: float, max_states: int) -> dict[str, object]:
    args = ["/usr/bin/time", "-f", "%e %M", sys.executable, "-m", "gkdsl", command, spec,
            "--format", "json", "--max-states", str(max_states)]
    started = time.perf_counter()
    try:
        done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=budget)
    except subprocess.TimeoutExpired:
        return {"status": f"over the {budget:.0f} s budget",
                "seconds": time.perf_counter() - started}
    wall, peak_kb = done.stderr.strip().splitlines()[-1].split()
    out: dict[str, object] = {"seconds": float(wall), "peak_mb": int(peak_kb) / 1024}
    if done.returncode not in (0, 1):
        out["status"] = done.stderr.strip().splitlines()[0][:100]
        return out
    doc = json.loads(done.stdout)
    out["status"] = "ok"
    out["states"] = doc.get("states") or doc.get("markings")
    out["edges"] = doc.get("edges")
    return out


def table(names: list[str], budget: float, max_states: int, analyze_max: int) -> None:
    print(f"{'team':<22} {'command':<8} {'markings':>11} {'edges':>11} {'wall s':>8} "
          f"{'peak MB':>8}  status")
    for key in names:
        label, spec = TEAMS[key]
        for command in ("check", "analyze"):
            # analyze holds ~2 KB per marking (the chain, its LU): a lower limit
            # stops it before it would take the machine's memory
            r = _run(command, spec, budget, max_states if command == "check" else analyze_max)
            states = f"{r['states']:,}" if r.get("states") else "-"
            edges = f"{r['edges']:,}" if r.get("edges") else "-"
            peak = f"{r['peak_mb']:.0f}" if "peak_mb" in r else "-"
            print(f"{label:<22} {command:<8} {states:>11} {edges:>11} "
                  f"{float(r['seconds']):>8.1f} {peak:>8}  {r['status']}", flush=True)


def symmetry(spec: str, a: str, b: str) -> None:
    """Markings, and orbits under swapping robots a and b, of the spec's graph."""
    import numpy as np

    from gkdsl.analysis.graph import Semantics
    from gkdsl.analysis.statespace.explorer import build_graph
    from gkdsl.compile.pipeline import ANALYSE, compile_spec

    net = compile_spec(ROOT / spec, passes=ANALYSE).net
    assert net is not None
    graph = build_graph(net, Semantics.GSPN, 50_000_000)
    index = {p.label: i for i, p in enumerate(net.places)}
    perm = np.arange(len(net.places))
    for label, i in index.items():
        other = _swap(label, a, b)
        if other in index:
            perm[i] = index[other]
    markings = graph.markings  # (states, places)
    swapped = markings[:, perm]
    rows = {m.tobytes(): s for s, m in enumerate(markings)}
    images = np.array([rows.get(m.tobytes(), -1) for m in swapped])
    tangible = ~graph.vanishing
    for name, mask in (("tangible", tangible), ("all", np.ones_like(tangible))):
        states = np.flatnonzero(mask)
        closed = images[states] >= 0
        fixed = int(np.count_nonzero(images[states] == states))
        orbits = (int(np.count_nonzero(closed)) + fixed) // 2 + int(np.count_nonzero(~closed))
        print(f"{spec} swap {a}<->{b}, {name} markings: {states.size:,}; orbits {orbits:,} "
              f"({fixed:,} fixed, {int(np.count_nonzero(~closed)):,} without their image); "
              f"a reduction would keep {orbits / max(states.size, 1):.1%}")


def _swap(label: str, a: str, b: str) -> str:
    for x, y in ((a, "\0"), (b, a), ("\0", b)):
        label = label.replace(f"{x}.", f"{y}.")
    return label


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--budget", type=float, default=900.0, help="seconds per command")
    p.add_argument("--max-states", type=int, default=30_000_000, help="for check")
    p.add_argument("--analyze-max-states", type=int, default=3_000_000)
    p.add_argument("--only", nargs="*", default=list(TEAMS), choices=list(TEAMS))
    p.add_argument("--symmetry", action="store_true")
    args = p.parse_args()
    if args.symmetry:
        symmetry("tests/data/team/duo.gk", "A", "B")
        if "three" in args.only:
            symmetry(TEAMS["three"][1], "Left", "Right")
        return
    table(args.only, args.budget, args.max_states, args.analyze_max_states)


if __name__ == "__main__":
    main()
