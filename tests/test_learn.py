"""gkdsl learn: the decision MDP, Q-learning, the exact optimum, the written spec.

Small nets in tests/data/learn/ have optima worked out by hand (their comments give
the arithmetic); the goalkeeper's figures are asserted as they come out, with the
direction they take, not as numbers that cannot fail.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from util import DATA, ROOT, run_gkdsl

from gkdsl.analysis.graph import Semantics
from gkdsl.analysis.learning.mdp import ENDS, DecisionMDP, End
from gkdsl.analysis.learning.optimum import solve_optimal
from gkdsl.analysis.learning.policy import deterministic, evaluate
from gkdsl.analysis.learning.report import LearnReport, to_json
from gkdsl.analysis.learning.settings import Settings
from gkdsl.analysis.learning.spec import default_root
from gkdsl.analysis.learning.unit import learn_unit, unit_mdp
from gkdsl.analysis.quantitative.ctmc.reach import reach
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.compile.pipeline import compile_spec, parse_pass, resolve_pass, run

LEARN = DATA / "learn"
GOALKEEPER = ROOT / "specs" / "goalkeeper.gk"
FAST = Settings(episodes=3_000, repeats=3, runs=2_000)


def _mdp(path: Path, root: str | None = None) -> DecisionMDP:
    return unit_mdp(compile_spec(path, root))[0]


def _report(path: Path, settings: Settings = FAST, root: str | None = None,
            out: Path | None = None) -> LearnReport:
    return learn_unit(compile_spec(path, root), settings, "gkdsl learn (test)", out=out)


def _row(mdp: DecisionMDP, d: int, option: str) -> int:
    lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
    return next(r for r in range(lo, hi) if mdp.option_name(r) == option)


def _policy(mdp: DecisionMDP, choose: dict[int, str]) -> np.ndarray:
    return deterministic(mdp, np.array([_row(mdp, d, choose[d]) for d in range(mdp.size)]))


def _decision_with(mdp: DecisionMDP, predicate: str, holds: bool) -> int:
    return next(d for d in range(mdp.size) if (predicate in mdp.marking_text(d)) == holds)


# -- exact MDP against hand computation ---------------------------------------


def test_safe_or_risky_exact_values() -> None:
    mdp = _mdp(LEARN / "safe_or_risky.gk")
    assert mdp.size == 1 and mdp.rows == 2
    safe, risky = _row(mdp, 0, "Safe"), _row(mdp, 0, "Risky")
    # one decision, then the episode ends: r(s, a) is the whole story
    assert mdp.reward[safe] == pytest.approx(100 * 10 / 11, abs=1e-9)
    assert mdp.reward[risky] == pytest.approx(50.0, abs=1e-9)
    assert mdp.next_state.sum() == pytest.approx(0.0, abs=1e-15)
    assert mdp.end[safe, ENDS.index(End.GOAL)] == pytest.approx(1 / 11, abs=1e-12)
    opt = solve_optimal(mdp, 0.8)
    assert mdp.option_name(int(opt.chosen[0])) == "Safe"
    assert opt.values[0] == pytest.approx(1000 / 11, abs=1e-9)
    spec = evaluate(mdp, mdp.spec_policy, 0.8)
    assert spec.p_goal == pytest.approx((1 / 11 + 1 / 2) / 2, abs=1e-12)
    assert spec.value == pytest.approx((1000 / 11 + 50) / 2, abs=1e-9)


@pytest.mark.parametrize(("gamma", "first", "value", "p_goal"), [
    (0.8, "Build", 81 * 0.8, 1 - 0.9 * 0.9),  # 64.8 > 50: prepare, then finish fast
    (0.5, "Direct", 50.0, 0.5),  # 40.5 < 50: finish now
])
def test_two_step_optimum_depends_on_gamma(gamma: float, first: str, value: float,
                                           p_goal: float) -> None:
    mdp = _mdp(LEARN / "two_step.gk")
    assert mdp.size == 2
    d1 = next(d for d in range(mdp.size) if "Ready" not in mdp.marking_text(d))
    d2 = 1 - d1
    build, fast = _row(mdp, d1, "Build"), _row(mdp, d2, "Fast")
    assert mdp.reward[build] == pytest.approx(0.0, abs=1e-12)  # Ready pays nothing
    assert mdp.next_state[build, d2] == pytest.approx(0.9, abs=1e-12)
    assert mdp.reward[fast] == pytest.approx(90.0, abs=1e-9)
    opt = solve_optimal(mdp, gamma)
    assert mdp.option_name(int(opt.chosen[d1])) == first
    assert mdp.option_name(int(opt.chosen[d2])) == "Fast"
    assert opt.values[d1] == pytest.approx(value, abs=1e-9)
    assert opt.q[build] == pytest.approx(0.9 * gamma * 90, abs=1e-9)
    assert opt.value_iteration_gap < 1e-9 and opt.residual < 1e-9
    best = evaluate(mdp, deterministic(mdp, opt.chosen), gamma)
    assert best.p_goal == pytest.approx(p_goal, abs=1e-12)


def test_windy_state_dependent_optimum() -> None:
    mdp = _mdp(LEARN / "windy.gk")
    calm, windy = _decision_with(mdp, "Windy", False), _decision_with(mdp, "Windy", True)
    assert mdp.start_state[windy] == pytest.approx(0.75, abs=1e-12)
    opt = solve_optimal(mdp, 0.8)
    assert mdp.option_name(int(opt.chosen[calm])) == "Grab"
    assert mdp.option_name(int(opt.chosen[windy])) == "Fist"
    assert opt.values[calm] == pytest.approx(500 / 6, abs=1e-9)
    assert opt.values[windy] == pytest.approx(50.0, abs=1e-9)
    e = evaluate(mdp, deterministic(mdp, opt.chosen), 0.8)
    assert e.p_goal == pytest.approx(0.75 * 0.5 + 0.25 / 6, abs=1e-12)
    assert e.visits[windy] == pytest.approx(0.75, abs=1e-12)


def test_no_op_option_comes_back_without_reward() -> None:
    """Why rewards are paid on becoming true: waiting for what already holds comes
    straight back to the same decision, with nothing collected (Ready held all along)."""
    mdp = _mdp(LEARN / "no_op.gk")
    idle, go = _row(mdp, 0, "Idle"), _row(mdp, 0, "Go")
    assert mdp.next_state[idle, 0] == 1.0 and mdp.reward[idle] == 0.0
    assert mdp.end[idle].sum() == 0.0  # exactly: no LU rounding lets a no-op 'end'
    assert mdp.reward[go] == pytest.approx(75.0, abs=1e-9)
    opt = solve_optimal(mdp, 0.8)
    assert opt.q[idle] == pytest.approx(0.8 * 75, abs=1e-9) and int(opt.chosen[0]) == go
    waiting = evaluate(mdp, _policy(mdp, {0: "Idle"}), 0.8)
    assert waiting.ends[ENDS.index(End.NEVER)] == 1.0 and waiting.p_goal == 0.0
    assert waiting.value == 0.0
    spec = evaluate(mdp, mdp.spec_policy, 0.8)
    assert spec.value == pytest.approx(62.5, abs=1e-9)  # V = 37.5 + 0.4 V


def test_spec_weights_are_the_spec_net() -> None:
    """The 'before' policy on the MDP is the GSPN itself: gkdsl.ctmc agrees."""
    for name in ("safe_or_risky", "two_step", "windy", "no_op"):
        unit = compile_spec(LEARN / f"{name}.gk")
        mdp, goal = unit_mdp(unit)
        p = evaluate(mdp, mdp.spec_policy, 0.8).p_goal
        assert unit.net is not None
        assert reach(build_graph(unit.net, Semantics.GSPN), goal).probability == \
            pytest.approx(p, abs=1e-12)


# -- learning -------------------------------------------------------------------


@pytest.mark.parametrize("name", ["safe_or_risky", "two_step", "windy", "no_op"])
def test_learner_finds_the_optimal_policy(name: str) -> None:
    report = _report(LEARN / f"{name}.gk")
    optimum = report.optimum
    assert all(optimum.optimal_rows[report.learned]), name
    doc = to_json(report)
    assert doc["gap"]["differing"] == 0 and doc["gap"]["value"] == pytest.approx(0, abs=1e-9)
    assert doc["after"]["p_goal"] == pytest.approx(doc["optimal"]["p_goal"], abs=1e-12)
    # the learned Q-table is close to Q* where the policy goes
    chosen = report.learned
    assert np.allclose(report.learning.q[chosen], optimum.q[chosen], rtol=0.1)
    curve = doc["learning_curve"]
    assert curve[-1]["episodes"] == FAST.episodes
    assert curve[-1]["value"] == pytest.approx(doc["optimal"]["value"], rel=1e-9)


def test_simulation_agrees_with_the_exact_figures() -> None:
    """The graph walk (no LU, rewards paid on the firings) against the MDP."""
    report = _report(LEARN / "two_step.gk", Settings(episodes=500, repeats=2, runs=20_000))
    for row in report.rows.values():
        sim = row.simulated
        if sim is None:
            continue
        e = row.evaluation
        assert abs(sim.estimate - e.p_goal) < 4 * math.sqrt(e.p_goal * (1 - e.p_goal) / sim.runs)
        assert abs(sim.value - e.value) < 2 * sim.value_half_width + 1e-9
        assert sim.censored == 0


def test_alpha_one_is_equation_3() -> None:
    """Deterministic legs: alpha = 1 makes each update Q = r + gamma max Q' exactly."""
    report = _report(LEARN / "safe_or_risky.gk",
                     Settings(episodes=200, repeats=1, alpha=1.0, epsilon=0.5, runs=0))
    mdp = report.mdp
    # one decision then the end: Q(s, a) = r(s, a) after one visit of each option
    assert np.allclose(report.learning.q, mdp.reward, atol=1e-12)


