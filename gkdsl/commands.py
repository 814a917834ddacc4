"""The analysis commands (check, analyze, simulate, sweep, learn), wired to the CLI."""

from __future__ import annotations

import argparse
from collections.abc import Callable

from gkdsl.diagnostics import SourceCache

HANDLERS: dict[str, Callable[[argparse.Namespace, SourceCache], int]] = {}


def add_analysis_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Registered as each analysis lands; see the issues for the plan."""
