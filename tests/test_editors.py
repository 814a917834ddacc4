"""The editor files: the TextMate grammar colours what the .gk grammar has, and the VS
Code folder carries the same grammar and points at files that exist."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path
from types import ModuleType

from util import ROOT

EDITORS = ROOT / "editors"
GRAMMAR = EDITORS / "textmate" / "gk.tmLanguage.json"


def _picture() -> ModuleType:
    """scripts/editor_picture.py colours with the grammar the way TextMate does."""
    spec = importlib.util.spec_from_file_location("editor_picture",
                                                  ROOT / "scripts" / "editor_picture.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def scopes(line: str) -> dict[str, str]:
    pic = _picture()
    rules = pic.rules(json.loads(GRAMMAR.read_text(encoding="utf-8")))
    return {line[s:e]: scope for s, e, scope in pic.highlight(line, rules)}


def test_every_keyword_of_the_language_is_coloured() -> None:
    lark = (ROOT / "gkdsl" / "language" / "grammar.lark").read_text(encoding="utf-8")
    keywords = {k for k in re.findall(r'"([a-z_]+)"', lark)}
    assert {"do", "until", "choose", "predicate", "exclusive", "safe", "reachable"} <= keywords
    for word in sorted(keywords):
        line = f"check {word}" if word in {"safe", "live", "quasi_live", "deadlock_free",
                                           "reversible", "bounded", "always", "never",
                                           "reachable"} else word
        scope = scopes(line)[word]
        assert not scope.startswith("variable"), (word, scope)


def test_a_spec_line_is_coloured_by_what_each_part_is() -> None:
    found = scopes("    T2 weight 0.5: do CatchBall until GKHasBall or not X  # the catch")
    assert found["T2"] == "entity.name.label.gk"
    assert found["0.5"] == "constant.numeric.gk"
    assert found["CatchBall"] == "entity.name.function.call.gk"
    assert found["GKHasBall"] == "variable.other.gk"
    assert found["not"] == "keyword.operator.logical.gk"
    assert found["# the catch"] == "comment.line.number-sign.gk"
    assert scopes("action CatchBall {")["CatchBall"] == "entity.name.function.gk"
    assert scopes('import "field.gk"  // shared')['"field.gk"'] == "string.quoted.double.gk"
    assert "1e-3" not in scopes("rate P1e3")  # a digit inside a name is not a number


def test_the_vscode_folder_is_complete() -> None:
    vscode = EDITORS / "vscode"
    manifest = json.loads((vscode / "package.json").read_text(encoding="utf-8"))
    (grammar,) = manifest["contributes"]["grammars"]
    assert (vscode / grammar["path"]).read_bytes() == GRAMMAR.read_bytes()
    (language,) = manifest["contributes"]["languages"]
    assert language["extensions"] == [".gk"]
    assert (vscode / language["configuration"]).is_file()
    assert (vscode / manifest["main"]).is_file()
    assert "vscode-languageclient" in manifest["dependencies"]
    assert Path(vscode / "README.md").read_text(encoding="utf-8").count("gkdsl lsp") >= 1
