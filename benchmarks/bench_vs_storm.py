"""``gkdsl check`` against Storm's explicit builder, whole process against whole process.

Run by hand: ``python benchmarks/bench_vs_storm.py NET.pnml [NET.pnml ...] [--rounds 3]``.

The nets are PT nets of the Model Checking Contest (``model.pnml`` of a model's
folder); the contest publishes its models on the "models" page of mcc.lip6.fr. This
script fetches nothing: it takes the files' paths.

Each round runs both tools once per net, each as a fresh process, in alternating
order (gkdsl first in odd rounds, Storm first in even ones), so that load on a shared
machine falls on both alike:

- gkdsl: ``gkdsl check NET --semantics pt --format json``, the whole command
  (start-up, reading, exploring, bounds, deadlocks, liveness, invariants, report);
- Storm: a child Python that imports stormpy, reads the same PNML with gkdsl's
  reader (stormpy 2.0's `load_gspn_file` rejects contest PNML:
  "Unknown transition type"), builds it as a GSPN with every
  transition timed (rate 1, no capacities), translates it to JANI and builds the
  sparse explicit CTMC with ``stormpy.build_model``, as bench_statespace.py does.

Wall time is measured around the process; peak memory is the child's maximum
resident set, from ``os.wait4``. The table gives the medians of the rounds and the
ratios Storm / gkdsl of the medians (above 1: gkdsl is faster or smaller). Storm's
edge count is its matrix entries (parallel edges merged, self-loops on dead markings).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_ENTRY = "import sys; from gkdsl.cli.main import main; sys.exit(main())"


@dataclass(frozen=True)
class Run:
    seconds: float
    peak_mb: float
    states: int
    edges: int
    ok: bool
    note: str = ""


def _env(root: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(root), env.get("PYTHONPATH")]))
    return env


_ROOT = [ROOT]  # the checkout whose gkdsl is measured (--gkdsl), this one by default


def _run(argv: list[str], timeout: float, root: Path = ROOT) -> tuple[float, float, int, str]:
    """Wall seconds, peak resident MB, exit status and stdout of one child process
    that imports gkdsl from the checkout ``root`` (stdout ends with its last line of
    stderr when it failed)."""
    with tempfile.TemporaryFile("w+") as err:
        start = time.perf_counter()
        proc = subprocess.Popen(argv, env=_env(root), stdout=subprocess.PIPE, stderr=err,
                                text=True)
        timer = threading.Timer(timeout, proc.kill)
        timer.start()
        assert proc.stdout is not None
        out = proc.stdout.read()
        # reap the child here, not through Popen: wait4 returns this child's own rusage
        _, status, usage = os.wait4(proc.pid, 0)
        seconds = time.perf_counter() - start
        timer.cancel()
        proc.stdout.close()
        code = proc.returncode = os.waitstatus_to_exitcode(status)
        if code not in (0, 1):
            err.seek(0)
            lines = err.read().strip().splitlines() or ["(no message)"]
            out += "\n" + lines[-1][:200]
    return seconds, usage.ru_maxrss / 1024.0, code, out


def gkdsl(net: Path, max_states: int, timeout: float) -> Run:
    argv = [sys.executable, "-c", _ENTRY, "check", str(net), "--semantics", "pt",
            "--format", "json", "--max-states", str(max_states)]
    seconds, peak, code, out = _run(argv, timeout, _ROOT[0])
    try:
        report = json.loads(out)
        report = report[0] if isinstance(report, list) else report
        return Run(seconds, peak, int(report["states"]), int(report["edges"]), code in (0, 1))
    except (ValueError, KeyError, IndexError):
        return Run(seconds, peak, 0, 0, False, f"exit {code}: {out.strip()[-200:]}")


def storm(net: Path, timeout: float) -> Run:
    argv = [sys.executable, str(Path(__file__).resolve()), "--storm-child", str(net)]
    seconds, peak, code, out = _run(argv, timeout)
    try:
        states, edges = (int(x) for x in out.split())
        return Run(seconds, peak, states, edges, code == 0)
    except ValueError:
        return Run(seconds, peak, 0, 0, False, f"exit {code}: {out.strip()[-200:]}")


def storm_child(path: Path) -> None:
    """The Storm side, run as its own process: read, build the GSPN, JANI, explicit CTMC."""
    import stormpy
    from storm_net import storm_jani

    from gkdsl.net.pnml.read import read_pnml

    jani = storm_jani(read_pnml(path), path.parent.name or path.stem)
    model = stormpy.build_model(jani)
    print(model.nr_states, model.nr_transitions)


def _name(net: Path) -> str:
    return net.parent.name if net.name == "model.pnml" else net.stem


def _median(runs: list[Run], attr: str) -> float:
    return statistics.median(getattr(r, attr) for r in runs)


def _cell(runs: list[Run]) -> str:
    if not all(r.ok for r in runs):
        bad = next(r for r in runs if not r.ok)
        return f"failed ({bad.note})"
    return f"{_median(runs, 'seconds'):.2f} s, {_median(runs, 'peak_mb'):,.0f} MB"


def report(results: dict[str, tuple[list[Run], list[Run]]], rounds: int) -> None:
    print(f"\n{rounds} paired rounds, medians; {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.1f}\n")
    print("| net | markings | edges (gkdsl / Storm) | gkdsl check | Storm build (stormpy) "
          "| ratio (time) | ratio (memory) |")
    print("|---|---|---|---|---|---|---|")
    for name, (ours, theirs) in results.items():
        fine = all(r.ok for r in ours) and all(r.ok for r in theirs)
        time_ratio = (f"{_median(theirs, 'seconds') / _median(ours, 'seconds'):.1f}x"
                      if fine else "-")
        mem_ratio = (f"{_median(theirs, 'peak_mb') / _median(ours, 'peak_mb'):.2f}x"
                     if fine else "-")
        states = max(r.states for r in ours + theirs)
        edges = f"{ours[0].edges:,} / {theirs[0].edges:,}"
        print(f"| {name} | {states:,} | {edges} | {_cell(ours)} | {_cell(theirs)} "
              f"| {time_ratio} | {mem_ratio} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("nets", type=Path, nargs="*", metavar="NET.pnml")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--max-states", type=int, default=50_000_000)
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per process")
    ap.add_argument("--gkdsl", type=Path, default=ROOT, metavar="CHECKOUT",
                    help="measure the gkdsl of this checkout (default: this one)")
    ap.add_argument("--storm-child", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    _ROOT[0] = args.gkdsl.resolve()
    if args.storm_child is not None:
        storm_child(args.storm_child)
        return 0
    if not args.nets:
        ap.error("give the nets' model.pnml paths (the contest's models: mcc.lip6.fr)")
    results: dict[str, tuple[list[Run], list[Run]]] = {}
    for net in args.nets:
        ours: list[Run] = []
        theirs: list[Run] = []
        for r in range(args.rounds):
            for tool in ("gkdsl", "storm") if r % 2 == 0 else ("storm", "gkdsl"):
                if tool == "gkdsl":
                    ours.append(gkdsl(net, args.max_states, args.timeout))
                else:
                    theirs.append(storm(net, args.timeout))
            o, t = ours[-1], theirs[-1]
            print(f"{_name(net)} round {r + 1}: gkdsl {o.seconds:.2f} s {o.peak_mb:.0f} MB"
                  f" {o.states:,} markings; Storm {t.seconds:.2f} s {t.peak_mb:.0f} MB"
                  f" {t.states:,} states", *(x.note for x in (o, t) if not x.ok), flush=True)
        results[_name(net)] = (ours, theirs)
    report(results, args.rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
