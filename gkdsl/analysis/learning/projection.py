"""From a policy back to a spec: per-option choice weights (:func:`project`), the net
they give, and the text of the spec with the learned weights written in.

**Weights.** A policy chooses per marking, a .gk weight is per option. For each
choice point the written spec gives weight 1 to the option the policy picks at the
decision markings with the largest expected number of visits under that policy
(summed per option), and ``MIN_WEIGHT`` (1e-6: a .gk weight must be positive,
GK301) to the others; with ``temperature`` each option gets the visit-weighted mean
of the softmax probabilities instead. The exact probability of a goal of the
written spec itself (the ctmc package on the re-weighted net) is reported as its own
row, apart from the state-dependent policy's.
"""

from __future__ import annotations

import os
import shlex
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from gkdsl.analysis.learning.mdp import DecisionMDP
from gkdsl.analysis.learning.policy import evaluate
from gkdsl.analysis.learning.spec import spec_choices
from gkdsl.language import ast, ir
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error
from gkdsl.source.files import ImportRoots, locate_import


@dataclass(frozen=True)
class Projection:
    """Per-option weights for each choice point, and why."""

    weights: dict[str, dict[str, float]]
    chosen: dict[str, str | None]  # the option given weight 1 (None with a temperature)
    share: dict[str, dict[str, float]]  # fraction of the expected visits choosing each option
    markings: dict[str, dict[str, int]]  # decision markings choosing each option
    unvisited: tuple[str, ...]  # choice points the policy never reaches: spec weights kept
    visits_discounted: bool


def softmax_policy(mdp: DecisionMDP, q: np.ndarray, temperature: float) -> np.ndarray:
    probs = np.empty(mdp.rows)
    for d in range(mdp.size):
        lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
        z = (q[lo:hi] - q[lo:hi].max()) / temperature
        e = np.exp(z)
        probs[lo:hi] = e / e.sum()
    return probs


def project(mdp: DecisionMDP, probs: np.ndarray, gamma: float, min_weight: float,
            soft: bool) -> Projection:
    """The rule of the module docstring: by expected visits under ``probs``."""
    visits = evaluate(mdp, probs, gamma)
    weights: dict[str, dict[str, float]] = {}
    chosen: dict[str, str | None] = {}
    share: dict[str, dict[str, float]] = {}
    markings: dict[str, dict[str, int]] = {}
    unvisited: list[str] = []
    for c, cp in enumerate(mdp.choice_points):
        mass = dict.fromkeys(cp.options, 0.0)
        count = dict.fromkeys(cp.options, 0)
        for r in range(mdp.rows):
            d = int(mdp.row_state[r])
            if mdp.choice[d] != c:
                continue
            name = cp.options[int(mdp.option[r])]
            mass[name] += float(visits.visits[d] * probs[r])
            count[name] += int(probs[r] == probs[mdp.first[d]:mdp.first[d + 1]].max())
        total = sum(mass.values())
        if not np.any(mdp.choice == c):
            continue
        markings[cp.name] = count
        if total <= 0:
            unvisited.append(cp.name)
            weights[cp.name] = dict(zip(cp.options, cp.weights, strict=True))
            chosen[cp.name] = None
            share[cp.name] = dict.fromkeys(cp.options, 0.0)
            continue
        share[cp.name] = {o: m / total for o, m in mass.items()}
        if soft:
            weights[cp.name] = {o: max(min_weight, m / total) for o, m in mass.items()}
            chosen[cp.name] = None
        else:
            rank = {o: (-mass[o], -cp.weights[i], i) for i, o in enumerate(cp.options)}
            pick = min(cp.options, key=lambda o: rank[o])
            weights[cp.name] = {o: 1.0 if o == pick else min_weight for o in cp.options}
            chosen[cp.name] = pick
    return Projection(weights=weights, chosen=chosen, share=share, markings=markings,
                      unvisited=tuple(unvisited), visits_discounted=visits.visits_discounted)


