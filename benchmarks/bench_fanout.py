"""``gkdsl sweep`` at --jobs 1, --jobs 2 and on a local Dask cluster.

Run by hand: ``python benchmarks/bench_fanout.py [--rounds 3] [--workers 2] [--team]``
(needs the dask extra).

The sweep is the paper's Fig. 7 as generated/experiments runs it: 11 weights of
KickOrCatch in the Leave Goal task, each measured exactly and by 2,000 simulated
runs. With ``--team``: specs/team.gk's Ball Interception (10,656 markings), 5
weights of the defender's PassOrClear, each exact and by 500 simulated runs.
Each round runs the whole command once per configuration, in rotating order,
as a fresh process; the cluster (``distributed.LocalCluster`` with ``--workers``
worker processes of one thread) is started once, before the rounds, and its
start-up is not timed. Prints the median wall time of each configuration, the
speed-up over --jobs 1 in the same run, and whether the CSV is byte-identical.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SWEEP = ["sweep", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--choice", "KickOrCatch",
         "--option", "T1", "--weights", "0:1:0.1", "--runs", "2000", "--seed", "7",
         "--horizon", "300", "--measure", "P(ever BallInGoal)"]
TEAM_SWEEP = ["sweep", "specs/team.gk", "--root", "Keeper.BallInterception", "--choice",
              "Back.PassOrClear", "--option", "PassBack", "--weights", "0:1:0.25", "--runs",
              "500", "--seed", "7", "--horizon", "300", "--measure", "P(ever BallInGoal)"]


def _run(sweep: list[str], extra: list[str]) -> tuple[float, str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "gkdsl", *sweep, *extra], cwd=ROOT, env=env,
                          capture_output=True, text=True, check=True)
    return time.perf_counter() - start, done.stdout


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--team", action="store_true", help="sweep the team spec instead")
    args = ap.parse_args()
    sweep = TEAM_SWEEP if args.team else SWEEP
    from distributed import LocalCluster

    # the cluster (its scheduler here, its workers in their processes) unpickles
    # gkdsl's tasks: this checkout's gkdsl, as the command imports it
    sys.path.insert(0, str(ROOT))
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT),
                                                             os.environ.get("PYTHONPATH")]))
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        configs = {"--jobs 1": ["--jobs", "1"],
                   f"--jobs {args.workers}": ["--jobs", str(args.workers)],
                   f"Dask, {args.workers} workers": ["--scheduler", cluster.scheduler_address]}
        times: dict[str, list[float]] = {name: [] for name in configs}
        outputs: dict[str, set[str]] = {name: set() for name in configs}
        names = list(configs)
        for r in range(args.rounds):
            for name in names[r % len(names):] + names[:r % len(names)]:
                seconds, out = _run(sweep, configs[name])
                times[name].append(seconds)
                outputs[name].add(out)
                print(f"round {r + 1}: {name}: {seconds:.2f} s", flush=True)
    base = statistics.median(times["--jobs 1"])
    same = len(set().union(*outputs.values())) == 1
    print(f"\n{args.rounds} rounds, medians; {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.1f}; CSV identical everywhere: {same}")
    print("| configuration | wall s | speed-up over --jobs 1 |\n|---|---|---|")
    for name in names:
        med = statistics.median(times[name])
        print(f"| {name} | {med:.2f} | {base / med:.2f}x |")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
