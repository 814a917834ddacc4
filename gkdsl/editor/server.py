"""The language server's wiring: LSP messages in, the feature modules' answers out.

pygls reads and writes JSON-RPC on stdio and runs the handlers on one asyncio loop.
Analyses are quick (a parse of the changed file and a resolve: tens of
milliseconds), so they run on the loop, a short while after the last keystroke;
only the check lens's state-space exploration runs in a worker thread.
"""

from __future__ import annotations

import asyncio
import logging
import threading
from pathlib import Path
from typing import Any

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer

from gkdsl import __version__
from gkdsl.editor import checklens, completion, diagnostics, hover, navigation, outline
from gkdsl.editor.convert import cursor, path_to_uri, to_range, uri_to_path
from gkdsl.editor.workspace import Analysis, Workspace
from gkdsl.language.format import format_text
from gkdsl.source.diagnostics import CODES, GkError, explain, visible

DEBOUNCE_SECONDS = 0.15
STATS_REQUEST = "gkdsl/stats"


class GkServer(LanguageServer):
    def __init__(self) -> None:
        super().__init__("gkdsl", __version__,
                         text_document_sync_kind=lsp.TextDocumentSyncKind.Full)
        self.specs = Workspace()
        self.max_states = checklens.DEFAULT_MAX_STATES
        self.pending: dict[Path, asyncio.TimerHandle] = {}
        self.checks: dict[Path, list[lsp.Diagnostic]] = {}  # the check lens's findings
        self.running: dict[Path, threading.Event] = {}

    def settings(self, options: Any) -> None:
        """`{"set": {"NAME": VALUE}, "maxStates": N, "importPath": [DIR, ...]}`, bare or
        under "gkdsl"; importPath is the CLI's --import-path (the folders imports may
        also come from besides the spec's own)."""
        if not isinstance(options, dict):
            return
        options = options.get("gkdsl", options)
        values = options.get("set") or {}
        if isinstance(values, dict):
            self.specs.constants = tuple(sorted(
                (str(k), float(v)) for k, v in values.items()
                if isinstance(v, int | float | str) and _is_number(v)))
        if isinstance(options.get("maxStates"), int) and options["maxStates"] > 0:
            self.max_states = options["maxStates"]
        folders = options.get("importPath")
        if isinstance(folders, list):
            self.specs.search = tuple(Path(f) for f in folders
                                      if isinstance(f, str) and f and "\x00" not in f)

    def analysis(self, uri: str) -> tuple[Path, Analysis]:
        path = uri_to_path(uri)
        return path, self.specs.last_good(path)

    def publish(self, path: Path) -> None:
        analysis = self.specs.analyse(path)
        found = diagnostics.for_file(analysis, path) + self.checks.get(path, [])
        self.text_document_publish_diagnostics(
            lsp.PublishDiagnosticsParams(path_to_uri(path), found))

    def refresh_lenses(self) -> None:
        """Ask the editor to fetch the lenses again (their title says whether a check runs)."""
        workspace = self.client_capabilities.workspace
        lens = workspace.code_lens if workspace is not None else None
        if lens is not None and lens.refresh_support:
            self.workspace_code_lens_refresh(None)

    def publish_affected(self, changed: Path) -> None:
        """The changed document, and every open document that imports it."""
        self.publish(changed)
        for other in list(self.specs.documents):
            if other != changed and any(f.path.resolve() == changed
                                        for f in self.specs.analyse(other).files):
                self.publish(other)


def _is_number(v: object) -> bool:
    try:
        float(v)  # type: ignore[arg-type]
    except ValueError:
        return False
    return True


server = GkServer()


@server.feature(lsp.INITIALIZE)
def initialize(ls: GkServer, params: lsp.InitializeParams) -> None:
    ls.settings(params.initialization_options)
    warm_up(ls)  # before the answer: once initialized, the server answers at full speed


def _samples() -> dict[str, tuple[dict[str, Any], object]]:
    """For each request an editor sends while typing: its params, a typical answer."""
    where = {"textDocument": {"uri": "file:///warm-up.gk"},
             "position": {"line": 0, "character": 0}}
    zero = lsp.Range(lsp.Position(0, 0), lsp.Position(0, 1))
    place = lsp.Location("file:///warm-up.gk", zero)
    return {
        lsp.TEXT_DOCUMENT_HOVER: (where, lsp.Hover(lsp.MarkupContent(
            lsp.MarkupKind.Markdown, "x"), zero)),
        lsp.TEXT_DOCUMENT_COMPLETION: (where, lsp.CompletionList(False, [lsp.CompletionItem(
            "x", kind=lsp.CompletionItemKind.Keyword, detail="x")])),
        lsp.TEXT_DOCUMENT_DEFINITION: (where, place),
        lsp.TEXT_DOCUMENT_REFERENCES: ({**where, "context": {"includeDeclaration": True}},
                                       [place]),
        lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL: ({"textDocument": where["textDocument"]}, [
            lsp.DocumentSymbol("x", lsp.SymbolKind.Module, zero, zero, "x", children=[])]),
        lsp.TEXT_DOCUMENT_CODE_LENS: ({"textDocument": where["textDocument"]}, [
            lsp.CodeLens(zero, lsp.Command("x", "x", arguments=["x"]))]),
    }


