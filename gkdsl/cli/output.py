"""Writing results: all files or none, never onto an input, never half a file.

Every output is rendered in memory first; then each is written to a temporary
file beside its target and renamed over it. An error before the renames
leaves every existing file untouched and creates none. Ctrl-C (SIGINT) and
SIGTERM are held back while files are staged and renamed, and delivered once
the temporary files are gone, so an interrupted run leaves no temporary file
and no half-written output either.
"""

from __future__ import annotations

import json
import math
import os
import signal
import tempfile
from collections.abc import Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path

from gkdsl.cli.common import argv_span
from gkdsl.source.diagnostics import Diagnostic, error

_HELD = {signal.SIGINT, signal.SIGTERM}


def write_all(files: Mapping[Path, str | bytes], inputs: Iterable[Path | str] = (),
              arguments: Mapping[Path, str] = {}) -> None:  # noqa: B006 (never mutated)
    """Write every file or none; GK001 for a file that is an input of this run.

    ``arguments`` gives, for an output, the command-line text that named it (a
    flag's value, or the output folder), so that an error has a caret under it.
    """
    try:
        _refuse_inputs(files, inputs)
        with _signals_held():
            _write_staged(files)
    except _Failure as failure:
        text = arguments.get(failure.path)
        span = argv_span(text) if text else None
        raise error("GK001", failure.message, span) from None


class _Failure(Exception):
    def __init__(self, path: Path, message: str) -> None:
        super().__init__(message)
        self.path, self.message = path, message


def _refuse_inputs(files: Mapping[Path, str | bytes], inputs: Iterable[Path | str]) -> None:
    """An output that is one of the run's inputs (the spec, an import, a PNML target)
    would overwrite the only copy of what the user wrote."""
    read = {_identity(Path(p)) for p in inputs} - {None}
    for path in files:
        if _identity(path) in read:
            raise _Failure(path, f"cannot write '{path}': it is an input of this run; "
                        "give another file name")


def _identity(path: Path) -> tuple[int, int] | None:
    """The (device, inode) of an existing file, so that links and `./x` match too."""
    try:
        info = os.stat(path)
    except (OSError, ValueError):
        return None
    return (info.st_dev, info.st_ino)


def _write_staged(files: Mapping[Path, str | bytes]) -> None:
    staged: list[tuple[str, Path]] = []
    try:
        for path, text in files.items():
            _check_target(path)
            _stage(path, text.encode("utf-8") if isinstance(text, str) else text, staged)
        for tmp, path in staged:
            try:
                os.replace(tmp, path)
            except OSError as exc:
                raise _Failure(path, f"cannot write '{path}': {exc.strerror}") from None
        staged.clear()
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def _check_target(path: Path) -> None:
    if path.is_dir():
        raise _Failure(path, f"cannot write '{path}': it is a directory; give a file name")
    if path.parent.exists() and not path.parent.is_dir():
        raise _Failure(path, f"cannot write '{path}': {path.parent} is a file, not a "
                    "directory")


def _stage(path: Path, data: bytes, staged: list[tuple[str, Path]]) -> None:
    """A temporary file beside ``path`` holding ``data``; it is put on ``staged`` as
    soon as it exists, so that any failure after that removes it."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    except OSError as exc:
        folder = path.parent if str(path.parent) else Path(".")
        raise _Failure(path, f"cannot write '{path}': {exc.strerror} (folder "
                    f"'{folder}')") from None
    staged.append((tmp, path))
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        # mkstemp makes 0600 files; outputs get the usual rights under the umask
        os.chmod(tmp, 0o666 & ~_umask())
    except OSError as exc:
        raise _Failure(path, f"cannot write '{path}': {exc.strerror}") from None


@contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM wait until the block is done (and its clean-up with it)."""
    try:
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)
    except (AttributeError, ValueError, OSError):  # not the main thread, or no such call
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


# -- strict JSON ----------------------------------------------------------------
def strict(value: object) -> object:
    """``value`` with every NaN and infinity replaced by null: JSON has no such numbers,
    and a reader that rejects them (most do) would reject the whole report."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): strict(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [strict(v) for v in value]
    return value


def dumps(value: object) -> str:
    """Strict JSON text (numbers or null, never NaN or Infinity), indented."""
    return json.dumps(strict(value), indent=2, allow_nan=False)


def json_errors(diagnostics: Sequence[Diagnostic]) -> str:
    """The first error's fields at the top (code, message, file, line, column), and
    every diagnostic under "diagnostics", for CI tools that read stdout."""
    items = [diagnostic_json(d) for d in diagnostics]
    first = next((i for i, d in enumerate(diagnostics) if d.is_error), 0)
    return dumps({"ok": False, **items[first], "diagnostics": items})


def diagnostic_json(d: Diagnostic) -> dict[str, object]:
    span = d.span
    return {"code": d.code, "severity": d.severity.value, "message": d.message,
            "file": span.file if span else None, "line": span.line if span else None,
            "column": span.column if span else None,
            "end_line": span.end_line if span else None,
            "end_column": span.end_column if span else None, "notes": list(d.notes)}
