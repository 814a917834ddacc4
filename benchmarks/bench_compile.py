"""Benchmark of ``gkdsl compile`` on generated specs of 10 to 10,000 actions.

Run by hand: ``python benchmarks/bench_compile.py [--sizes 10 100 1000 10000]
[--repeat 5] [--profile 1000]``.

Each spec has, for ``n`` actions: ``n`` predicates (one effect each), ``n // 10``
exclusive groups of three members (so effect variants are generated), ``n // 2``
environment events, and one task per block of ten actions. A block is a choice
point between two branches of five actions each; the root task runs every block
in a loop that never ends. So the plan runs every action, the coordinator has
``n / 10`` sub-task expansions and ``n / 10`` choice points, and the net grows in
proportion to ``n``.

For every size the script times, best of ``--repeat`` runs, ``compile_spec`` (parse,
resolve, layers, merge, layout) plus rendering the merged net as PNML, and prints
the time per action and, from one size to the next, the ratio of the times
divided by the ratio of the sizes ("growth"): about 1 for linear growth, about
10 for quadratic growth over a tenfold step. ``--profile N`` runs cProfile on the
size ``N`` and prints the functions with the most cumulative and internal time.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gkdsl.compile.emit import Format, render  # noqa: E402
from gkdsl.compile.pipeline import compile_spec  # noqa: E402

BLOCK = 10  # actions per sub-task
GROUP_EVERY = 10  # one exclusive group of three per this many actions


def generate(n: int) -> str:
    """A valid spec with ``n`` actions (``n`` a positive multiple of 10)."""
    if n < BLOCK or n % BLOCK:
        raise ValueError(f"the number of actions must be a positive multiple of {BLOCK}")
    out: list[str] = [f"model Bench{n}", ""]
    groups = n // GROUP_EVERY
    out += [f"predicate P{i}" + (" = true" if i % 3 == 0 else "") for i in range(n)]
    for g in range(groups):
        out.append(f"predicate Z{g}_0 = true, Z{g}_1, Z{g}_2")
        out.append(f"exclusive Zone{g} {{ Z{g}_0, Z{g}_1, Z{g}_2 }}")
    out.append("")
    for e in range(n // 2):  # the environment undoes what the actions achieve
        p = 2 * e
        rate = 0.1 + e % 7 / 10
        out.append(f"event E{e} {{ when P{p}, not P{p + 1} then not P{p} rate {rate:g} }}")
    out.append("")
    for a in range(n):
        g = a // GROUP_EVERY
        if a % GROUP_EVERY == 0:  # moves its zone, split into one variant per member
            out.append(f"action A{a} {{ running not P{a} effects P{a}, Z{g}_{a % 3} "
                       f"rate {{ P{a}: 1.5, Z{g}_{a % 3}: 0.5 }} }}")
        elif a % 2:
            out.append(f"action A{a} {{ running P{a - 1} effects P{a} rate {1 + a % 5} }}")
        else:
            out.append(f"action A{a} {{ effects not P{a} rate 2.5 }}")
    out.append("")
    for b in range(n // BLOCK):
        first = [f"do A{b * BLOCK + i}" for i in range(BLOCK // 2)]
        second = [f"do A{b * BLOCK + i}" for i in range(BLOCK // 2, BLOCK)]
        out.append(f"task Block{b} {{")
        out.append(f"    choose Pick{b} {{")
        out.append(f"        Left weight 0.6: {{ {' '.join(first)} }}")
        out.append(f"        Right weight 0.4: {{ {' '.join(second)} }}")
        out.append("    }")
        out.append("}")
    out.append("task Main {")
    out.append("    repeat {")
    out += [f"        do Block{b}" for b in range(n // BLOCK)]
    out.append("    }")
    out.append("}")
    out.append("root Main")
    return "\n".join(out) + "\n"


@dataclass(frozen=True)
class Result:
    actions: int
    places: int
    transitions: int
    arcs: int
    best: float  # seconds


def compile_and_render(path: Path) -> tuple[int, int, int]:
    unit = compile_spec(path)
    assert unit.net is not None
    render(unit.net, Format.PNML)
    return len(unit.net.places), len(unit.net.transitions), len(unit.net.arcs)


def measure(n: int, repeat: int, directory: Path) -> Result:
    path = directory / f"bench{n}.gk"
    path.write_text(generate(n), encoding="utf-8")
    best = float("inf")
    sizes = (0, 0, 0)
    for _ in range(repeat):
        start = time.perf_counter()
        sizes = compile_and_render(path)
        best = min(best, time.perf_counter() - start)
    return Result(n, *sizes, best)


def table(results: list[Result]) -> str:
    rows = [f"{'actions':>8} {'places':>8} {'trans.':>8} {'arcs':>8} {'best s':>9} "
            f"{'ms/action':>10} {'time ratio':>11} {'growth':>7}"]
    previous: Result | None = None
    for r in results:
        ratio = growth = ""
        if previous is not None:
            t = r.best / previous.best
            ratio = f"{t:.1f}x"
            growth = f"{t / (r.actions / previous.actions):.2f}"
        rows.append(f"{r.actions:>8} {r.places:>8} {r.transitions:>8} {r.arcs:>8} "
                    f"{r.best:>9.3f} {1000 * r.best / r.actions:>10.3f} {ratio:>11} {growth:>7}")
        previous = r
    return "\n".join(rows)


def profile(n: int, directory: Path, top: int = 25) -> str:
    path = directory / f"bench{n}.gk"
    path.write_text(generate(n), encoding="utf-8")
    profiler = cProfile.Profile()
    profiler.enable()
    compile_and_render(path)
    profiler.disable()
    out = io.StringIO()
    stats = pstats.Stats(profiler, stream=out)
    stats.sort_stats("tottime").print_stats(top)
    stats.sort_stats("cumulative").print_stats(top)
    return out.getvalue()


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000, 10000])
    parser.add_argument("--repeat", type=int, default=5, help="runs per size; the best counts")
    parser.add_argument("--profile", type=int, metavar="N", help="profile the size N instead")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        directory = Path(tmp)
        if args.profile:
            print(profile(args.profile, directory))
            return
        results = []
        for n in args.sizes:
            # the largest size takes long when growth is not linear: fewer repeats
            repeat = args.repeat if n <= 1000 else max(1, args.repeat // 3)
            results.append(measure(n, repeat, directory))
            print(f"  {n} actions: {results[-1].best:.3f} s", file=sys.stderr, flush=True)
        print(table(results))


if __name__ == "__main__":
    main()
