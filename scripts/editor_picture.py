"""Draw docs/editor.png: part of specs/goalkeeper.gk coloured by the TextMate grammar
(editors/textmate/gk.tmLanguage.json), with a mistake in it and the diagnostic the real
language server publishes for it, and the server's hover on a name beside.

    python scripts/editor_picture.py [--out docs/editor.png] [--html page.html]

Needs the lsp extra and a headless chromium (`chromium`, or CHROMIUM=path) for the
PNG; with --html only the page is written.
"""

from __future__ import annotations

import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # the tests' small JSON-RPC client

from lsp_client import LspClient  # noqa: E402

GRAMMAR = ROOT / "editors" / "textmate" / "gk.tmLanguage.json"
FIRST, LAST = 83, 102  # the lines shown (from 1): Fig. 5's LeaveGoal
MISTAKE = ("do CatchBall until GKHasBall or", "do CatchBal until GKHasBall or")
COLOURS = {  # by scope prefix, a light theme
    "comment": "#6a737d; font-style: italic", "string": "#032f62",
    "keyword.other.declaration": "#d73a49; font-weight: bold", "keyword.control": "#d73a49",
    "keyword.operator": "#6f42c1", "entity.name.function": "#6f42c1; font-weight: bold",
    "entity.name.label": "#e36209", "entity.name.type": "#005cc5",
    "variable.other.constant": "#005cc5", "constant": "#005cc5",
    "support.constant": "#22863a; font-weight: bold", "punctuation": "#586069",
    "variable": "#24292e",
}

Rule = tuple[re.Pattern[str], str | None, dict[str, str]]


def rules(grammar: dict[str, Any]) -> list[Rule]:
    """The grammar's match rules in order, includes expanded."""
    out: list[Rule] = []

    def add(pattern: dict[str, Any]) -> None:
        if "include" in pattern:
            add(grammar["repository"][pattern["include"].lstrip("#")])
        elif "patterns" in pattern:
            for p in pattern["patterns"]:
                add(p)
        else:
            captures = {k: v["name"] for k, v in pattern.get("captures", {}).items()}
            out.append((re.compile(pattern["match"]), pattern.get("name"), captures))

    for p in grammar["patterns"]:
        add(p)
    return out


def colour(scope: str) -> str:
    best = max((k for k in COLOURS if scope.startswith(k)), key=len, default=None)
    return COLOURS[best] if best else "#24292e"


def highlight(line: str, grammar_rules: list[Rule]) -> list[tuple[int, int, str]]:
    """(start, end, scope) pieces: at each point the earliest match wins, then the first rule."""
    pieces: list[tuple[int, int, str]] = []
    pos = 0
    while pos < len(line):
        found = [(m.start(), i, m) for i, (rx, _, _) in enumerate(grammar_rules)
                 if (m := rx.search(line, pos)) is not None and m.end() > m.start()]
        if not found:
            break
        _, i, m = min(found, key=lambda f: (f[0], f[1]))
        _, name, captures = grammar_rules[i]
        if captures:
            for group, scope in captures.items():
                if m.group(int(group)) is not None:
                    pieces.append((m.start(int(group)), m.end(int(group)), scope))
        elif name:
            pieces.append((m.start(), m.end(), name))
        pos = m.end()
    return pieces


def ask_server(work: Path, text: str) -> tuple[dict[str, Any], str]:
    """The diagnostic for the mistake, and the hover on the action run beside it."""
    client = LspClient(work, {"PYTHONPATH": str(ROOT)})
    try:
        client.initialize(work)
        uri = client.open(work / "goalkeeper.gk", text)
        (diagnostic,) = client.diagnostics(uri, lambda ds: bool(ds))
        index = text.index("do KickBall until") + 4
        line = text.count("\n", 0, index)
        character = index - text.rfind("\n", 0, index) - 1
        answer = client.request("textDocument/hover", {
            "textDocument": {"uri": uri}, "position": {"line": line, "character": character}})
        return diagnostic, answer["contents"]["value"]
    finally:
        client.close()


def _markdown(text: str) -> str:
    """The little of markdown the hover uses: **bold**, `code`, _italic_, - items."""
    out = []
    for line in text.split("\n"):
        esc = html.escape(line)
        esc = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", esc)
        esc = re.sub(r"`(.+?)`", r"<code>\1</code>", esc)
        esc = re.sub(r"^_(.+)_$", r"<i>\1</i>", esc)
        out.append(("&bull; " + esc[2:]) if esc.startswith("- ") else esc)
    return "<br>".join(x for x in out if x)