def warm_up(ls: GkServer) -> None:
    """cattrs builds each message type's (un)structuring code on its first use, some
    100 ms for a hover: build them now, so that the first answers are as quick as the rest."""
    from gkdsl.compile import layers  # noqa: F401 (imported for the first analysis)
    from gkdsl.language.parse import parse_text

    parse_text("", "<warm-up>")  # builds the LALR tables
    protocol = ls.protocol
    for method, (params, result) in _samples().items():
        protocol.structure_message({"jsonrpc": "2.0", "id": 0, "method": method,
                                    "params": params})
        answer = protocol.get_result_type(method)
        if answer is not None:
            protocol._serialize_message(answer(id=0, result=result))
    protocol._serialize_message(lsp.PublishDiagnosticsNotification(
        lsp.PublishDiagnosticsParams("file:///warm-up.gk", [lsp.Diagnostic(
            lsp.Range(lsp.Position(0, 0), lsp.Position(0, 1)), "x", code="GK000")])))


@server.feature(lsp.WORKSPACE_DID_CHANGE_CONFIGURATION)
def did_change_configuration(ls: GkServer, params: lsp.DidChangeConfigurationParams) -> None:
    ls.settings(params.settings)
    for path in list(ls.specs.documents):
        ls.publish(path)


@server.feature(lsp.TEXT_DOCUMENT_DID_OPEN)
def did_open(ls: GkServer, params: lsp.DidOpenTextDocumentParams) -> None:
    path = uri_to_path(params.text_document.uri)
    ls.specs.open(path, params.text_document.text)
    ls.publish_affected(path)


@server.feature(lsp.TEXT_DOCUMENT_DID_CHANGE)
def did_change(ls: GkServer, params: lsp.DidChangeTextDocumentParams) -> None:
    path = uri_to_path(params.text_document.uri)
    for change in params.content_changes:  # full sync: each change is the whole text
        ls.specs.open(path, change.text)
    ls.checks.pop(path, None)  # the check was of the text before
    waiting = ls.pending.pop(path, None)
    if waiting is not None:
        waiting.cancel()
    loop = asyncio.get_running_loop()
    ls.pending[path] = loop.call_later(DEBOUNCE_SECONDS, _debounced, ls, path)


def _debounced(ls: GkServer, path: Path) -> None:
    ls.pending.pop(path, None)
    if path in ls.specs.documents:
        ls.publish_affected(path)


@server.feature(lsp.TEXT_DOCUMENT_DID_CLOSE)
def did_close(ls: GkServer, params: lsp.DidCloseTextDocumentParams) -> None:
    path = uri_to_path(params.text_document.uri)
    ls.specs.close(path)
    ls.checks.pop(path, None)
    ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(path_to_uri(path), []))
    for other in list(ls.specs.documents):  # importers now see the file as it is on disk
        if any(f.path.resolve() == path for f in ls.specs.analyse(other).files):
            ls.publish(other)


@server.feature(lsp.TEXT_DOCUMENT_HOVER)
def on_hover(ls: GkServer, params: lsp.HoverParams) -> lsp.Hover | None:
    path, analysis = ls.analysis(params.text_document.uri)
    found = hover.hover_text(analysis, str(path), *cursor(params.position),
                             dict(ls.specs.constants))
    if found is None:
        return None
    text, span = found
    return lsp.Hover(lsp.MarkupContent(lsp.MarkupKind.Markdown, text), to_range(span))


@server.feature(lsp.TEXT_DOCUMENT_DEFINITION)
def on_definition(ls: GkServer, params: lsp.DefinitionParams) -> lsp.Location | None:
    path, analysis = ls.analysis(params.text_document.uri)
    return navigation.definition(analysis, str(path), *cursor(params.position))


@server.feature(lsp.TEXT_DOCUMENT_REFERENCES)
def on_references(ls: GkServer, params: lsp.ReferenceParams) -> list[lsp.Location]:
    path, analysis = ls.analysis(params.text_document.uri)
    return navigation.references(analysis, str(path), *cursor(params.position),
                                 params.context.include_declaration)


@server.feature(lsp.TEXT_DOCUMENT_PREPARE_RENAME)
def on_prepare_rename(ls: GkServer, params: lsp.PrepareRenameParams) -> lsp.Range | None:
    path, analysis = ls.analysis(params.text_document.uri)
    return navigation.prepare_rename(analysis, str(path), *cursor(params.position))


