"""Hostile input, class 5 continued: P(C at T) and P(C within T) for huge T on chains
too large for dense scaling and squaring (over 1,000 markings).

A time beyond the chain's mixing is answered by the long run, with the
total-variation distance reached by uniformisation as a proved bound (see
gkdsl/analysis/quantitative/ctmc/mixing.py); a chain that mixes too slowly is
refused with GK006 and the distance it reached, never run for hours.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from hostile import assert_clean, assert_error, run_capped, strict_json

from gkdsl.analysis.quantitative.ctmc import mixing
from gkdsl.analysis.quantitative.ctmc.mixing import (
    EPSILON,
    TooSlow,
    distance,
    far_distribution,
)

_ISO = ('<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="pg">\n')


def _gk(inner: str) -> str:
    return f'<toolspecific tool="gkdsl" version="1">{inner}</toolspecific>'


def _place(pid: str, tokens: int = 0) -> str:
    return f'<place id="{pid}"><initialMarking><text>{tokens}</text></initialMarking></place>'


def _transition(tid: str, rate: float = 1.0, immediate: bool = False) -> str:
    inner = "<kind>immediate</kind>" if immediate else f"<rate>{rate!r}</rate>"
    return f'<transition id="{tid}">{_gk(inner)}</transition>'


def _arc(source: str, target: str) -> str:
    return f'<arc id="{source}-{target}" source="{source}" target="{target}"/>'


def _ring(tokens: int, immediate: bool = False) -> list[str]:
    """Tokens going round p0 -> p1 -> p2 -> p3 -> p0: C(tokens + 3, 3) markings.
    ``immediate``: they come back through w, left at once by an immediate
    transition, so every marking with a token in w is vanishing."""
    back = "w" if immediate else "p0"
    body = [_place(f"p{i}", tokens if i == 0 else 0) for i in range(4)]
    for i in range(4):
        body += [_transition(f"t{i}"), _arc(f"p{i}", f"t{i}"),
                 _arc(f"t{i}", f"p{i + 1}" if i < 3 else back)]
    if immediate:
        body += [_place("w"), _transition("i", immediate=True), _arc("w", "i"), _arc("i", "p0")]
    return body


def _race() -> list[str]:
    """x is spent once, on y (needs a token in p3) or on z (needs one in p0):
    P(ever y) is strictly between 0 and 1 and depends on the ring."""
    return [_place("x", 1), _place("y"), _place("z"), _transition("win"),
            _transition("lose", 0.5), _arc("x", "win"), _arc("p3", "win"), _arc("win", "y"),
            _arc("win", "p3"), _arc("x", "lose"), _arc("p0", "lose"), _arc("lose", "z"),
            _arc("lose", "p0")]


def _toggle() -> list[str]:
    """a <-> b at rate 1e-9 both ways: the chain mixes only after some 10^9 time units."""
    return [_place("a", 1), _place("b"), _transition("f", 1e-9), _transition("g", 1e-9),
            _arc("a", "f"), _arc("f", "b"), _arc("b", "g"), _arc("g", "a")]


def _iso(folder: Path, body: list[str]) -> Path:
    path = folder / "net.pnml"
    path.write_text(_ISO + "\n".join(body) + "\n</page></net></pnml>\n", encoding="utf-8")
    return path


def _analyze(path: Path, *measures: str) -> dict[str, object]:
    flags = [part for m in measures for part in ("--measure", m)]
    result = run_capped("analyze", path, *flags, "--format", "json", timeout=90)
    assert result.returncode == 0, result.stderr
    assert_clean(result)
    document = strict_json(result.stdout)
    assert isinstance(document, dict)
    return document


# Far times on two chains of more than 1,000 tangible markings: the race (2,907,
# no vanishing markings) and the ring through an immediate transition (1,330
# tangible, 1,140 vanishing, eliminated before the chain is solved). MODERATE is
# a time direct uniformisation still reaches (under 50,000 steps) and past mixing.
MODERATE = 1500.0


def test_far_times_on_a_large_chain_are_the_long_run_within_their_bound(tmp_path: Path) -> None:
    path = _iso(tmp_path, _ring(16) + _race())
    direct_at, direct_within = f"P(p3 at {MODERATE:g})", f"P(y within {MODERATE:g})"
    far = [(f"P(p3 at {t})", f"P(y within {t})") for t in ("1e6", "1e300")]
    document = _analyze(path, *(m for pair in far for m in pair), "P(p3)", "P(ever y)",
                        direct_at, direct_within)
    assert document["tangible"] == 2907
    values, mixed = document["conditions"], document["beyond_mixing"]
    assert isinstance(values, dict) and isinstance(mixed, dict)
    # the moderate times were uniformised all the way
    assert set(mixed) == {m for pair in far for m in pair}
    assert 0.05 < values["P(ever y)"] < 0.95
    for at, within in far:
        for text in (at, within):
            assert 0 <= mixed[text]["error_bound"] <= EPSILON
            assert mixed[text]["reached_at"] <= MODERATE
        assert values[at] == pytest.approx(values["P(p3)"], abs=1e-15)
        # the bound holds at every time past reached_at: the direct answer at MODERATE
        # (uniformised, with its own rounding of 1e-14 at most) is within it
        for far_text, direct_text in ((at, direct_at), (within, direct_within)):
            gap = abs(values[far_text] - values[direct_text])
            assert gap <= mixed[far_text]["error_bound"] + 1e-14, (far_text, gap)
        # P(ever y) is solved as a linear system, P(y within T) by uniformisation
        assert abs(values[within] - values["P(ever y)"]) <= mixed[within]["error_bound"] + 1e-12


def test_far_time_with_vanishing_markings(tmp_path: Path) -> None:
    path = _iso(tmp_path, _ring(18, immediate=True))
    document = _analyze(path, "P(p3 at 1e300)", "P(p3)", f"P(p3 at {MODERATE:g})",
                        "P(w at 1e6)", "P(w within 1e6)", "P(ever w)")
    assert document["tangible"] == 1330 and document["vanishing"] == 1140
    values, mixed = document["conditions"], document["beyond_mixing"]
    assert isinstance(values, dict) and isinstance(mixed, dict)
    bound = mixed["P(p3 at 1e300)"]["error_bound"]
    assert bound <= EPSILON
    assert abs(values["P(p3 at 1e300)"] - values[f"P(p3 at {MODERATE:g})"]) <= bound + 1e-14
    assert values["P(p3 at 1e300)"] == pytest.approx(values["P(p3)"], abs=1e-15)
    # w is marked only in vanishing markings: never at a moment, but reached
    assert values["P(w at 1e6)"] == 0.0
    assert values["P(w within 1e6)"] == pytest.approx(values["P(ever w)"], abs=1e-12)
    assert values["P(ever w)"] == pytest.approx(1.0)


def test_far_time_is_reported_with_its_bound_in_text_and_for_each_time(tmp_path: Path) -> None:
    path = _iso(tmp_path, _ring(18))
    result = run_capped("analyze", path, "--measure", "P(p3 at 1e6)", "--measure", "P(p3)",
                        "--time", "1e300", "2", timeout=90)
    assert result.returncode == 0, result.stderr
    assert_clean(result)
    measure = next(line for line in result.stdout.splitlines() if "P(p3 at 1e6) =" in line)
    assert "(T beyond mixing: within " in measure and " of the long-run value, reached at t = " \
        in measure
    rows = [line for line in result.stdout.splitlines() if line.startswith("at time")]
    assert len(rows) == 2 and "beyond mixing" in rows[0] and "beyond mixing" not in rows[1]
    document = strict_json(run_capped("analyze", path, "--measure", "P(p3)", "--time", "1e300",
                                      "--format", "json", timeout=90).stdout)
    assert isinstance(document, dict)
    row = document["transient"][0]
    assert row["time"] == 1e300 and row["beyond_mixing"]["p3"]["error_bound"] <= EPSILON


def test_slowly_mixing_large_chain_is_refused_with_the_distance_reached(tmp_path: Path) -> None:
    path = _iso(tmp_path, _ring(18) + _toggle())  # 2,660 markings
    result = run_capped("analyze", path, "--measure", "P(a at 1e300)", timeout=90)
    assert_error(result, "GK006", "mixes this slowly")
    assert "still 0.5 from the long run" in result.stderr
    assert "^^^^^^^^^^^^^" in result.stderr  # under the measure on the command line


def test_small_chains_are_squared_and_stop_once_mixed(tmp_path: Path) -> None:
    """Up to 1,000 markings: scaling and squaring, each squaring doubling the time.
    The ring (20 markings) mixes fast: 1e300 stops at the first squarings within the
    bound. With the toggle (a, b swap at rate 1e-9) the rounding of the squarings
    stays near 1e-8 from the long run, never within 1e-12: then it squares all the way,
    as before, and claims no bound."""
    document = _analyze(_iso(tmp_path, _ring(3)), "P(p3 at 1e300)", "P(p3)")
    values, mixed = document["conditions"], document["beyond_mixing"]
    assert isinstance(values, dict) and isinstance(mixed, dict)
    assert mixed["P(p3 at 1e300)"]["error_bound"] <= EPSILON
    assert mixed["P(p3 at 1e300)"]["reached_at"] < 1e5  # expm itself covers 50,000 steps
    assert values["P(p3 at 1e300)"] == pytest.approx(values["P(p3)"], abs=1e-15)
    document = _analyze(_iso(tmp_path, _ring(3) + _toggle()), "P(a at 1e300)", "P(a at 1e8)")
    values, mixed = document["conditions"], document["beyond_mixing"]
    assert isinstance(values, dict) and isinstance(mixed, dict)
    assert "P(a at 1e8)" not in mixed
    assert values["P(a at 1e300)"] == pytest.approx(0.5, abs=1e-9)
    assert values["P(a at 1e8)"] == pytest.approx(0.5 + 0.5 * np.exp(-2 * 1e-9 * 1e8),
                                                  abs=1e-9)


# -- the argument itself, on small dense chains ------------------------------------------


def _random_chain(seed: int, n: int, bottoms: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A generator of ``bottoms`` irreducible blocks of 3 states and transient states
    that lead into them (each has an edge into a block); the initial distribution
    (on the last, transient state); and its limit, from the dense exponential."""
    rng = np.random.default_rng(seed)
    q = np.zeros((n, n))
    block = 3
    for k in range(bottoms):
        members = range(k * block, (k + 1) * block)
        for i in members:
            for j in members:
                if i != j:
                    q[i, j] = rng.uniform(0.1, 2.0)
    for i in range(bottoms * block, n):
        for j in rng.choice(n, size=3, replace=False):
            if j != i:
                q[i, j] = rng.uniform(0.01, 1.0)
        q[i, rng.integers(bottoms * block)] += 0.05
    np.fill_diagonal(q, -q.sum(axis=1))
    initial = np.zeros(n)
    initial[n - 1] = 1.0
    limit = initial @ scipy.linalg.expm(q * 1e4)
    return q, initial, limit


