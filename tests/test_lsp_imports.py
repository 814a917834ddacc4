"""The language server keeps the CLI's import rule (SECURITY.md): an import is a regular
.gk file under the importing spec's folder or a folder the user names (the
`importPath` setting, the CLI's --import-path). Anything else gets the diagnostic
`gkdsl check` gives, and the server never reads the file.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hostile import run_capped
from lsp_client import LspClient
from util import ROOT

pytest.importorskip("pygls")

_BODY = "predicate A\naction Go { effects A rate 1 }\ntask T { do Go }\nroot T\n"
# Would be a GK002 of its own if it were ever parsed: the import's only diagnostic
# must be the refusal.
_OUTSIDE = "predicate Secret\nthis is not a spec {\n"


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """tmp/project/main.gk, and beside the project tmp/outside.gk and tmp/lib/shared.gk."""
    (tmp_path / "project").mkdir()
    (tmp_path / "outside.gk").write_text(_OUTSIDE, encoding="utf-8")
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "shared.gk").write_text("predicate Shared\n", encoding="utf-8")
    (tmp_path / "project" / "link.gk").symlink_to(tmp_path / "outside.gk")
    return tmp_path / "project"


def _cli_messages(spec: Path, *flags: str) -> list[tuple[str, int, str]]:
    """(code, line, message) of each error `gkdsl check` prints for ``spec``."""
    result = run_capped("check", spec, *flags, cwd=spec.parent)
    found = re.findall(r":(\d+):\d+: error\[(GK\d+)\]: (.*)", result.stderr)
    return [(code, int(line), message) for line, code, message in found]


def _server(folder: Path, options: object = None) -> LspClient:
    client = LspClient(folder, {"PYTHONPATH": str(ROOT)})
    client.initialize(folder, options)
    return client


_REFUSED = ["/etc/passwd", "../outside.gk", "link.gk", "/etc/shadow.gk", "../lib/shared.gk",
            "/proc/self/environ.gk"]


def test_an_import_outside_the_folders_is_refused_as_the_cli_refuses_it(project: Path) -> None:
    """One spec per refused import, all open in one server."""
    specs = []
    for n, name in enumerate(_REFUSED):
        spec = project / f"main{n}.gk"
        spec.write_text(f'import "{name}"\n' + _BODY, encoding="utf-8")
        expected = _cli_messages(spec)
        assert expected and all(code == "GK001" for code, _, _ in expected), (name, expected)
        specs.append((spec, expected))
    client = _server(project)
    try:
        for spec, expected in specs:
            uri = client.open(spec)
            found = client.diagnostics(uri, lambda ds: bool(ds))
            got = [(d["code"], d["range"]["start"]["line"] + 1, d["message"]) for d in found]
            assert got == expected, spec.read_text(encoding="utf-8")
            assert "Secret" not in str(found) and "root:" not in str(found)
        reads = client.request("gkdsl/stats", None)["reads"]
        assert not any("outside" in path or "passwd" in path or "shared" in path
                       for path in reads), reads  # never opened, not even to be refused
    finally:
        client.close()


def test_the_import_path_setting_is_the_clis_import_path(project: Path) -> None:
    spec = project / "main.gk"
    spec.write_text('import "shared.gk"\n' + _BODY, encoding="utf-8")
    lib = project.parent / "lib"
    assert _cli_messages(spec, "--import-path", str(lib)) == []
    refused = _cli_messages(spec)
    assert [code for code, _, _ in refused] == ["GK001"]
    client = _server(project, {"importPath": [str(lib)]})
    try:
        uri = client.open(spec)
        assert client.diagnostics(uri) == []
        reads = client.request("gkdsl/stats", None)["reads"]
        assert reads == {str((lib / "shared.gk").resolve()): 1}
        client.notify("workspace/didChangeConfiguration", {"settings": {"importPath": []}})
        client.change(uri, spec.read_text(encoding="utf-8") + "\n", 2)
        found = client.diagnostics(uri, lambda ds: bool(ds))
        assert [(d["code"], d["message"]) for d in found] == [(c, m) for c, _, m in refused]
    finally:
        client.close()
