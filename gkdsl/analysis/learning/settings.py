"""The settings of a learning run: the defaults of ``gkdsl learn`` and the frozen
:class:`Settings`. Imports nothing heavy, so the command line reads the defaults
without loading numpy."""

from __future__ import annotations

from dataclasses import dataclass

DEFAULT_EPISODES = 10_000
DEFAULT_REPEATS = 10
DEFAULT_GAMMA = 0.8
DEFAULT_ALPHA = 0.1
DEFAULT_EPSILON = 0.2
DEFAULT_MAX_STEPS = 1_000  # decisions per episode
DEFAULT_CURVE_EVERY = 500  # episodes between two points of the learning curve
DEFAULT_RUNS = 10_000  # simulated episodes per policy for the Monte Carlo estimate
MIN_WEIGHT = 1e-6  # stands for 0 in a written spec (GK301 forbids 0)


@dataclass(frozen=True)
class Settings:
    """What one run of ``gkdsl learn`` is given besides the task: its flags."""

    episodes: int = DEFAULT_EPISODES
    repeats: int = DEFAULT_REPEATS
    gamma: float = DEFAULT_GAMMA
    alpha: float = DEFAULT_ALPHA
    epsilon: float = DEFAULT_EPSILON
    seed: int = 0
    max_steps: int = DEFAULT_MAX_STEPS
    curve_every: int = DEFAULT_CURVE_EVERY
    temperature: float | None = None
    runs: int = DEFAULT_RUNS  # simulated episodes per policy; 0: no simulation
    min_weight: float = MIN_WEIGHT