def weights_policy(mdp: DecisionMDP, weights: Mapping[str, Mapping[str, float]]) -> np.ndarray:
    """The choice probabilities of a net whose alternatives carry ``weights``."""
    probs = np.empty(mdp.rows)
    for d in range(mdp.size):
        lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
        cp = mdp.choice_points[int(mdp.choice[d])]
        w = np.array([weights.get(cp.name, {}).get(cp.options[int(mdp.option[r])],
                                                   cp.weights[int(mdp.option[r])])
                      for r in range(lo, hi)])
        # several enabled instances of one option would add up; the spec's own policy
        # already accounts for them, so rescale it rather than start from scratch
        spec = mdp.spec_policy[lo:hi]
        base = np.array([cp.weights[int(mdp.option[r])] for r in range(lo, hi)])
        p = spec * w / base
        probs[lo:hi] = p / p.sum()
    return probs


def reweighted(net: Net, weights: Mapping[str, Mapping[str, float]]) -> Net:
    """The net the written spec compiles to: the same, with new choice weights."""
    transitions = tuple(
        replace(t, rate=weights[t.decision[0]][t.decision[1]])
        if t.decision is not None and t.decision[0] in weights
        and t.decision[1] in weights[t.decision[0]] else t
        for t in net.transitions)
    return net.with_nodes(transitions=transitions)


def format_weight(value: float) -> str:
    return f"{value:.6g}"


def _holds(folder: Path, target: Path) -> bool:
    return ImportRoots((Path(os.path.realpath(folder)),)).allows(target)


def learned_spec_text(path: Path, spec: ir.Spec, modules: Sequence[ast.Module],
                      weights: Mapping[str, Mapping[str, float]], header: Sequence[str],
                      out: Path, search: Sequence[Path] = ()) -> str:
    """The spec at ``path`` with the choice weights replaced, a comment header, and its
    imports made relative to ``out``'s folder, so that the written file compiles.

    Each import is rewritten to the file it resolved to (beside the spec or in a
    ``search`` folder, the --import-path, found by the same code as the compiler's).
    A file outside ``out``'s folder can only be imported through --import-path, so
    the header then names the folders the written spec needs."""
    text = path.read_text(encoding="utf-8-sig")
    lines = text.split("\n")
    starts = np.cumsum([0] + [len(line) + 1 for line in lines]).tolist()
    here = path.resolve()

    def offset(line: int, column: int) -> int:
        return int(starts[line - 1]) + column - 1

    edits: list[tuple[int, int, str]] = []
    notes: dict[int, str] = {}
    for choice in spec_choices(spec):
        if choice.name not in weights:
            continue
        for opt in choice.options:
            span = opt.weight.span
            if Path(span.file).resolve() != here:
                raise error("GK705", f"choice point {choice.name} is declared in {span.file}, "
                            f"not in {path}; learn -o rewrites the weights of one file", span)
            edits.append((offset(span.line, span.column), offset(span.end_line, span.end_column),
                          format_weight(weights[choice.name][opt.name])))
            notes[span.end_line] = f"learned weight (the spec had {opt.weight.value:g})"
    main = next((m for m in modules if Path(m.file).resolve() == here), None)
    roots = ImportRoots.of(path, search)
    given = [path.parent if str(path.parent) else Path("."), *search]  # as the user wrote them
    folder = out.parent.resolve()
    needed: dict[Path, None] = {}  # --import-path folders the written spec needs, in order
    for item in main.items if main is not None else ():
        if isinstance(item, ast.Import):
            lo = offset(item.span.line, item.span.column)
            hi = offset(item.span.end_line, item.span.end_column)
            q1 = text.index('"', lo)
            q2 = text.index('"', q1 + 1)
            if q2 > hi:
                continue
            target = Path(os.path.realpath(locate_import(item.path, path, roots, item.span)))
            edits.append((q1 + 1, q2, Path(os.path.relpath(target, folder)).as_posix()))
            if not ImportRoots((folder,)).allows(target):  # the first root that holds it
                needed[next(g for g in given if _holds(g, target))] = None
    for begin, end, replacement in sorted(edits, reverse=True):
        text = text[:begin] + replacement + text[end:]
    lines = text.split("\n")
    for line, note in notes.items():
        lines[line - 1] = f"{lines[line - 1]}  # {note}"
    if needed:
        flags = " ".join(f"--import-path {shlex.quote(str(f))}" for f in needed)
        header = [*header, "Its imports lie outside its own folder: compile or check it with",
                  f"  {flags}"]
    head = [f"# {h}" if h else "#" for h in header]
    return "\n".join([*head, "", *lines])
