"""gkdsl lsp: the language server for editors, on stdin and stdout (needs gkdsl[lsp])."""

from __future__ import annotations

import argparse

from gkdsl.cli.common import EXIT_OK, SubParsers
from gkdsl.source.diagnostics import SourceCache, error


def register(sub: SubParsers) -> None:
    s = sub.add_parser("lsp", help="run the language server on stdio (for editors; needs the "
                       "lsp extra: pip install 'gkdsl[lsp]')")
    s.add_argument("--stdio", action="store_true",
                   help="accepted for editors that pass it; stdio is the only transport")
    s.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    try:  # pygls is an optional extra: only this command needs it
        from gkdsl.editor.server import serve
    except ImportError as exc:
        if exc.name is None or exc.name.split(".")[0] not in {"pygls", "lsprotocol"}:
            raise
        raise error("GK004", f"gkdsl lsp needs {exc.name}: install it with "
                    "pip install 'gkdsl[lsp]'") from None
    serve()
    return EXIT_OK
