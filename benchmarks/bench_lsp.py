"""Benchmark of the language server on specs/goalkeeper.gk, over stdio as an editor sees it.

Run by hand: ``python benchmarks/bench_lsp.py [--repeat 5] [--answers 20]``.

For each of ``--repeat`` fresh servers it times: start-up (process start to the
answer to ``initialize``), the first diagnostics after opening the spec (the first
analysis: parse of both files and resolve), then ``--answers`` hovers and
completions at fixed places, each from request to answer (the first of each
apart), and an edit's
re-check (didChange to the new diagnostics, which includes the server's 150 ms
debounce). It prints each phase's median and worst over every run.
Target: hover and completion answered within 50 ms after start-up.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))  # the tests' JSON-RPC client

from lsp_client import LspClient  # noqa: E402

SPEC = ROOT / "specs" / "goalkeeper.gk"
HOVERS = ("CatchBall until", "GKHasBall or", "LeaveGoal\n", "save_off_line }")
COMPLETIONS = ("do StopGK", "when GKSeeBall: do", "rate catch_rate")
OFFSETS = {"do StopGK": 3, "when GKSeeBall: do": 5, "rate catch_rate": 5}


def position(text: str, needle: str, offset: int) -> dict[str, int]:
    index = text.index(needle) + offset
    return {"line": text.count("\n", 0, index),
            "character": index - text.rfind("\n", 0, index) - 1}


def one_run(answers: int) -> dict[str, list[float]]:
    text = SPEC.read_text(encoding="utf-8")
    times: dict[str, list[float]] = {"start-up": [], "first diagnostics": [],
                                     "first hover": [], "hover": [], "first completion": [],
                                     "completion": [], "re-check after an edit": []}
    started = time.perf_counter()
    client = LspClient(ROOT, {"PYTHONPATH": str(ROOT)})
    try:
        client.initialize(ROOT)
        times["start-up"].append(time.perf_counter() - started)
        t = time.perf_counter()
        uri = client.open(SPEC, text)
        client.diagnostics(uri)
        times["first diagnostics"].append(time.perf_counter() - t)
        for i in range(answers):
            needle = HOVERS[i % len(HOVERS)]
            t = time.perf_counter()
            client.request("textDocument/hover", {"textDocument": {"uri": uri},
                                                  "position": position(text, needle, 1)})
            times["first hover" if i == 0 else "hover"].append(time.perf_counter() - t)
            needle = COMPLETIONS[i % len(COMPLETIONS)]
            t = time.perf_counter()
            client.request("textDocument/completion", {
                "textDocument": {"uri": uri}, "position": position(text, needle,
                                                                   OFFSETS[needle])})
            times["first completion" if i == 0 else "completion"].append(
                time.perf_counter() - t)
        for version in range(2, 5):
            t = time.perf_counter()
            client.change(uri, text + "\n" * version, version)
            client.diagnostics(uri)
            times["re-check after an edit"].append(time.perf_counter() - t)
    finally:
        client.close()
    return times


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="fresh servers")
    ap.add_argument("--answers", type=int, default=20, help="hovers and completions per server")
    args = ap.parse_args()
    total: dict[str, list[float]] = {}
    for _ in range(args.repeat):
        for phase, values in one_run(args.answers).items():
            total.setdefault(phase, []).extend(values)
    print(f"{'phase':<24} {'n':>4} {'median ms':>10} {'worst ms':>9}")
    for phase, values in total.items():
        print(f"{phase:<24} {len(values):>4} {1000 * statistics.median(values):>10.1f} "
              f"{1000 * max(values):>9.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
