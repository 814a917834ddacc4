"""Reading input files as untrusted CI input: what gkdsl may open, and how much of it.

gkdsl runs on specs and PNML files from pull requests anyone can open, so every
input is read the same careful way: opened without blocking (a FIFO or a
terminal must not hang the run), checked with fstat to be a regular file (not a
device such as /dev/zero, not /proc, whose files claim size 0 and never end),
and read up to a cap. Imports are further confined to the folder of the spec
named on the command line and to the search paths the user names
(--import-path), after following symlinks. SECURITY.md states the rule.
"""

from __future__ import annotations

import errno
import os
import stat
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span

# Large enough for any hand-written or generated spec and for the MCC models the
# tests read (the largest is ~120 kB); small enough that a hostile file cannot
# make gkdsl hold gigabytes.
MAX_SPEC_BYTES = 8 * 1024 * 1024
MAX_PNML_BYTES = 64 * 1024 * 1024

# Pseudo file systems whose files are not data a spec could be: refused by name
# as well as by fstat, since some of them report regular files.
_VIRTUAL_ROOTS = (Path("/proc"), Path("/sys"), Path("/dev"))


def _is_under(path: Path, root: Path) -> bool:
    return path == root or root in path.parents


def _refuse_virtual(path: Path, shown: str, span: Span | None) -> None:
    real = Path(os.path.realpath(path))
    if any(_is_under(real, root) for root in _VIRTUAL_ROOTS):
        raise error("GK001", f"cannot read {shown}: not a regular file (a device or a "
                    "system file)", span)


def read_capped(path: Path, limit: int, span: Span | None = None, what: str = "file"
                ) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them; GK001 otherwise.

    Never blocks: O_NONBLOCK makes opening a FIFO without a writer return at
    once, and fstat then refuses it before any read.
    """
    shown = str(path)
    _refuse_virtual(path, shown, span)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise error("GK001", f"no such file: {shown}", span) from None
    except IsADirectoryError:
        raise error("GK001", f"is a directory, not a {what}: {shown}", span) from None
    except OSError as exc:
        raise error("GK001", f"cannot read {shown}: {exc.strerror or exc}", span) from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise error("GK001", f"is a directory, not a {what}: {shown}", span)
        if not stat.S_ISREG(info.st_mode):
            raise error("GK001", f"cannot read {shown}: not a regular file (a device, "
                        "FIFO or socket)", span)
        if info.st_size > limit:
            raise error("GK001", f"cannot read {shown}: {info.st_size:,} bytes is more than "
                        f"the {limit:,} gkdsl reads", span)
        return _read_at_most(fd, limit, shown, span)
    finally:
        os.close(fd)


def _read_at_most(fd: int, limit: int, shown: str, span: Span | None) -> bytes:
    """Read to the end, but never past ``limit`` (a file may grow while being read)."""
    chunks: list[bytes] = []
    total = 0
    while True:
        try:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
        except OSError as exc:
            if exc.errno == errno.EAGAIN:
                raise error("GK001", f"cannot read {shown}: no data ready", span) from None
            raise error("GK001", f"cannot read {shown}: {exc.strerror or exc}", span) from None
        if not chunk:
            return b"".join(chunks)
        total += len(chunk)
        if total > limit:
            raise error("GK001", f"cannot read {shown}: more than the {limit:,} bytes "
                        "gkdsl reads", span)
        chunks.append(chunk)


@dataclass(frozen=True, slots=True)
class ImportRoots:
    """Where imports may come from: the main spec's folder and the --import-path folders,
    each with symlinks resolved."""

    folders: tuple[Path, ...]

    @staticmethod
    def of(spec: Path, search: Sequence[Path] = ()) -> ImportRoots:
        folders = [Path(os.path.realpath(spec.parent if str(spec.parent) else Path(".")))]
        folders += [Path(os.path.realpath(p)) for p in search]
        return ImportRoots(tuple(dict.fromkeys(folders)))

    def allows(self, path: Path) -> bool:
        real = Path(os.path.realpath(path))
        return any(_is_under(real, root) for root in self.folders)


def locate_import(name: str, importer: Path, roots: ImportRoots, span: Span,
                  exists: Callable[[Path], bool] = Path.exists) -> Path:
    """The file an `import "name"` in ``importer`` means, or GK001 when it is not allowed.

    The name is looked up beside the importer, then in each search folder; the
    file found must be a ``.gk`` file inside one of the roots once symlinks are
    followed, so `../`, absolute paths and links cannot reach the rest of the disk.
    Nothing is opened here. ``exists`` lets the language server count a document
    open in the editor but not yet saved as there.
    """
    if not name.endswith(".gk"):
        raise error("GK001", f"cannot import '{_shown(name)}': imports name .gk files", span)
    if "\x00" in name:  # no file name holds NUL; the OS would refuse it with ValueError
        raise error("GK001", f"cannot import '{_shown(name)}': a file name has no NUL", span)
    candidates = [importer.parent / name, *(folder / name for folder in roots.folders[1:])]
    found = next((c for c in candidates if exists(c)), None)
    if found is None:
        # Only say what exists inside the roots; nothing about the rest of the disk.
        inside = next((c for c in candidates if roots.allows(c)), None)
        if inside is None:
            raise error("GK001", _outside(name), span)
        raise error("GK001", f"no such file: {inside}", span)
    if not roots.allows(found):
        raise error("GK001", _outside(name), span)
    return found


def _outside(name: str) -> str:
    return (f"cannot import '{_shown(name)}': imports must stay inside the spec's folder "
            "or an --import-path folder")


def _shown(name: str) -> str:
    """An import name as text safe to print (no control characters)."""
    return "".join(c if c.isprintable() else f"\\x{ord(c):02x}" for c in name)[:200]
