"""Benchmark of ``gkdsl learn`` on the goalkeeper: GKQ_learning at the paper's size.

Run by hand: ``python benchmarks/bench_learn.py [--root BallInterception]
[--episodes 10000] [--repeats 10] [--budget 60]``.

Times, best of ``--repeat`` runs each: building the decision MDP (compile, the GSPN
reachability graph, the sparse LU of the embedded chain), solving it exactly
(policy iteration, checked by value iteration to 1e-10), and Q-learning
(``--repeats`` x ``--episodes`` episodes, which sample the next decision marking
from the exact distributions). Prints each time, the learning time over the exact
solver's, and the decisions learned per second. Exits 1 when learning takes longer
than ``--budget`` seconds (a minute, the requirement).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gkdsl.analysis.learning.optimum import solve_optimal  # noqa: E402
from gkdsl.analysis.learning.policy import deterministic, evaluate, greedy  # noqa: E402
from gkdsl.analysis.learning.qlearning import q_learning  # noqa: E402
from gkdsl.analysis.learning.settings import (  # noqa: E402
    DEFAULT_EPISODES,
    DEFAULT_REPEATS,
    Settings,
)
from gkdsl.analysis.learning.unit import unit_mdp  # noqa: E402
from gkdsl.compile.pipeline import compile_spec  # noqa: E402

SPEC = Path(__file__).resolve().parents[1] / "specs" / "goalkeeper.gk"
T = TypeVar("T")


def best_of(repeat: int, work: Callable[[], T]) -> tuple[float, T]:
    times, result = [], None
    for _ in range(repeat):
        started = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - started)
    assert result is not None
    return min(times), result


def main() -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--root", default="BallInterception")
    parser.add_argument("--episodes", type=int, default=DEFAULT_EPISODES)
    parser.add_argument("--repeats", type=int, default=DEFAULT_REPEATS)
    parser.add_argument("--repeat", type=int, default=3, help="timed runs; the best counts")
    parser.add_argument("--budget", type=float, default=60.0, help="seconds allowed to learn")
    args = parser.parse_args()

    build, (mdp, _) = best_of(args.repeat, lambda: unit_mdp(compile_spec(SPEC, args.root)))
    settings = Settings(episodes=args.episodes, repeats=args.repeats)
    exact, optimum = best_of(args.repeat, lambda: solve_optimal(mdp, settings.gamma))
    learning_time, learned = best_of(args.repeat, lambda: q_learning(mdp, settings))
    chosen = greedy(mdp, learned.q)
    agree = int(sum(bool(optimum.optimal_rows[r]) for r in chosen))
    mine, best = (evaluate(mdp, deterministic(mdp, rows), settings.gamma).visits
                  for rows in (chosen, optimum.chosen))
    visits = mine + best
    missed = int(sum(not optimum.optimal_rows[r] and visits[d] > 0 for d, r in enumerate(chosen)))
    m = mdp.markings
    print(f"goalkeeper, task {args.root}: {m['states']:,} markings, {mdp.size} decision "
          f"markings, {mdp.rows} state-option pairs")
    print(f"  build the decision MDP (compile, graph, LU): {build:8.3f} s")
    print(f"  exact solve (policy iteration {optimum.policy_iterations} steps, value "
          f"iteration {optimum.value_iterations} sweeps): {exact:8.4f} s")
    print(f"  Q-learning, {args.repeats} x {args.episodes:,} episodes "
          f"({learned.steps:,} decisions): {learning_time:8.3f} s "
          f"({learned.steps / learning_time:,.0f} decisions/s)")
    print(f"  learning / exact solve: {learning_time / exact:,.0f}x; "
          f"learning / (build + exact): {learning_time / (build + exact):,.1f}x")
    print(f"  learned policy optimal at {agree} of {mdp.size} decision markings; "
          f"not optimal at {missed} that the learned or the optimal policy reaches")
    if learning_time > args.budget:
        print(f"FAIL: learning took {learning_time:.1f} s, over the {args.budget:g} s budget")
        return 1
    print(f"ok: under the {args.budget:g} s budget")
    return 0


if __name__ == "__main__":
    sys.exit(main())
