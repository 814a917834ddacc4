"""Safe XML reading: expat into a tiny element tree that remembers where each start tag is.

Every complaint about the input (GK502) can then point at the offending element;
entity declarations, which could blow a small file up to gigabytes, are refused.
"""

from __future__ import annotations

import bisect
import re
import xml.parsers.expat
from collections.abc import Iterator
from dataclasses import dataclass, field

from gkdsl.source.diagnostics import GkError, error
from gkdsl.source.span import Span

# A start tag up to its closing '>', skipping '>' inside quoted attribute values.
_START_TAG = re.compile(rb"<[^>\"']*(?:(?:\"[^\"]*\"|'[^']*')[^>\"']*)*>")


@dataclass(eq=False)
class Element:
    tag: str  # local name, namespace stripped
    namespace: str
    attrs: dict[str, str]
    span: Span
    children: list[Element] = field(default_factory=list)
    parts: list[str] = field(default_factory=list)

    @property
    def text(self) -> str:
        return "".join(self.parts).strip()

    def child(self, tag: str) -> Element | None:
        return next((c for c in self.children if c.tag == tag), None)

    def all(self, tag: str) -> Iterator[Element]:
        return (c for c in self.children if c.tag == tag)


class _Positions:
    """Turns expat's byte offsets into 1-based line and character columns."""

    def __init__(self, data: bytes, file: str) -> None:
        self._data = data
        self._file = file
        self._starts = [0] + [m.end() for m in re.finditer(rb"\n", data)]

    def at(self, offset: int) -> tuple[int, int]:
        line = bisect.bisect_right(self._starts, offset) - 1
        start = self._starts[line]
        column = len(self._data[start:offset].decode("utf-8", errors="replace")) + 1
        return line + 1, column

    def start_tag(self, offset: int) -> Span:
        """The span of the start tag at ``offset`` (or of its first character)."""
        line, column = self.at(offset)
        match = _START_TAG.match(self._data, offset)
        if match is None:
            return Span.point(self._file, line, column)
        end_line, end_column = self.at(match.end())
        return Span(self._file, line, column, end_line, end_column)


def parse_xml(data: bytes, file: str) -> Element:
    positions = _Positions(data, file)
    parser = xml.parsers.expat.ParserCreate(namespace_separator=" ")
    parser.buffer_text = True
    stack: list[Element] = []
    roots: list[Element] = []

    def start(name: str, attrs: dict[str, str]) -> None:
        namespace, _, local = name.rpartition(" ")
        element = Element(local, namespace, attrs, positions.start_tag(parser.CurrentByteIndex))
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(_name: str) -> None:
        stack.pop()

    def characters(text: str) -> None:
        if stack:
            stack[-1].parts.append(text)

    def entity(name: str, *_args: object) -> None:
        # Entities can blow a small file up to gigabytes; PNML never needs them.
        line, column = positions.at(parser.CurrentByteIndex)
        raise error(
            "GK502",
            f"entity declaration '{name}' is not allowed in PNML",
            Span.point(file, line, column),
        )

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
    parser.EntityDeclHandler = entity
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        raise _xml_error(exc, parser, positions, file) from None
    except (LookupError, UnicodeError) as exc:  # an XML declaration naming a bad encoding
        raise error("GK502", f"cannot decode the file: {exc}", Span.point(file, 1, 1)) from None
    return roots[0]


def _xml_error(
    exc: xml.parsers.expat.ExpatError,
    parser: xml.parsers.expat.XMLParserType,
    positions: _Positions,
    file: str,
) -> GkError:
    reason = xml.parsers.expat.errors.messages[exc.code]
    if parser.ErrorByteIndex >= 0:
        line, column = positions.at(parser.ErrorByteIndex)
    else:
        line, column = exc.lineno, exc.offset + 1
    return error("GK502", f"not well-formed XML: {reason}", Span.point(file, line, column))
