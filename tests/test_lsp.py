"""The language server, driven as an editor drives it: `python -m gkdsl lsp` over stdio.

Each answer is pinned on specs/goalkeeper.gk (a copy, with field.gk beside it, so
that a test can break a file). Every request and wait has a timeout
(lsp_client.TIMEOUT): a hung server fails the test instead of hanging it.
"""

from __future__ import annotations

import re
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from lsp_client import LspClient
from util import ROOT

from gkdsl.compile.pipeline import compile_spec

pytest.importorskip("pygls")  # the lsp extra; CI installs it with the test extra

SPECS = ROOT / "specs"


@pytest.fixture
def specs(tmp_path: Path) -> Path:
    for name in ("goalkeeper.gk", "field.gk", "field_world.gk"):
        shutil.copy(SPECS / name, tmp_path / name)
    return tmp_path


def start(specs: Path, options: Any = None) -> LspClient:
    client = LspClient(specs, {"PYTHONPATH": str(ROOT)})
    client.initialize(specs, options)
    return client


@pytest.fixture
def client(specs: Path) -> Iterator[LspClient]:
    c = start(specs)
    yield c
    c.close()


def at(text: str, needle: str, nth: int = 0, offset: int = 0) -> dict[str, int]:
    """The LSP position of the nth occurrence of ``needle`` (plus ``offset`` characters)."""
    index = [m.start() for m in re.finditer(re.escape(needle), text)][nth] + offset
    line = text.count("\n", 0, index)
    return {"line": line, "character": index - (text.rfind("\n", 0, index) + 1)}


def doc(uri: str, position: dict[str, int]) -> dict[str, Any]:
    return {"textDocument": {"uri": uri}, "position": position}


def lsp_range(l0: int, c0: int, l1: int, c1: int) -> dict[str, Any]:
    return {"start": {"line": l0, "character": c0}, "end": {"line": l1, "character": c1}}


def opened(client: LspClient, specs: Path) -> tuple[str, str]:
    gk = specs / "goalkeeper.gk"
    uri = client.open(gk)
    assert client.diagnostics(uri) == []  # the shipped spec is clean
    return uri, gk.read_text(encoding="utf-8")


