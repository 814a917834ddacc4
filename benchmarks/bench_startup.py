"""Start-up of the command line, whole process against whole process.

Run by hand: ``python benchmarks/bench_startup.py [--rounds 21]``.

Each round starts, in turn, the peer ``python -c "import lark, jinja2"`` (the two
libraries every spec command needs, so the floor a compiler in Python pays) and each
gkdsl command below as a fresh process, and times it to exit. The order inside a
round rotates, so that a burst of load on a shared machine falls on every command
alike. Prints the median wall time of each and its ratio to the peer's median, and
the modules of the scientific stack a command imported (none is the goal for
``--version`` and ``explain``). Exits 1 when ``gkdsl --version`` takes more than
``--bar`` (1.5) times the peer.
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
HEAVY = ("numpy", "scipy", "sympy", "networkx", "lark", "jinja2")

# What the `gkdsl` console script runs, spelled out so that the benchmark measures
# this checkout whatever is installed.
_ENTRY = "import sys; from gkdsl.cli.main import main; sys.exit(main())"
_PROBE = ("import sys, runpy; sys.argv = ['gkdsl', *sys.argv[1:]]\n"
          "from gkdsl.cli.main import main\n"
          "try: main()\n"
          "finally: print(' '.join(m for m in {heavy!r} if m in sys.modules) or '-',"
          " file=sys.stderr)")

PEER = ("import lark, jinja2", [sys.executable, "-c", "import lark, jinja2"])
COMMANDS = (
    ("gkdsl --version", ["--version"]),
    ("gkdsl explain", ["explain"]),
    ("gkdsl explain GK503", ["explain", "GK503"]),
    ("gkdsl --help", ["--help"]),
)


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return env


def _time(argv: list[str], env: dict[str, str]) -> float:
    start = time.perf_counter()
    subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   check=False)
    return time.perf_counter() - start


def _heavy(args: list[str], env: dict[str, str]) -> str:
    probe = _PROBE.format(heavy=HEAVY)
    done = subprocess.run([sys.executable, "-c", probe, *args], env=env, check=False,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return done.stderr.strip().splitlines()[-1] if done.stderr.strip() else "?"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=21)
    ap.add_argument("--bar", type=float, default=1.5)
    args = ap.parse_args()
    env = _env()
    runs = [PEER] + [(name, [sys.executable, "-c", _ENTRY, *a]) for name, a in COMMANDS]
    times: dict[str, list[float]] = {name: [] for name, _ in runs}
    for _, argv in runs:  # warm the file cache once, untimed
        _time(argv, env)
    for r in range(args.rounds):
        order = runs[r % len(runs):] + runs[:r % len(runs)]
        for name, argv in order:
            times[name].append(_time(argv, env))
    peer = statistics.median(times[PEER[0]])
    print(f"{args.rounds} rounds, medians; Python {sys.version.split()[0]}, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    print(f"{'command':28} {'median ms':>10} {'vs peer':>8}  heavy modules imported")
    print(f"{'python -c ' + repr(PEER[0]):28} {peer * 1e3:10.1f} {1.0:7.2f}x")
    ratio_version = 0.0
    for name, a in COMMANDS:
        med = statistics.median(times[name])
        ratio = med / peer
        if name == "gkdsl --version":
            ratio_version = ratio
        print(f"{name:28} {med * 1e3:10.1f} {ratio:7.2f}x  {_heavy(a, env)}")
    return 0 if ratio_version <= args.bar else 1


if __name__ == "__main__":
    sys.exit(main())
