"""GKQ_learning (Gholami & Sadeghi Bigham 2018, sections 2.2, 4.2, 5): tabular
Q-learning, equation (3) of the paper, on the decision MDP (:mod:`gkdsl.analysis.learning.mdp`).

**Learning.** Tabular Q-learning, Q(s, a) += alpha (r(s, a) + gamma max_a' Q(s', a')
- Q(s, a)) (alpha = 1 is equation (3) literally), epsilon-greedy with random
tie-breaking, Q starting at zero; each episode samples the *same* MDP: the next
decision marking (or the end) is drawn from the exact distribution the MDP holds
(much faster than playing the token game, and the same process). Repeats use
independent streams spawned from one seed (numpy Generator), one per repeat
whichever process runs it (:mod:`gkdsl.analysis.fanout`); the Q-tables are
averaged and the learned policy is greedy on the average, ties going to the
option the spec weights most.
"""

from __future__ import annotations

import time
from bisect import bisect_right
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.fanout import SERIAL, Workers, fan_out
from gkdsl.analysis.learning.mdp import DecisionMDP
from gkdsl.analysis.learning.policy import greedy
from gkdsl.analysis.learning.settings import Settings

_BLOCK = 1 << 16  # uniforms drawn at a time by the learner


@dataclass(frozen=True)
class Learning:
    q: np.ndarray  # (rows,) averaged over the repeats
    tables: np.ndarray  # (repeats, rows)
    updates: np.ndarray  # (rows,) Q updates of each row, over all repeats
    checkpoints: tuple[int, ...]  # episodes done at each point of the curve
    snapshots: np.ndarray  # (repeats, points, D) greedy rows at each checkpoint
    truncated: int  # episodes stopped by max_steps, over all repeats
    steps: int  # decisions taken, over all repeats
    seconds: float


@dataclass(frozen=True)
class _Tables:
    """The MDP as plain Python lists: the learner's inner loop is pure Python."""

    first: list[int]
    succ: list[list[int]]  # next decision marking, -1 for the end of the episode
    cdf: list[list[float]]
    reward: list[float]
    start_succ: list[int]
    start_cdf: list[float]


def _tables(mdp: DecisionMDP) -> _Tables:
    def row(next_state: np.ndarray, end: float) -> tuple[list[int], list[float]]:
        nz = np.flatnonzero(next_state > 0)
        succ, p = nz.tolist(), next_state[nz].tolist()
        if end > 0:
            succ.append(-1)
            p.append(end)
        cdf = np.cumsum(p)
        cdf /= cdf[-1]
        out = cdf.tolist()
        out[-1] = 1.0
        return succ, out

    succ, cdf = [], []
    for r in range(mdp.rows):
        s, c = row(mdp.next_state[r], float(mdp.end[r].sum()))
        succ.append(s)
        cdf.append(c)
    ss, sc = row(mdp.start_state, float(mdp.start_end.sum()))
    return _Tables(first=mdp.first.tolist(), succ=succ, cdf=cdf, reward=mdp.reward.tolist(),
                   start_succ=ss, start_cdf=sc)


def _uniforms(rng: np.random.Generator) -> Iterator[float]:
    while True:
        yield from rng.random(_BLOCK).tolist()


def _q_run(tables: _Tables, mdp: DecisionMDP, s: Settings, rng: np.random.Generator,
           checkpoints: Sequence[int]) -> tuple[list[float], list[int], list[np.ndarray], int,
                                                 int]:
    """One repeat: ``s.episodes`` episodes of epsilon-greedy Q-learning."""
    first, succ, cdf, rew = tables.first, tables.succ, tables.cdf, tables.reward
    q = [0.0] * len(rew)
    best = [0.0] * (len(first) - 1)
    updates = [0] * len(rew)
    u = _uniforms(rng).__next__
    gamma, alpha, eps, cap = s.gamma, s.alpha, s.epsilon, s.max_steps
    snapshots: list[np.ndarray] = []
    marks = set(checkpoints)
    truncated = steps = 0
    for episode in range(1, s.episodes + 1):
        state = tables.start_succ[bisect_right(tables.start_cdf, u())]
        taken = 0
        while state >= 0:
            if taken == cap:
                truncated += 1
                break
            lo, hi = first[state], first[state + 1]
            if u() < eps:
                row = lo + int(u() * (hi - lo))
            else:
                top = best[state]
                tied = [r for r in range(lo, hi) if q[r] == top]
                row = tied[0] if len(tied) == 1 else tied[int(u() * len(tied))]
            nxt = succ[row][bisect_right(cdf[row], u())]
            target = rew[row] + gamma * best[nxt] if nxt >= 0 else rew[row]
            q[row] += alpha * (target - q[row])
            updates[row] += 1
            best[state] = max(q[lo:hi])
            state = nxt
            taken += 1
        steps += taken
        if episode in marks:
            snapshots.append(greedy(mdp, np.array(q)))
    return q, updates, snapshots, truncated, steps


@dataclass(frozen=True)
class _Repeat:
    """One repeat as a task: everything it reads, and its own stream."""

    tables: _Tables
    mdp: DecisionMDP
    settings: Settings
    stream: np.random.SeedSequence
    checkpoints: tuple[int, ...]


def _repeat(task: _Repeat) -> tuple[list[float], list[int], list[np.ndarray], int, int]:
    return _q_run(task.tables, task.mdp, task.settings, np.random.default_rng(task.stream),
                  task.checkpoints)


def q_learning(mdp: DecisionMDP, settings: Settings, workers: Workers = SERIAL) -> Learning:
    """``settings.repeats`` independent runs, seeded from one SeedSequence, shared
    among ``workers``."""
    started = time.perf_counter()
    tables = _tables(mdp)
    every = settings.curve_every
    checkpoints = tuple(sorted({*range(every, settings.episodes + 1, every), settings.episodes}))
    streams = np.random.SeedSequence(settings.seed).spawn(settings.repeats)
    tasks = [_Repeat(tables, mdp, settings, stream, checkpoints) for stream in streams]
    q_all, snaps = [], []
    updates = np.zeros(mdp.rows, dtype=np.int64)
    truncated = steps = 0
    for q, up, snapshots, cut, taken in fan_out(_repeat, tasks, workers):
        q_all.append(q)
        snaps.append(np.array(snapshots))
        updates += np.array(up, dtype=np.int64)
        truncated += cut
        steps += taken
    tables_q = np.array(q_all)
    return Learning(q=tables_q.mean(axis=0), tables=tables_q, updates=updates,
                    checkpoints=checkpoints, snapshots=np.array(snaps), truncated=truncated,
                    steps=steps, seconds=time.perf_counter() - started)
