"""The editor's view of the specs: open documents over the files on disk.

Every analysis walks a spec's imports the way :func:`gkdsl.language.parse.parse`
does, but takes the text of open documents from the editor, keeps each file's
parse as long as its text is unchanged, and reads an imported file from disk
again only when its modification time or size changed. So re-checking a
changed spec re-parses that file and resolves again, and nothing else.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from gkdsl.language import ast, ir
from gkdsl.language.parse import parse_text
from gkdsl.language.resolve import resolve
from gkdsl.language.symbols import SymbolTable, symbol_table
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache, error
from gkdsl.source.files import MAX_SPEC_BYTES, ImportRoots, locate_import, read_capped
from gkdsl.source.span import Span


@dataclass(frozen=True)
class FileParse:
    path: Path
    text: str
    module: ast.Module | None
    errors: tuple[Diagnostic, ...] = ()


@dataclass(frozen=True)
class Analysis:
    """One spec as the editor sees it: the file named, and everything it imports."""

    main: Path
    files: tuple[FileParse, ...]  # imports first, the main file last
    symbols: SymbolTable
    diagnostics: tuple[Diagnostic, ...]
    spec: ir.Spec | None
    via_import: dict[str, Span] = field(default_factory=dict)  # file -> main's import of it

    @property
    def modules(self) -> tuple[ast.Module, ...]:
        return tuple(f.module for f in self.files if f.module is not None)

    @property
    def parsed(self) -> bool:
        """Did the main file itself parse?"""
        return bool(self.files) and self.files[-1].module is not None

    def text(self, file: str) -> str | None:
        return next((f.text for f in self.files if str(f.path) == file), None)

    def sources(self) -> SourceCache:
        cache = SourceCache()
        for f in self.files:
            cache.add(str(f.path), f.text)
        return cache


class Workspace:
    def __init__(self) -> None:
        self.documents: dict[Path, str] = {}  # open in the editor
        self.constants: tuple[tuple[str, float], ...] = ()  # the settings' --set
        self.search: tuple[Path, ...] = ()  # the settings' --import-path folders
        self.reads: Counter[Path] = Counter()  # disk reads, by file
        self.parses: Counter[Path] = Counter()
        self._disk: dict[Path, tuple[int, int, str]] = {}  # mtime_ns, size, text
        self._parsed: dict[Path, FileParse] = {}
        self._analyses: dict[Path, tuple[tuple[object, ...], Analysis]] = {}
        self._good: dict[Path, Analysis] = {}  # the last analysis whose main file parsed

    # -- texts --------------------------------------------------------------------
    def open(self, path: Path, text: str) -> None:
        self.documents[path] = text

    def close(self, path: Path) -> None:
        self.documents.pop(path, None)

    def _text(self, path: Path, span: Span | None) -> str:
        if path in self.documents:
            return self.documents[path]
        try:
            st = path.stat()
        except FileNotFoundError:
            raise error("GK001", f"no such file: {path}", span) from None
        except OSError as exc:
            raise error("GK001", f"cannot read {path}: {exc.strerror}", span) from None
        known = self._disk.get(path)
        if known is not None and known[:2] == (st.st_mtime_ns, st.st_size):
            return known[2]
        if path.is_dir():
            raise error("GK001", f"is a directory, not a .gk file: {path}", span)
        # Read as any input is (gkdsl.source.files): a FIFO or a device named by an
        # import must not hang the server, nor a huge file fill its memory.
        data = read_capped(path, MAX_SPEC_BYTES, span, ".gk file")
        try:
            text = data.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise error("GK001", f"not UTF-8 text: {path} (byte {exc.start})", span) from None
        self.reads[path] += 1
        self._disk[path] = (st.st_mtime_ns, st.st_size, text)
        return text

    def _parse(self, path: Path, text: str) -> FileParse:
        known = self._parsed.get(path)
        if known is not None and known.text == text:
            return known
        self.parses[path] += 1
        try:
            parsed = FileParse(path, text, parse_text(text, str(path)))
        except GkError as exc:
            parsed = FileParse(path, text, None, exc.diagnostics)
        except RecursionError:
            parsed = FileParse(path, text, None, (Diagnostic(
                "GK007", "the file nests too deeply to parse", Span.point(str(path), 1, 1)),))
        self._parsed[path] = parsed
        return parsed

    # -- analysis -----------------------------------------------------------------
    def analyse(self, path: Path) -> Analysis:
        files: dict[Path, FileParse] = {}
        problems: list[Diagnostic] = []
        via: dict[str, Span] = {}
        self._load(path, files, problems, via, (), None, ImportRoots.of(path, self.search))
        order = tuple(files.values())
        key = (tuple(id(f) for f in order), tuple(problems), self.constants, self.search)
        cached = self._analyses.get(path)
        if cached is not None and cached[0] == key:
            return cached[1]
        analysis = self._resolve(path, order, problems, via)
        self._analyses[path] = (key, analysis)
        if analysis.parsed:
            self._good[path] = analysis
        return analysis

    def last_good(self, path: Path) -> Analysis:
        """The analysis to navigate by: the current one, or the last whose file parsed."""
        now = self.analyse(path)
        return now if now.parsed else self._good.get(path, now)

    def _exists(self, path: Path) -> bool:
        return path in self.documents or path.exists()

    def _load(self, path: Path, files: dict[Path, FileParse], problems: list[Diagnostic],
              via: dict[str, Span], stack: tuple[Path, ...], span: Span | None,
              roots: ImportRoots) -> None:
        key = path.resolve()
        if key in stack:
            chain = " -> ".join(p.name for p in (*stack[stack.index(key):], key))
            problems.append(Diagnostic("GK003", f"import cycle: {chain}", span))
            return
        if key in files:
            return
        try:
            text = self._text(path, span)
        except GkError as exc:
            problems.extend(exc.diagnostics)
            return
        parsed = self._parse(path, text)
        problems.extend(parsed.errors)
        for item in parsed.module.items if parsed.module else ():
            if isinstance(item, ast.Import):
                try:  # the CLI's rule, by the CLI's code: nothing outside the roots is read
                    target = locate_import(item.path, path, roots, item.span, self._exists)
                except GkError as exc:
                    problems.extend(exc.diagnostics)
                    continue
                if not stack:
                    via.setdefault(str(target), item.span)
                before = set(files)
                self._load(target, files, problems, via, (*stack, key), item.span, roots)
                if not stack:  # everything this import brought in is shown at it
                    for new in set(files) - before:
                        via.setdefault(str(files[new].path), item.span)
        files[key] = parsed

    def _resolve(self, path: Path, files: tuple[FileParse, ...], problems: list[Diagnostic],
                 via: dict[str, Span]) -> Analysis:
        modules = tuple(f.module for f in files if f.module is not None)
        symbols = symbol_table(modules)
        if problems:  # as for the compiler: no names are resolved past a file that failed
            return Analysis(path, files, symbols, tuple(problems), None, via)
        try:
            spec, warnings = resolve(modules, self.constants)
        except GkError as exc:
            return Analysis(path, files, symbols, exc.diagnostics, None, via)
        return Analysis(path, files, symbols, (*warnings, *_build_problems(spec)), spec, via)


def _build_problems(spec: ir.Spec) -> Sequence[Diagnostic]:
    """What building the root's layers finds beyond resolve (no root, nesting too deep)."""
    from gkdsl.compile.layers import build_layers

    if not spec.tasks:  # a file of shared declarations, like field.gk: nothing to build
        return ()
    if spec.root is None:
        return (Diagnostic("GK105", "no root task: add `root TaskName` to the spec"),)
    try:
        build_layers(spec, None)
    except GkError as exc:
        return exc.diagnostics
    except RecursionError:
        return (Diagnostic("GK007", "the spec nests sub-tasks too deeply to expand"),)
    return ()
