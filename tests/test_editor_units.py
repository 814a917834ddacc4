"""The language server's parts without the wire: the workspace's caching of imports,
the check lens's cancellation, and the symbol table on broken specs."""

from __future__ import annotations

import contextlib
import os
import shutil
import threading
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from test_fuzz import MUTATED, SEEDS, Mutation, mutations
from util import ROOT

pytest.importorskip("lsprotocol")

from gkdsl.editor import (  # noqa: E402
    checklens,
    completion,
    diagnostics,
    hover,
    navigation,
    outline,
)
from gkdsl.editor.workspace import Workspace  # noqa: E402
from gkdsl.language.parse import parse_text  # noqa: E402
from gkdsl.language.symbols import symbol_table  # noqa: E402


@pytest.fixture
def specs(tmp_path: Path) -> Path:
    for name in ("goalkeeper.gk", "field.gk", "field_world.gk"):
        shutil.copy(ROOT / "specs" / name, tmp_path / name)
    return tmp_path


def test_an_import_is_read_again_only_when_it_changes_on_disk(specs: Path) -> None:
    gk, field = (specs / "goalkeeper.gk").resolve(), (specs / "field.gk").resolve()
    w = Workspace()
    w.open(gk, gk.read_text(encoding="utf-8"))
    first = w.analyse(gk)
    assert w.analyse(gk) is first  # nothing changed: the same analysis
    w.open(gk, gk.read_text(encoding="utf-8") + "\n")
    assert w.analyse(gk) is not first
    assert (w.reads[field], w.parses[field], w.parses[gk]) == (1, 1, 2)
    field.write_text(field.read_text(encoding="utf-8") + "predicate Extra\n", encoding="utf-8")
    stat = field.stat()
    os.utime(field, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))
    again = w.analyse(gk)
    assert (w.reads[field], w.parses[field]) == (2, 2)
    assert again.symbols.lookup("Extra") is not None


def test_a_cancelled_check_stops(specs: Path) -> None:
    gk = (specs / "goalkeeper.gk").resolve()
    analysis = Workspace().analyse(gk)
    cancel = threading.Event()
    cancel.set()
    with pytest.raises(checklens.Cancelled):
        checklens.run(analysis, 1_000_000, cancel)
    outcome = checklens.run(analysis, 1_000_000, threading.Event())
    assert (outcome.failures, outcome.problems, outcome.holding) == ((), (), 5)
    assert outcome.states > 1000


def test_the_symbol_table_knows_declarations_and_uses() -> None:
    module = parse_text("predicate A, B\nconst k = 2\naction Go { running A effects B rate k }\n"
                        "task T { choose C { X weight k: do Go Y weight 1: do T2 } }\n"
                        "root T\n", "s.gk")
    table = symbol_table([module])
    assert [(s.name, s.kind) for s in table.symbols] == [
        ("A", "predicate"), ("B", "predicate"), ("k", "constant"), ("Go", "action"),
        ("T", "task"), ("C", "choice point"), ("X", "alternative"), ("Y", "alternative")]
    assert [(r.name, r.use, r.span.line, r.span.column) for r in table.references] == [
        ("A", "predicate", 3, 21), ("B", "predicate", 3, 31), ("k", "value", 3, 38),
        ("k", "value", 4, 30), ("Go", "run", 4, 36), ("T2", "run", 4, 54), ("T", "root", 5, 6)]
    assert table.lookup("T2") is None and table.lookup("C") is None  # local to its task
    assert table.lookup("X") is None
    found = table.at("s.gk", 4, 38)  # the cursor just after `Go`
    assert found is not None and found.name == "Go"


def test_lsp_without_its_extra_is_a_gk004(monkeypatch: pytest.MonkeyPatch,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    import sys

    from gkdsl.cli import main as cli

    monkeypatch.setitem(sys.modules, "pygls", None)  # as if it were not installed
    monkeypatch.delitem(sys.modules, "gkdsl.editor.server", raising=False)
    assert cli.main(["lsp"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("gkdsl: error[GK004]: gkdsl lsp needs pygls")
    assert "pip install 'gkdsl[lsp]'" in err and "Traceback" not in err


# -- any text, any place: the features answer, never raise ------------------------------


@MUTATED
@given(seed=st.sampled_from(sorted(SEEDS)), changes=st.lists(mutations, min_size=1, max_size=3),
       spots=st.lists(st.tuples(st.integers(0, 200), st.integers(0, 90)), min_size=1,
                      max_size=4))
def test_every_feature_answers_on_mutated_specs(
        seed: str, changes: list[Mutation], spots: list[tuple[int, int]],
        tmp_path_factory: pytest.TempPathFactory) -> None:
    work = tmp_path_factory.mktemp("mutated")
    for name in ("field.gk", "field_world.gk"):  # what the seeds import
        (work / name).write_text(SEEDS[name], encoding="utf-8")
    text = SEEDS[seed]
    for change in changes:
        text = change.apply(text)
    path = (work / "m.gk").resolve()
    w = Workspace()
    w.open(path, text)
    analysis = w.last_good(path)
    for d in diagnostics.for_file(analysis, path):
        assert d.range.start.line >= 0 and d.code
    file = str(path)
    outline.outline(analysis, file)
    for line, column in spots:
        hover.hover_text(analysis, file, line + 1, column + 1, {})
        navigation.definition(analysis, file, line + 1, column + 1)
        navigation.references(analysis, file, line + 1, column + 1, True)
        navigation.prepare_rename(analysis, file, line + 1, column + 1)
        with contextlib.suppress(navigation.RenameRefused):
            navigation.rename(analysis, file, line + 1, column + 1, "Renamed_1")
        completion.complete(analysis, text, line + 1, column + 1)
