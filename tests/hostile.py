"""Running gkdsl as CI runs it on an untrusted pull request: the real command in a
subprocess, under a time and a memory cap, with checks of what must never appear.

Imported by the tests/test_hostile_*.py files (tests/ is on sys.path).
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from util import ROOT

# A small spec's check needs a few hundred MB of address space (numpy, scipy);
# a run that reads a hostile file whole or explores forever would pass this.
MEMORY_CAP = 1024 * 1024 * 1024
TIME_CAP = 120  # seconds: a cap against hangs, not a measurement


def _limits(memory: int, user: int | None) -> Callable[[], None]:
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        if user is not None:
            os.setgid(user)
            os.setuid(user)
    return apply


def run_capped(*args: str | Path, cwd: Path = ROOT, timeout: float = TIME_CAP,
               memory: int = MEMORY_CAP, stdin: int | None = subprocess.DEVNULL,
               user: int | None = None, prelude: str | None = None
               ) -> subprocess.CompletedProcess[str]:
    """``python -m gkdsl ARGS`` with a wall-clock and an address-space cap.

    ``user`` runs it as that uid (for permission cases when the tests run as
    root); ``prelude`` is Python run before gkdsl's entry point in the same
    process (to deliver Ctrl-C at a chosen moment)."""
    env = {**os.environ, "PYTHONHASHSEED": "random", "OPENBLAS_NUM_THREADS": "1",
           "PYTHONPATH": str(ROOT)}
    env.pop("GKDSL_DEBUG", None)
    command = [sys.executable, "-m", "gkdsl", *map(str, args)]
    if prelude is not None:
        command = [sys.executable, "-c", prelude + "\nimport runpy\n"
                   "runpy.run_module('gkdsl', run_name='__main__', alter_sys=True)",
                   *map(str, args)]
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True, env=env,
                          timeout=timeout, stdin=stdin, preexec_fn=_limits(memory, user),
                          errors="backslashreplace")


def assert_clean(result: subprocess.CompletedProcess[str], *forbidden: str) -> None:
    """No traceback, no internal error, no raw control byte, none of ``forbidden``."""
    out = result.stdout + result.stderr
    assert "Traceback" not in out, out
    assert "internal error" not in out, out
    assert "MemoryError" not in out, out
    controls = [c for c in out if (ord(c) < 32 and c not in "\n\t") or 0x7f <= ord(c) < 0xa0]
    assert not controls, f"raw control characters {controls!r} in:\n{out}"
    for text in forbidden:
        assert text not in out, f"{text!r} leaked into:\n{out}"


def assert_error(result: subprocess.CompletedProcess[str], code: str, message: str,
                 *forbidden: str) -> None:
    """Exit 2 with ``error[code]`` whose message contains ``message``, and clean."""
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert f"error[{code}]" in result.stderr, result.stderr
    assert message in result.stderr, result.stderr
    assert_clean(result, *forbidden)


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not JSON")


def strict_json(text: str) -> object:
    """JSON as a strict reader sees it: NaN and Infinity are errors."""
    return json.loads(text, parse_constant=_no_constant)


def caret_under(stderr: str, text: str) -> bool:
    """Whether the quoted command line has carets exactly under ``text``."""
    lines = stderr.splitlines()
    for quoted, carets in zip(lines, lines[1:], strict=False):
        if " | gkdsl " in quoted and "^" in carets:
            start = carets.index("^")
            width = len(carets.strip())
            if quoted[start:start + width] == text:
                return True
    return False


def spec(folder: Path, name: str, lines: Sequence[str]) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


# A minimal valid spec body: one predicate, one action, one task, its root.
BODY = ("predicate A", "action Go { effects A rate 1 }", "task T { do Go }", "root T")