@server.feature(lsp.TEXT_DOCUMENT_RENAME)
def on_rename(ls: GkServer, params: lsp.RenameParams) -> lsp.WorkspaceEdit:
    path, analysis = ls.analysis(params.text_document.uri)
    return navigation.rename(analysis, str(path), *cursor(params.position), params.new_name)


@server.feature(lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
def on_symbols(ls: GkServer, params: lsp.DocumentSymbolParams) -> list[lsp.DocumentSymbol]:
    path, analysis = ls.analysis(params.text_document.uri)
    return outline.outline(analysis, str(path))


@server.feature(lsp.TEXT_DOCUMENT_COMPLETION,
                lsp.CompletionOptions(trigger_characters=[" ", ","]))
def on_completion(ls: GkServer, params: lsp.CompletionParams) -> lsp.CompletionList:
    path, analysis = ls.analysis(params.text_document.uri)
    text = ls.specs.documents.get(path) or analysis.text(str(path)) or ""
    items = completion.complete(analysis, text, *cursor(params.position))
    return lsp.CompletionList(is_incomplete=False, items=items)


@server.feature(lsp.TEXT_DOCUMENT_FORMATTING)
def on_formatting(ls: GkServer, params: lsp.DocumentFormattingParams) -> list[lsp.TextEdit]:
    path = uri_to_path(params.text_document.uri)
    text = ls.specs.documents.get(path)
    if text is None:
        return []
    try:
        formatted = format_text(text, str(path))
    except GkError:
        return []  # the diagnostics already say why
    if formatted == text:
        return []
    lines = text.split("\n")
    whole = lsp.Range(lsp.Position(0, 0), lsp.Position(len(lines), 0))
    return [lsp.TextEdit(whole, formatted)]


@server.feature(lsp.TEXT_DOCUMENT_CODE_LENS)
def on_code_lens(ls: GkServer, params: lsp.CodeLensParams) -> list[lsp.CodeLens]:
    path, analysis = ls.analysis(params.text_document.uri)
    return checklens.lenses(analysis, str(path), path in ls.running)


@server.command(checklens.CHECK_COMMAND)
async def check_command(ls: GkServer, *args: Any) -> dict[str, Any]:
    """Starts the check and answers at once; the findings come as diagnostics."""
    path = uri_to_path(str(args[0]))
    if path in ls.running:
        return {"started": False, "reason": "already running"}
    cancel = threading.Event()
    ls.running[path] = cancel
    asyncio.get_running_loop().create_task(_check(ls, path, cancel))
    ls.refresh_lenses()
    return {"started": True}


async def _check(ls: GkServer, path: Path, cancel: threading.Event) -> None:
    analysis = ls.specs.analyse(path)
    loop = asyncio.get_running_loop()
    try:
        outcome = await loop.run_in_executor(None, checklens.run, analysis, ls.max_states,
                                             cancel)
    except checklens.Cancelled:
        ls.window_show_message(lsp.ShowMessageParams(lsp.MessageType.Info,
                                                     "gkdsl check: cancelled"))
        return
    finally:
        ls.running.pop(path, None)
        ls.refresh_lenses()
    ls.checks[path] = checklens.to_diagnostics(outcome, path)
    ls.publish(path)
    ls.window_show_message(lsp.ShowMessageParams(lsp.MessageType.Info,
                                                 checklens.summary(outcome)))


@server.command(checklens.CANCEL_COMMAND)
def cancel_command(ls: GkServer, *args: Any) -> dict[str, Any]:
    cancel = ls.running.get(uri_to_path(str(args[0])))
    if cancel is not None:
        cancel.set()
    return {"cancelled": cancel is not None}


@server.command(diagnostics.EXPLAIN_COMMAND)
def explain_command(ls: GkServer, *args: Any) -> str:
    code = str(args[0]).upper() if args else ""
    text = explain(code) if code in CODES else f"unknown diagnostic code {code!r}"
    ls.window_show_message(lsp.ShowMessageParams(lsp.MessageType.Info, text))
    return text


@server.feature(STATS_REQUEST)
def stats(ls: GkServer, params: Any) -> dict[str, dict[str, int]]:
    """How often each file was read from disk and parsed (for tests and benchmarks)."""
    return {"reads": {str(p): n for p, n in ls.specs.reads.items()},
            "parses": {str(p): n for p, n in ls.specs.parses.items()}}


class _OneLine(logging.Formatter):
    """pygls logs a message it cannot read (bad JSON, an unknown method) with its
    traceback; an editor's log needs the cause in one line, escaped."""

    def format(self, record: logging.LogRecord) -> str:
        text = f"gkdsl lsp: {record.getMessage()}"
        if record.exc_info is not None and record.exc_info[1] is not None:
            text += f": {type(record.exc_info[1]).__name__}: {record.exc_info[1]}"
        return visible(text)


def serve() -> None:
    handler = logging.StreamHandler()
    handler.setFormatter(_OneLine())
    log = logging.getLogger("pygls")
    log.addHandler(handler)
    log.propagate = False
    server.start_io()