def test_seeded_runs_are_reproducible() -> None:
    a = to_json(_report(LEARN / "windy.gk", Settings(episodes=800, repeats=2, seed=7)))
    b = to_json(_report(LEARN / "windy.gk", Settings(episodes=800, repeats=2, seed=7)))
    c = to_json(_report(LEARN / "windy.gk", Settings(episodes=800, repeats=2, seed=8)))
    assert json.dumps(a) == json.dumps(b)
    assert [p["q_learned"] for p in a["policy"]] != [p["q_learned"] for p in c["policy"]]


def test_cli_json_is_reproducible_and_complete(tmp_path: Path) -> None:
    args: list[str | Path] = ["learn", LEARN / "two_step.gk", "--episodes", "600",
                              "--repeats", "2", "--seed", "3", "--runs", "500", "--format",
                              "json"]
    first, second = run_gkdsl(*args), run_gkdsl(*args)
    assert first.returncode == 0, first.stderr
    assert first.stdout == second.stdout
    doc = json.loads(first.stdout)
    for key in ("before", "after", "optimal", "policy", "q_table_size", "learning_curve", "gap"):
        assert key in doc
    assert doc["q_table_size"] == 4
    assert doc["settings"]["seed"] == 3 and doc["settings"]["episodes"] == 600
    text = run_gkdsl(*args[:-2])
    assert text.returncode == 0 and "before (spec weights)" in text.stdout