def page(text: str, diagnostic: dict[str, Any], hover: str) -> str:
    grammar_rules = rules(json.loads(GRAMMAR.read_text(encoding="utf-8")))
    lines = text.split("\n")
    start, end = diagnostic["range"]["start"], diagnostic["range"]["end"]
    rows = []
    for number in range(FIRST, LAST + 1):
        line = lines[number - 1]
        marks = [(s, e, f'style="color:{colour(scope)}"')
                 for s, e, scope in highlight(line, grammar_rules)]
        if number - 1 == start["line"]:
            marks.append((start["character"], end["character"], 'class="squiggle"'))
        rows.append(f'<div class="row"><span class="gutter">{number}</span>'
                    f"{_spans(line, marks)}</div>")
        if number - 1 == start["line"]:
            rows.append(
                f'<div class="problem" style="margin-left:{start["character"] + 6}ch">'
                f'<b>{html.escape(diagnostic["code"])}</b> {html.escape(diagnostic["message"])}'
                f' <span class="link">gkdsl explain {html.escape(diagnostic["code"])}</span>'
                "</div>")
    return f"""<!doctype html><html><head><meta charset="utf-8"><style>
body {{ margin: 0; background: #fff; font: 15px/1.45 "DejaVu Sans Mono", monospace; }}
.editor {{ display: flex; gap: 24px; padding: 18px; }}
.code {{ white-space: pre; border: 1px solid #d0d7de; border-radius: 6px; padding: 10px 16px;
        background: #fdfdfd; }}
.gutter {{ display: inline-block; width: 4ch; color: #8c959f; margin-right: 2ch;
          text-align: right; }}
.squiggle {{ text-decoration: underline wavy #d1242f; text-underline-offset: 3px; }}
.problem {{ white-space: normal; display: inline-block; max-width: 80ch; margin: 2px 0 6px;
           padding: 4px 10px; background: #fff5f5; border-left: 3px solid #d1242f;
           font-size: 13px; }}
.link {{ color: #0969da; text-decoration: underline; margin-left: 1ch; white-space: nowrap; }}
.hover {{ align-self: flex-start; margin-top: 120px; max-width: 46ch; padding: 10px 14px;
         border: 1px solid #d0d7de; border-radius: 6px; background: #f6f8fa;
         font-size: 13px; box-shadow: 0 3px 10px rgba(0,0,0,.12); }}
.caption {{ color: #57606a; font: 13px sans-serif; padding: 0 18px 14px; }}
</style></head><body><div class="editor"><div class="code">{"".join(rows)}</div>
<div class="hover">{_markdown(hover)}</div></div>
<div class="caption">specs/goalkeeper.gk with a typo: the diagnostic and the hover on
KickBall are the answers of <code>gkdsl lsp</code>; colours from
editors/textmate/gk.tmLanguage.json.</div></body></html>"""


def _spans(line: str, marks: list[tuple[int, int, str]]) -> str:
    """The line with each mark's attributes on its characters (marks may overlap)."""
    out = []
    for i, ch in enumerate(line):
        attrs = [a for s, e, a in marks if s <= i < e]
        style = next((a for a in attrs if a.startswith("style")), "")
        cls = next((a for a in attrs if a.startswith("class")), "")
        out.append(f"<span {style} {cls}>{html.escape(ch)}</span>" if attrs
                   else html.escape(ch))
    return "".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "editor.png")
    ap.add_argument("--html", type=Path, help="write the page here and stop")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in ("goalkeeper.gk", "field.gk"):
            shutil.copy(ROOT / "specs" / name, work / name)
        text = (work / "goalkeeper.gk").read_text(encoding="utf-8").replace(*MISTAKE, 1)
        diagnostic, hover = ask_server(work, text)
        document = page(text, diagnostic, hover)
        if args.html:
            args.html.write_text(document, encoding="utf-8")
            return 0
        page_file = work / "editor.html"
        page_file.write_text(document, encoding="utf-8")
        chromium = os.environ.get("CHROMIUM") or shutil.which("chromium") or "chromium"
        subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                        "--hide-scrollbars", "--window-size=1220,600",
                        f"--screenshot={args.out.resolve()}", page_file.as_uri()],
                       check=True, capture_output=True, timeout=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
