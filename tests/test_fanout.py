"""Independent runs fanned out over processes and over a Dask cluster give the same
figures, bit for bit, as one process: sweep, simulate and learn at --jobs 1, 2 and
on a local Dask cluster of two worker processes."""

from __future__ import annotations

import functools
from collections.abc import Iterator
from pathlib import Path

import pytest
from util import run_gkdsl

from gkdsl.analysis.fanout import Workers, fan_out
from gkdsl.analysis.quantitative import tokengame

distributed = pytest.importorskip("distributed")

SWEEP = ("sweep", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--choice", "KickOrCatch",
         "--option", "T1", "--weights", "0:1:0.5", "--runs", "600", "--horizon", "60",
         "--measure", "P(ever BallInGoal)")
# more runs than one batch, so that the batches really are shared out
SIMULATE = ("simulate", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--runs",
            str(2 * tokengame.BATCH + 7), "--horizon", "40", "--format", "json")

LEARN = ("learn", "specs/goalkeeper.gk", "--repeats", "3", "--episodes", "1500", "--runs", "400",
         "--format", "json")


@pytest.fixture(scope="module")
def scheduler() -> Iterator[str]:
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    try:
        yield cluster.scheduler_address
    finally:
        cluster.close()


def _outputs(command: tuple[str, ...], scheduler: str) -> list[str]:
    out = []
    for extra in (("--jobs", "1"), ("--jobs", "2"), ("--scheduler", scheduler)):
        result = run_gkdsl(*command, *extra)
        assert result.returncode == 0, result.stderr
        out.append(result.stdout)
    return out


@pytest.mark.parametrize("command", [SWEEP, SIMULATE, LEARN], ids=["sweep", "simulate", "learn"])
def test_same_figures_whatever_the_workers(command: tuple[str, ...], scheduler: str) -> None:
    one, two, dask = _outputs(command, scheduler)
    assert one == two == dask
    assert one.strip()


def test_learn_quotes_the_command_without_where_it_ran(tmp_path: Path) -> None:
    out = tmp_path / "learned.gk"
    result = run_gkdsl(*LEARN[:-2], "--jobs", "2", "-o", out)
    assert result.returncode == 0, result.stderr
    header = out.read_text(encoding="utf-8")
    assert "--repeats 3" in header and "--jobs" not in header


def _square_and_tag(x: int, tag: str) -> tuple[int, str]:
    return x * x, tag


def test_fan_out_keeps_task_order(scheduler: str) -> None:
    work = functools.partial(_square_and_tag, tag="t")
    expected = [(i * i, "t") for i in range(9)]
    assert fan_out(work, range(9), Workers(1)) == expected  # type: ignore[arg-type]
    assert fan_out(work, list(range(9)), Workers(2)) == expected
    assert fan_out(work, list(range(9)), Workers(1, scheduler)) == expected
    assert fan_out(work, [], Workers(2)) == []


def test_batches_are_seeded_by_index_not_by_worker() -> None:
    # two batches of the same net and seed are different runs: had every batch been
    # seeded alike, the whole would be one batch repeated
    from test_simulate import robot

    runs = 2 * tokengame.BATCH
    sim = tokengame.simulate(robot(), runs=runs, horizon=20.0, seed=3, workers=Workers(2))
    half = tokengame.simulate(robot(), runs=tokengame.BATCH, horizon=20.0, seed=3)
    assert sim.runs == runs
    assert sim.firings != 2 * half.firings


def test_unreachable_scheduler_is_a_diagnostic() -> None:
    result = run_gkdsl(*SWEEP, "--runs", "0", "--scheduler", "tcp://127.0.0.1:9")
    assert result.returncode == 2
    assert "error[GK004]" in result.stderr and "Dask scheduler" in result.stderr
