"""Between gkdsl's spans (lines and columns from 1, end exclusive) and LSP's ranges
(lines and characters from 0), and between file names and URIs.

Columns are counted in characters, as lark counts them; LSP counts UTF-16 code
units, which differ only past the Basic Multilingual Plane (names are ASCII).
"""

from __future__ import annotations

from pathlib import Path
from urllib.parse import unquote, urlparse

from lsprotocol import types as lsp

from gkdsl.source.span import Span


def uri_to_path(uri: str) -> Path:
    parsed = urlparse(uri)
    return Path(unquote(parsed.path)).resolve()


def path_to_uri(path: str | Path) -> str:
    return Path(path).resolve().as_uri()


def to_range(span: Span | None) -> lsp.Range:
    if span is None:  # about the spec as a whole: its first line
        return lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0))
    return lsp.Range(lsp.Position(span.line - 1, span.column - 1),
                     lsp.Position(span.end_line - 1, span.end_column - 1))


def to_location(span: Span) -> lsp.Location:
    return lsp.Location(path_to_uri(span.file), to_range(span))


def cursor(position: lsp.Position) -> tuple[int, int]:
    """An LSP position as gkdsl's (line, column)."""
    return position.line + 1, position.character + 1