def test_learn_flags_register_without_numpy() -> None:
    # the parser reads the defaults from settings.py; numpy and scipy wait for `run`
    code = ("import sys, argparse, gkdsl.cli.learn as c; "
            "c.register(argparse.ArgumentParser().add_subparsers()); "
            "print(sorted(m for m in ('numpy', 'scipy') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"

# -- weights and the written spec -----------------------------------------------------


def _decision_weights(path: Path, root: str | None = None) -> dict[tuple[str, str], float]:
    net = compile_spec(path, root, search=(GOALKEEPER.parent,)).net
    assert net is not None
    return {t.decision: t.rate for t in net.transitions if t.decision is not None}


def test_written_spec_compiles_with_the_learned_weights(tmp_path: Path) -> None:
    out = tmp_path / "sub" / "windy.learned.gk"
    result = run_gkdsl("learn", LEARN / "windy.gk", "--episodes", "2000", "--repeats", "2",
                       "--seed", "5", "--runs", "0", "-o", out)
    assert result.returncode == 0, result.stderr
    text = out.read_text(encoding="utf-8")
    head = text.split("\n\n", 1)[0]
    assert "gkdsl learn" in head and "--seed 5" in head and "2 repeats x 2,000 episodes" in head
    assert "1e-06" in head and "GK301" in head
    # Fist is optimal at 3/4 of the visits, Grab at 1/4: Fist gets the weight
    assert _decision_weights(out) == {("Save", "Grab"): 1e-6, ("Save", "Fist"): 1.0}
    again = run_gkdsl("learn", out, "--episodes", "200", "--repeats", "1", "--runs", "0")
    assert again.returncode == 0, again.stderr  # the written spec is a learnable spec too
    # its exact P(goal), analysed from the file, is the 'written' row of the report
    report = _report(LEARN / "windy.gk", Settings(episodes=2000, repeats=2, seed=5, runs=0))
    net = compile_spec(out).net
    assert net is not None
    written = reach(build_graph(net, Semantics.GSPN), unit_mdp(compile_spec(out))[1])
    assert written.probability == pytest.approx(report.rows["written"].p_goal_ctmc, abs=1e-12)
    assert written.probability == pytest.approx(0.5, abs=1e-5)  # Fist everywhere, nearly


def test_softmax_weights(tmp_path: Path) -> None:
    out = tmp_path / "two_step.soft.gk"
    settings = Settings(episodes=2000, repeats=2, runs=0, temperature=5.0)
    report = _report(LEARN / "two_step.gk", settings, out=out)
    assert report.spec_text is not None
    out.write_text(report.spec_text, encoding="utf-8")
    weights = _decision_weights(out)
    q = report.learning.q
    mdp = report.mdp
    d2 = next(d for d in range(mdp.size) if "Ready" in mdp.marking_text(d))
    fast, slow = _row(mdp, d2, "Fast"), _row(mdp, d2, "Slow")
    expected = 1 / (1 + math.exp((q[slow] - q[fast]) / 5.0))
    assert weights[("Second", "Fast")] == pytest.approx(expected, rel=1e-5)
    assert "softmax" in report.spec_text.split("\n\n", 1)[0]


def test_goalkeeper_written_spec_compiles(tmp_path: Path) -> None:
    """Written elsewhere than specs/: the import of field.gk is made relative, and
    reading it needs specs/ as an import path (imports stay inside the folders the
    user names)."""
    out = tmp_path / "goalkeeper.learned.gk"
    report = _report(GOALKEEPER, Settings(episodes=2000, repeats=2, runs=0),
                     root="BallInterception", out=out)
    assert report.spec_text is not None
    out.write_text(report.spec_text, encoding="utf-8")
    refused = run_gkdsl("check", out, "--root", "BallInterception")
    assert refused.returncode == 2 and "error[GK001]: cannot import" in refused.stderr
    unit = compile_spec(out, "BallInterception", search=(GOALKEEPER.parent,))
    assert unit.net is not None and not unit.warnings
    weights = _decision_weights(out, "BallInterception")
    for (point, option), w in weights.items():
        assert w == report.projection.weights[point][option]
    # the same net but for the weights: gkdsl check says what it says of the spec
    check = run_gkdsl("check", out, "--root", "BallInterception",
                      "--import-path", GOALKEEPER.parent)
    original = run_gkdsl("check", GOALKEEPER, "--root", "BallInterception")
    assert check.returncode == original.returncode, check.stdout + check.stderr


def _windy_split(folder: Path) -> tuple[Path, Path]:
    """windy.gk as spec/windy.gk importing "weather.gk" from lib/ (its predicates and
    events): found only through --import-path lib."""
    text = (LEARN / "windy.gk").read_text(encoding="utf-8")
    events = text[text.index("event WindRises"):text.index("action Settle")]
    (folder / "spec").mkdir()
    (folder / "lib").mkdir()
    (folder / "lib" / "weather.gk").write_text("predicate Ready, Windy, Done, Goal\n\n" + events,
                                               encoding="utf-8")
    main = text.replace(events, "").replace("predicate Ready, Windy, Done, Goal\n",
                                            'import "weather.gk"\n')
    (folder / "spec" / "windy.gk").write_text(main, encoding="utf-8")
    return folder / "spec" / "windy.gk", folder / "lib"


@pytest.mark.parametrize("where", ["out", "lib", "spec"])
def test_written_spec_with_an_import_from_an_import_path_checks_with_it(tmp_path: Path,
                                                                         where: str) -> None:
    """The import resolves from OUT's folder with the same --import-path; when it needs
    that, the header says so, and without it gkdsl check refuses the import."""
    spec, lib = _windy_split(tmp_path)
    (tmp_path / "out").mkdir()
    out = tmp_path / where / "learned.gk"
    flags = ("--episodes", "300", "--repeats", "1", "--runs", "0")
    result = run_gkdsl("learn", "spec/windy.gk", "--import-path", "lib", *flags, "-o",
                       out.relative_to(tmp_path), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    text = out.read_text(encoding="utf-8")
    head = text.split("\n\n", 1)[0]
    checked = run_gkdsl("check", out.relative_to(tmp_path), "--import-path", "lib",
                        cwd=tmp_path)
    assert checked.returncode == 0, checked.stderr
    alone = run_gkdsl("check", out.relative_to(tmp_path), cwd=tmp_path)
    if where == "lib":  # beside weather.gk: no flag needed, none asked for
        assert 'import "weather.gk"' in text and "--import-path lib\n" not in head + "\n"
        assert alone.returncode == 0, alone.stderr
    else:
        assert 'import "../lib/weather.gk"' in text
        assert head.endswith("compile or check it with\n#   --import-path lib")
        assert alone.returncode == 2 and "error[GK001]: cannot import" in alone.stderr
    # the same net as the spec's but for the weights
    assert compile_spec(out, search=(lib,)).net is not None
    assert spec.read_text(encoding="utf-8").count("import") == 1


# -- the goalkeeper ------------------------------------------------------------------


@pytest.fixture(scope="module")
def goalkeeper() -> LearnReport:
    return _report(GOALKEEPER, Settings(runs=10_000), root="BallInterception")  # 10 x 10,000


def test_goalkeeper_default_root_is_ball_interception() -> None:
    spec = run(GOALKEEPER, None, (parse_pass, resolve_pass)).spec
    assert spec is not None
    assert default_root(spec) == "BallInterception"


def test_goalkeeper_before_after_optimal(goalkeeper: LearnReport) -> None:
    doc = to_json(goalkeeper)
    before, after, optimal = doc["before"], doc["after"], doc["optimal"]
    # the MDP under the spec's weights is the spec's net: gkdsl.ctmc agrees
    assert before["p_goal_ctmc"] == pytest.approx(before["p_goal"], abs=1e-10)
    assert optimal["bellman_residual"] < 1e-9 and optimal["value_iteration_gap"] < 1e-8
    # learning pays: the learned policy is worth more than the spec's weights and
    # is within 0.1% of the optimum; where it differs (markings visited with
    # probability ~1e-4 or less, so seldom updated) the gap is reported
    gap = doc["gap"]
    assert after["value"] > before["value"] + 10
    assert gap["value"] == pytest.approx(optimal["value"] - after["value"], abs=1e-12)
    assert 0 <= gap["value"] < 1e-3 * abs(optimal["value"])
    assert gap["differing"] == sum(not p["agrees"] for p in doc["policy"])
    # The paper's Fig. 10: learning lowers the probability of a goal (the spec pays
    # -1000 for a goal; test_paper_rewards_alone_concede_more_goals shows why)
    assert after["p_goal"] < before["p_goal"] - 0.3
    assert doc["written"]["p_goal"] == pytest.approx(optimal["p_goal"], abs=1e-5)
    for row in (before, after, optimal):
        sim = row["p_goal_simulated"]
        p, n = row["p_goal"], sim["runs"]
        assert abs(sim["estimate"] - p) < 4 * math.sqrt(p * (1 - p) / n)
        value = row["value_simulated"]
        assert abs(value["estimate"] - row["value"]) < 2 * value["half_width"]
    # the learning curve climbs to the optimum
    curve = doc["learning_curve"]
    assert len(curve) == 20 and curve[-1]["episodes"] == 10_000
    assert curve[0]["value"] < curve[-1]["value"]
    assert curve[-1]["value"] == pytest.approx(optimal["value"], rel=1e-2)


def test_goalkeeper_written_weights_follow_the_rule(goalkeeper: LearnReport) -> None:
    """Weight 1 for the option with the most expected visits, 1e-6 for the others;
    a choice point the policy never reaches keeps the spec's weights."""
    mdp, proj = goalkeeper.mdp, goalkeeper.projection
    after = goalkeeper.rows["after"].evaluation
    exact = True  # the projection loses nothing where each choice point picks one option
    for c, cp in enumerate(mdp.choice_points):
        share = dict.fromkeys(cp.options, 0.0)
        for d in np.flatnonzero(mdp.choice == c):
            share[mdp.option_name(int(goalkeeper.learned[d]))] += after.visits[d]
        if sum(share.values()) == 0:
            assert cp.name in proj.unvisited
            assert proj.weights[cp.name] == dict(zip(cp.options, cp.weights, strict=True))
            continue
        top = max(share.values())
        assert share[proj.chosen[cp.name] or ""] == top
        assert sorted(proj.weights[cp.name].values()) == [1e-6] * (len(cp.options) - 1) + [1.0]
        exact &= sum(v > 0 for v in share.values()) == 1
    written = goalkeeper.rows["written"].p_goal_ctmc
    assert written is not None
    if exact:
        assert written == pytest.approx(after.p_goal, abs=1e-4)


def test_committed_experiment_is_current(goalkeeper: LearnReport) -> None:
    committed = ROOT / "generated" / "experiments" / "learn-BallInterception.json"
    if not committed.exists():
        pytest.skip("generated/experiments not written yet")
    doc = json.loads(committed.read_text(encoding="utf-8"))
    fresh = to_json(goalkeeper)
    for key in ("before", "after", "optimal", "written"):
        assert doc[key]["p_goal"] == pytest.approx(fresh[key]["p_goal"], abs=1e-9), key
        assert doc[key]["value"] == pytest.approx(fresh[key]["value"], rel=1e-9), key
    assert [p["learned"] for p in doc["policy"]] == [p["learned"] for p in fresh["policy"]]
    assert doc["weights"] == fresh["weights"], "rerun generated/experiments/README.md"


# -- bad input ------------------------------------------------------------------------


@pytest.mark.parametrize(("args", "code", "words"), [
    (["learn", LEARN / "no_choice.gk"], "GK701", "no choice point"),
    (["learn", LEARN / "no_reward.gk"], "GK702", "no rewards declared"),
    (["learn", ROOT / "generated" / "goalkeeper.pnml"], "GK004", "needs a .gk spec"),
    (["learn", LEARN / "windy.gk", "--gamma", "1"], "GK004", "must be in (0, 1)"),
    (["learn", LEARN / "windy.gk", "--alpha", "0"], "GK004", "must be in (0, 1]"),
    (["learn", LEARN / "windy.gk", "--epsilon", "2"], "GK004", "must be in [0, 1]"),
    (["learn", LEARN / "windy.gk", "--temperature", "-1"], "GK004", "positive"),
    (["learn", LEARN / "windy.gk", "--goal", "Nowhere"], "GK101", "Nowhere"),
    (["learn", LEARN / "windy.gk", "--root", "Nope"], "GK104", "Nope"),
])
def test_bad_input_is_a_diagnostic(args: list[str | Path], code: str, words: str) -> None:
    result = run_gkdsl(*args)
    assert result.returncode == 2
    assert f"error[{code}]" in result.stderr and words in result.stderr
    assert "Traceback" not in result.stderr


def test_learn_codes_are_explained() -> None:
    from gkdsl.source.diagnostics import CODES, Severity, explain

    for code in ("GK701", "GK702", "GK703", "GK704", "GK705", "GK706"):
        assert CODES[code].severity is Severity.ERROR and code in explain(code)


def test_unreachable_choice_imported_choice_and_no_goal(tmp_path: Path) -> None:
    body = """
predicate Done, Goal, Never
event Score {
    when not Done, not Goal
    then Goal
    rate 1.0
}
action Finish { effects Done rate 1.0 }
action Slow { effects Done rate 0.5 }
"""
    # GK703: the choice sits behind a guard that never holds
    never = tmp_path / "never.gk"
    never.write_text("model M\n" + body + """
task Play { branch {
    when Never: choose How { A weight 1: do Finish  B weight 1: do Slow }
    when not Never: do Finish
} }
root Play
terminal Goal
reward 1 when Done
""", encoding="utf-8")
    result = run_gkdsl("learn", never)
    assert result.returncode == 2 and "error[GK703]" in result.stderr
    # GK705: -o rewrites one file, the choice is in the imported one
    (tmp_path / "lib.gk").write_text("model Lib\n" + body + """
task Play { choose How { A weight 1: do Finish  B weight 1: do Slow } }
""", encoding="utf-8")
    main = tmp_path / "main.gk"
    main.write_text('model Main\nimport "lib.gk"\nroot Play\nterminal Goal\n'
                    'reward 1 when Done\n', encoding="utf-8")
    assert run_gkdsl("learn", main, "--episodes", "100", "--repeats", "1").returncode == 0
    result = run_gkdsl("learn", main, "--episodes", "100", "--repeats", "1", "-o",
                       tmp_path / "out.gk")
    assert result.returncode == 2 and "error[GK705]" in result.stderr
    assert not (tmp_path / "out.gk").exists()
    # GK706: nothing to measure
    no_goal = tmp_path / "no_goal.gk"
    no_goal.write_text('model M\nimport "lib.gk"\nroot Play\nreward 1 when Done\n',
                       encoding="utf-8")
    result = run_gkdsl("learn", no_goal)
    assert result.returncode == 2 and "error[GK706]" in result.stderr
    ok = run_gkdsl("learn", no_goal, "--goal", "Goal", "--episodes", "100", "--repeats", "1")
    assert ok.returncode == 0, ok.stderr


def test_paper_rewards_alone_concede_more_goals() -> None:
    """With only the paper's rewards (saves and catches, nothing against a goal) the
    reward-optimal keeper stays on its line and lets in more goals than the spec's
    weights: the reason specs/goalkeeper.gk also pays -1000 for a goal."""
    result = run_gkdsl("learn", GOALKEEPER, "--root", "BallInterception", "--episodes", "500",
                       "--repeats", "1", "--runs", "0", "--format", "json",
                       "--reward", "100 when GKHasBall", "--reward", "100 when BallStopped")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert [r["value"] for r in doc["rewards"]] == [100, 100]
    assert doc["optimal"]["p_goal"] > doc["before"]["p_goal"] + 0.1


def test_reward_flag_errors_are_positioned() -> None:
    result = run_gkdsl("learn", GOALKEEPER, "--reward", "lots when GKHasBall")
    assert result.returncode == 2 and "error[GK004]" in result.stderr
    result = run_gkdsl("learn", GOALKEEPER, "--reward", "5 when Nobody")
    assert result.returncode == 2 and "error[GK101]: no predicate named 'Nobody'" in result.stderr