# -- diagnostics -----------------------------------------------------------------------
def test_a_mistake_is_reported_with_code_and_range_and_cleared_when_fixed(
        client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    broken = text.replace("do CatchBall until", "do CatchBal until", 1)
    client.change(uri, broken, 2)
    (d,) = client.diagnostics(uri)
    line = broken.split("\n").index(
        "                T2 weight 0.5: do CatchBal until GKHasBall or not GKClose2Ball")
    assert d["range"] == lsp_range(line, 34, line, 42)
    assert (d["code"], d["severity"], d["source"]) == ("GK101", 1, "gkdsl")
    assert d["message"] == "undefined action or task 'CatchBal'"
    assert d["codeDescription"]["href"].startswith("command:gkdsl.explain?")
    client.change(uri, text, 3)
    assert client.diagnostics(uri) == []


def test_a_warning_is_a_warning(client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    client.change(uri, text + "predicate Spare\n", 2)
    (d,) = client.diagnostics(uri)
    assert (d["code"], d["severity"], d["range"]) == ("GK901", 2, lsp_range(185, 10, 185, 15))


def test_an_error_in_an_import_shows_in_the_importer_and_in_the_import(
        client: LspClient, specs: Path) -> None:
    field = specs / "field.gk"
    field.write_text(field.read_text(encoding="utf-8").replace("rate 0.25", "rate", 1),
                     encoding="utf-8")
    uri = client.open(specs / "goalkeeper.gk")
    (d,) = client.diagnostics(uri)
    assert d["range"] == lsp_range(11, 0, 11, 17)  # import "field.gk"
    assert d["code"] == "GK002" and d["message"].startswith("in field.gk: unexpected '}'")
    (where,) = d["relatedInformation"]
    assert where["location"]["uri"] == field.resolve().as_uri()
    assert where["location"]["range"]["start"] == {"line": 27, "character": 0}
    field_uri = client.open(field)
    (own,) = client.diagnostics(field_uri)
    assert own["code"] == "GK002" and own["range"]["start"] == {"line": 27, "character": 0}
    # fixing the import in the editor clears both
    client.change(field_uri, (SPECS / "field.gk").read_text(encoding="utf-8"), 2)
    assert client.diagnostics(field_uri) == []
    # the importer is published again on every change of its import: at last clean
    assert client.diagnostics(uri, lambda ds: not ds) == []


def test_a_changed_file_is_checked_again_without_reading_its_imports_again(
        client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    for version in range(2, 5):
        client.change(uri, text + "\n" * version, version)
        assert client.diagnostics(uri) == []
    stats = client.request("gkdsl/stats", None)
    field, gk = str((specs / "field.gk").resolve()), str((specs / "goalkeeper.gk").resolve())
    world = str((specs / "field_world.gk").resolve())  # field.gk's own import
    assert stats["reads"] == {field: 1, world: 1}  # goalkeeper.gk's text comes from the editor
    assert stats["parses"] == {gk: 4, field: 1, world: 1}


# -- hover -------------------------------------------------------------------------------
def hover(client: LspClient, uri: str, text: str, needle: str, nth: int = 0) -> str:
    answer = client.request("textDocument/hover", doc(uri, at(text, needle, nth, 1)))
    assert answer["contents"]["kind"] == "markdown"
    return str(answer["contents"]["value"])


def test_hover_says_what_a_name_is_and_how_it_is_declared(
        client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    assert hover(client, uri, text, "CatchBall until") == (
        "**action** `CatchBall`\n\n- running: `GKSeeBall, GKClose2Ball`\n"
        "- effects: `GKHasBall`\n- rate: catch_rate (= 1.2) for every effect\n\n"
        "_declared in goalkeeper.gk:67_")
    assert "- rate of `BallStopped`: save_on_line (= 0.6)" in hover(
        client, uri, text, "DefendOnGoalLine until")
    assert hover(client, uri, text, "GKHasBall", 3) == (
        "**predicate** `GKHasBall`\n\n- initially **false**\n\n_declared in field.gk:19_")
    assert hover(client, uri, text, "BallInPenaltyArea:") == (
        "**predicate** `BallInPenaltyArea`\n\n- initially **true** (declared `= true`)\n"
        "- in exclusive group `BallZone` { BallInGoal, BallInCloseGoal, BallInPenaltyArea, "
        "BallInOffGoal }\n\n_declared in field_world.gk:13_")
    assert hover(client, uri, text, "GKLosesSightOfBall") == (
        "**event** `GKLosesSightOfBall`\n\n- when: `GKSeeBall, not GKHasBall`\n"
        "- then: `not GKSeeBall`\n- rate: 0.0167\n\n_declared in goalkeeper.gk:23_")
    task = hover(client, uri, text, "LeaveGoal\n")
    assert task.startswith("**task** `LeaveGoal`\n\n```gk\ntask LeaveGoal {\n    repeat {\n")
    assert task.endswith("    } until GKHasBall\n}\n```\n\n_declared in goalkeeper.gk:92_")
    assert hover(client, uri, text, "Back weight") == (
        "**alternative** `Back`\n\n- alternative of choice point `LeaveOrStay`, weight 0.1\n\n"
        "```gk\nBack weight 0.1: {\n    do Go2HomePosition\n"
        "    do DefendOnGoalLine until not BallInPenaltyArea\n"
        "}\n```\n\n_declared in goalkeeper.gk:119_")
    assert hover(client, uri, text, "save_off_line }") == (
        "**constant** `save_off_line`\n\n- value: 0.9\n\n_declared in goalkeeper.gk:47_")


def test_hover_on_a_constant_shows_the_settings_override(specs: Path) -> None:
    client = start(specs, {"set": {"catch_rate": 2.5}})
    try:
        uri, text = opened(client, specs)
        assert hover(client, uri, text, "catch_rate\n") == (
            "**constant** `catch_rate`\n\n- value: 1.2\n"
            "- **2.5** in this session (`--set catch_rate=...` in the settings)\n\n"
            "_declared in goalkeeper.gk:48_")
        assert "- rate: catch_rate (= 2.5) for every effect" in hover(
            client, uri, text, "CatchBall until")
    finally:
        client.close()


# -- navigation --------------------------------------------------------------------------
def test_definition_goes_to_the_declaration_across_imports(
        client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    found = client.request("textDocument/definition", doc(uri, at(text, "CatchBall until", 0, 2)))
    assert found == {"uri": uri, "range": lsp_range(66, 7, 66, 16)}
    found = client.request("textDocument/definition", doc(uri, at(text, "GKHasBall", 3)))
    assert found == {"uri": (specs / "field.gk").resolve().as_uri(),
                     "range": lsp_range(18, 10, 18, 19)}
    found = client.request("textDocument/definition", doc(uri, at(text, '"field.gk"', 0, 3)))
    assert found == {"uri": (specs / "field.gk").resolve().as_uri(),
                     "range": lsp_range(0, 0, 0, 1)}


def test_references_list_every_use_across_imports(client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    refs = client.request("textDocument/references", {
        **doc(uri, at(text, "action CatchBall", 0, 8)), "context": {"includeDeclaration": True}})
    assert sorted((r["range"]["start"]["line"], r["range"]["start"]["character"])
                  for r in refs) == [(66, 7), (97, 34), (125, 19)]
    refs = client.request("textDocument/references", {
        **doc(uri, at(text, "GKInPosition")), "context": {"includeDeclaration": False}})
    field = (specs / "field.gk").resolve().as_uri()
    assert sorted((r["uri"] == field, r["range"]["start"]["line"]) for r in refs) == [
        (False, 39), (False, 40), (False, 50), (True, 79), (True, 80)]


def _code_occurrences(text: str, name: str) -> int:
    code = "\n".join(line.split("#")[0] for line in text.split("\n"))
    return len(re.findall(rf"\b{name}\b", code))


def test_rename_edits_every_file_of_the_spec(client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    edit = client.request("textDocument/rename", {
        **doc(uri, at(text, "GKHasBall", 3)), "newName": "KeeperHoldsBall"})
    field = specs / "field.gk"
    changes = edit["changes"]
    assert set(changes) == {uri, field.resolve().as_uri()}
    assert len(changes[uri]) == _code_occurrences(text, "GKHasBall") == 12
    field_text = field.read_text(encoding="utf-8")
    assert len(changes[field.resolve().as_uri()]) == _code_occurrences(field_text, "GKHasBall")
    for path, edits in ((specs / "goalkeeper.gk", changes[uri]),
                        (field, changes[field.resolve().as_uri()])):
        path.write_text(_apply(path.read_text(encoding="utf-8"), edits), encoding="utf-8")
    unit = compile_spec(specs / "goalkeeper.gk")  # the renamed spec still compiles
    assert unit.spec is not None and "KeeperHoldsBall" in {p.name for p in unit.spec.predicates}
    assert "GKHasBall" not in {p.name for p in unit.spec.predicates}


def _apply(text: str, edits: list[dict[str, Any]]) -> str:
    lines = text.split("\n")
    for e in sorted(edits, key=lambda e: (e["range"]["start"]["line"],
                                          e["range"]["start"]["character"]), reverse=True):
        s, end = e["range"]["start"], e["range"]["end"]
        assert s["line"] == end["line"]
        row = lines[s["line"]]
        lines[s["line"]] = row[:s["character"]] + e["newText"] + row[end["character"]:]
    return "\n".join(lines)


def test_rename_refuses_a_name_that_is_taken(client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    answer = client.request_raw("textDocument/rename", {
        **doc(uri, at(text, "GKHasBall", 3)), "newName": "GKSeeBall"})
    assert "already declared" in answer["error"]["message"]


# -- outline and completion -----------------------------------------------------------------
def test_document_symbols_are_the_outline(client: LspClient, specs: Path) -> None:
    uri, _ = opened(client, specs)
    symbols = client.request("textDocument/documentSymbol", {"textDocument": {"uri": uri}})
    outline = [(s["name"], s["detail"], [c["name"] for c in s.get("children") or []])
               for s in symbols]
    assert outline == [
        ("GameStart", "predicate", []), ("GameOver", "predicate", []),
        ("GKSeeBall", "predicate", []), ("GameEnds", "event", []),
        ("GKLosesSightOfBall", "event", []), ("GKSeesBallAgain", "event", []),
        ("StopGK", "action", []), ("Go2HomePosition", "action", []),
        ("save_on_line", "constant", []), ("save_off_line", "constant", []),
        ("catch_rate", "constant", []), ("DefendOnGoalLine", "action", []),
        ("GoTowardsTheBall", "action", []), ("CloseTheShotAngle", "action", []),
        ("CatchBall", "action", []), ("KickBall", "action", []), ("GKStop", "task", []),
        ("LeaveGoal", "task", ["KickOrCatch"]), ("BallInterception", "task", ["LeaveOrStay"]),
        ("DistributeBall2Teammates", "task", []), ("GKDefend", "task", []),
        ("GKTask", "task", [])]
    leave = symbols[17]
    (choice,) = leave["children"]
    assert [(a["name"], a["detail"]) for a in choice["children"]] == [
        ("T1", "alternative"), ("T2", "alternative")]
    assert leave["range"] == lsp_range(91, 0, 101, 1)  # the whole task
    assert leave["selectionRange"] == lsp_range(91, 5, 91, 14)  # its name


def labels(client: LspClient, uri: str, position: dict[str, int]) -> list[str]:
    answer = client.request("textDocument/completion", doc(uri, position))
    return sorted(i["label"] for i in answer["items"])


ACTIONS = ["CatchBall", "CloseTheShotAngle", "DefendOnGoalLine", "Go2HomePosition",
           "GoTowardsTheBall", "KickBall", "StopGK"]
TASKS = ["BallInterception", "DistributeBall2Teammates", "GKDefend", "GKStop", "GKTask",
         "LeaveGoal"]


def test_completion_offers_the_names_that_can_stand_there(
        client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    assert labels(client, uri, at(text, "do StopGK", 0, 3)) == sorted(ACTIONS + TASKS)
    assert labels(client, uri, at(text, "do KickBall\n", 0, 5)) == sorted(ACTIONS + TASKS)
    predicates = labels(client, uri, at(text, "when GKSeeBall: do", 0, 5))
    assert "not" in predicates and "BallInGoal" in predicates and "GKTask" not in predicates
    assert len(predicates) == 14 + 3 + 1  # every predicate of field.gk and goalkeeper.gk, `not`
    assert labels(client, uri, at(text, "rate catch_rate", 0, 5)) == [
        "catch_rate", "save_off_line", "save_on_line"]
    assert labels(client, uri, at(text, "root GKTask", 0, 5)) == TASKS
    top = labels(client, uri, at(text, "root GKTask"))
    assert "task" in top and "predicate" in top and "do" not in top
    # while a line is being typed the file does not parse: the last good names serve
    typing = text.replace("    do GKStop\n}", "    do \n}", 1)
    client.change(uri, typing, 2)
    assert client.diagnostics(uri)[0]["code"] == "GK002"
    assert labels(client, uri, at(typing, "    do \n}", 0, 7)) == sorted(ACTIONS + TASKS)
    in_task = labels(client, uri, at(typing, "    do \n}", 0, 4))
    assert {"do", "choose", "branch", "repeat"} <= set(in_task) and "event" not in in_task


def test_formatting_returns_the_canonical_layout(client: LspClient, specs: Path) -> None:
    uri, text = opened(client, specs)
    assert client.request("textDocument/formatting", {
        "textDocument": {"uri": uri}, "options": {"tabSize": 4, "insertSpaces": True}}) == []
    messy = text.replace("event GameEnds {  #", "event    GameEnds{#", 1)
    client.change(uri, messy, 2)
    (edit,) = client.request("textDocument/formatting", {
        "textDocument": {"uri": uri}, "options": {"tabSize": 4, "insertSpaces": True}})
    assert edit["newText"] == text


# -- the check lens ---------------------------------------------------------------------------
def test_the_check_lens_reports_a_failing_property_with_its_trace(
        client: LspClient, specs: Path) -> None:
    gk = specs / "goalkeeper.gk"
    text = gk.read_text(encoding="utf-8") + "check never GKHasBall\n"
    gk.write_text(text, encoding="utf-8")
    uri = client.open(gk)
    assert client.diagnostics(uri) == []
    (lens,) = client.request("textDocument/codeLens", {"textDocument": {"uri": uri}})
    assert lens["command"]["command"] == "gkdsl.check"
    assert lens["range"]["start"] == {"line": 167, "character": 0}  # the first `check`
    started = client.request("workspace/executeCommand", {
        "command": "gkdsl.check", "arguments": [uri]})
    assert started == {"started": True}
    client.wait_for("workspace/codeLens/refresh")  # the lens now offers to cancel
    (d,) = client.diagnostics(uri, lambda ds: bool(ds), timeout=120)
    assert d["source"] == "gkdsl check" and d["severity"] == 1
    assert d["range"] == lsp_range(185, 0, 185, 21)
    assert d["message"].startswith("check never GKHasBall FAILS: ")
    steps = d["relatedInformation"]
    assert len(steps) == 16
    assert steps[-1]["message"] == "16. action CatchBall achieves GKHasBall"
    assert steps[-1]["location"] == {"uri": uri, "range": lsp_range(69, 9, 69, 19)}  # its rate
    assert steps[8]["message"] == "9. LeaveGoal starts CloseTheShotAngle"
    summary = client.wait_for("window/showMessage")
    assert summary["message"].endswith("5 hold; 1 FAIL")
    client.wait_for("workspace/codeLens/refresh")  # and again offers to run
    (lens,) = client.request("textDocument/codeLens", {"textDocument": {"uri": uri}})
    assert lens["command"]["title"] == "\u25b6 check this spec"
    # an edit makes the finding stale: it goes
    client.change(uri, text + "\n", 2)
    assert client.diagnostics(uri) == []


def test_the_check_lens_stops_at_the_state_limit(specs: Path) -> None:
    client = start(specs, {"maxStates": 50})
    try:
        uri, _ = opened(client, specs)
        client.request("workspace/executeCommand", {"command": "gkdsl.check",
                                                    "arguments": [uri]})
        (d,) = client.diagnostics(uri, lambda ds: bool(ds), timeout=120)
        assert d["code"] == "GK503" and d["source"] == "gkdsl check"
    finally:
        client.close()