@pytest.mark.parametrize("seed", range(6))
def test_distance_to_the_limit_never_grows_and_bounds_every_later_time(
        seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    # stop at 1e-6, far above the rounding of the dense exponentials used here (1e-13)
    monkeypatch.setattr(mixing, "EPSILON", 1e-6)
    q, initial, limit = _random_chain(seed, 12, bottoms=1 + seed % 3)
    seen: list[tuple[float, float]] = []
    clock = [0.0]

    def advance(v: np.ndarray, dt: float) -> np.ndarray:
        clock[0] += dt
        out = np.asarray(v @ scipy.linalg.expm(q * dt), dtype=float)
        seen.append((clock[0], distance(out, limit)))
        return out

    answer, mixed = far_distribution(advance, initial, 0.0, limit, 1e300, 10.0, 1e9)
    assert mixed is not None and 0 < mixed.distance <= 1e-6
    np.testing.assert_array_equal(answer, limit)
    distances = [d for _, d in seen]
    assert all(b <= a + 1e-15 for a, b in zip(distances, distances[1:], strict=False))
    for later in (1.0, 1.7, 10.0, 123.4):
        t = mixed.reached * later
        exact = initial @ scipy.linalg.expm(q * t)
        assert distance(exact, limit) <= mixed.distance + 1e-12


def test_a_horizon_before_mixing_is_uniformised_all_the_way() -> None:
    q, initial, limit = _random_chain(1, 12, bottoms=2)
    answer, mixed = far_distribution(lambda v, dt: v @ scipy.linalg.expm(q * dt), initial,
                                     0.0, limit, 0.3, 10.0, 1e9)
    assert mixed is None
    np.testing.assert_allclose(answer, initial @ scipy.linalg.expm(q * 0.3), atol=1e-14)


def test_the_work_allowed_stops_the_doubling() -> None:
    slow = np.array([[-1e-9, 1e-9], [1e-9, -1e-9]])
    calls: list[float] = []

    def advance(v: np.ndarray, dt: float) -> np.ndarray:
        calls.append(dt)
        return np.asarray(v @ scipy.linalg.expm(slow * dt), dtype=float)

    with pytest.raises(TooSlow) as stopped:
        far_distribution(advance, np.array([1.0, 0.0]), 0.0, np.array([0.5, 0.5]), 1e300,
                         2e-9, 10.0)
    # the doubling went as far as 10 steps allow (t <= 10 / 2e-9), not to 1e300, and
    # the distance it reached is 0.5 exp(-2e-9 t) there
    slowed = stopped.value
    assert slowed.steps <= 10.0 and 5e9 / 2 < slowed.reached <= 5e9
    assert slowed.distance == pytest.approx(0.5 * np.exp(-2e-9 * slowed.reached), rel=1e-6)
    assert len(calls) < 60
