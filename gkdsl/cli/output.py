"""Writing results: all files or none.

Every output is rendered in memory first; then each is written to a temporary
file beside its target and renamed over it. An error before the renames
leaves every existing file untouched and creates none.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

from gkdsl.source.diagnostics import error


def write_all(files: Mapping[Path, str | bytes]) -> None:
    staged: list[tuple[str, Path]] = []
    try:
        for path, text in files.items():
            if path.is_dir():
                raise error("GK001", f"cannot write {path}: it is a directory; give a file name")
            if path.parent.exists() and not path.parent.is_dir():
                raise error("GK001", f"cannot write {path}: {path.parent} is a file, not a "
                            "directory")
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
            except OSError as exc:
                raise error("GK001", f"cannot write {path}: {exc.strerror}") from None
            data = text.encode("utf-8") if isinstance(text, str) else text
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            # mkstemp makes 0600 files; outputs get the usual rights under the umask
            os.chmod(tmp, 0o666 & ~_umask())
            staged.append((tmp, path))
        for tmp, path in staged:
            os.replace(tmp, path)
        staged.clear()
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current
