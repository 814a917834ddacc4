"""GK errors and warnings as LSP diagnostics: exact range, code, and a link that runs
`gkdsl explain` on the code. A problem in an imported file is shown in the importing
file on the `import` line that brought it in, pointing at the real place."""

from __future__ import annotations

import json
from pathlib import Path
from urllib.parse import quote

from lsprotocol import types as lsp

from gkdsl.editor.convert import path_to_uri, to_location, to_range
from gkdsl.editor.workspace import Analysis
from gkdsl.source.diagnostics import Diagnostic, Severity

SOURCE = "gkdsl"
EXPLAIN_COMMAND = "gkdsl.explain"


def explain_link(code: str) -> lsp.CodeDescription:
    """A command URI: editors that follow it run the server's `gkdsl.explain`."""
    return lsp.CodeDescription(f"command:{EXPLAIN_COMMAND}?{quote(json.dumps([code]))}")


def _severity(d: Diagnostic) -> lsp.DiagnosticSeverity:
    if d.severity is Severity.ERROR:
        return lsp.DiagnosticSeverity.Error
    return lsp.DiagnosticSeverity.Warning


def _message(d: Diagnostic) -> str:
    return "\n".join([d.message, *(f"note: {n}" for n in d.notes)])


def to_lsp(d: Diagnostic, **extra: object) -> lsp.Diagnostic:
    return lsp.Diagnostic(range=to_range(d.span), message=_message(d), severity=_severity(d),
                          code=d.code, code_description=explain_link(d.code), source=SOURCE,
                          **extra)  # type: ignore[arg-type]


def for_file(analysis: Analysis, path: Path) -> list[lsp.Diagnostic]:
    """The diagnostics to show in ``path`` when it is analysed as the spec."""
    out = []
    for d in analysis.diagnostics:
        if d.span is None or Path(d.span.file).resolve() == path:
            out.append(to_lsp(d))
            continue
        at = analysis.via_import.get(d.span.file)
        if at is None or not d.is_error:  # an imported file's warnings are its own business
            continue
        name = Path(d.span.file).name
        related = [lsp.DiagnosticRelatedInformation(to_location(d.span), _message(d))]
        out.append(lsp.Diagnostic(
            range=to_range(at), message=f"in {name}: {_message(d)}", severity=_severity(d),
            code=d.code, code_description=explain_link(d.code), source=SOURCE,
            related_information=related))
    return out


def uri_of(path: Path) -> str:
    return path_to_uri(path)
