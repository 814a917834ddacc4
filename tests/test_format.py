"""gkdsl fmt: the canonical layout, comments kept, idempotent, and meaning-preserving.

The properties run over the shipped specs with their layout scrambled (every gap
between tokens replaced by other whitespace) and over the fuzzer's valid specs
(tests/test_fuzz.py's strategy) with comments inserted between tokens. "Same
meaning" is the compiled net: the PIPE XML must be byte-identical, and the ISO PNML
too once the source positions of its <origin> elements are set aside (they name
lines and columns, which a new layout moves).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_fuzz import FUZZ, Draw, valid_specs
from util import ROOT, run_gkdsl

from gkdsl.compile.emit import Format, render
from gkdsl.compile.pipeline import compile_spec
from gkdsl.language.format import comments, format_text
from gkdsl.source.diagnostics import GkError

SPECS = sorted((ROOT / "specs").glob("*.gk"))
_POSITION = re.compile(r' file="[^"]*" line="\d+" column="\d+" end_line="\d+" end_column="\d+"')
_PIECES = re.compile(r"(?:#|//)[^\n]*|\s+|[^\s#/]+|/")


def nets(path: Path) -> tuple[str, str]:
    """The compiled spec as PIPE XML and as ISO PNML without source positions."""
    unit = compile_spec(path)
    assert unit.net is not None
    return render(unit.net, Format.PIPE), _POSITION.sub("", render(unit.net, Format.PNML))


def assert_formats_well(path: Path) -> None:
    """Idempotent, every comment kept in order, the same nets."""
    text = path.read_text(encoding="utf-8")
    formatted = format_text(text, str(path))
    assert format_text(formatted, str(path)) == formatted
    assert comments(formatted) == comments(text)
    before = nets(path)
    path.write_text(formatted, encoding="utf-8")
    assert nets(path) == before


# -- the shipped specs ------------------------------------------------------------
@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.name)
def test_shipped_specs_are_in_the_canonical_layout(spec: Path) -> None:
    text = spec.read_text(encoding="utf-8")
    assert format_text(text, str(spec)) == text


def test_fmt_check_passes_on_the_shipped_specs() -> None:
    result = run_gkdsl("fmt", "--check", *SPECS)
    assert (result.returncode, result.stdout, result.stderr) == (0, "", "")


_GAPS = [" ", "  ", "\n", "\n\n", "\n\t  ", " \n   \n"]


@st.composite
def scrambled(draw: Draw, text: str) -> str:
    """``text`` with every run of whitespace replaced (a comment still ends its line)."""
    out: list[str] = []
    for piece in _PIECES.findall(text):
        if piece.isspace():
            gap = draw(st.sampled_from(_GAPS))
            after_comment = bool(out) and out[-1].lstrip().startswith(("#", "//"))
            out.append(gap if "\n" in gap or not after_comment else gap + "\n")
        else:
            out.append(piece)
    return "".join(out)


@settings(FUZZ, max_examples=max(FUZZ.max_examples // 10, 5))
@given(data=st.data())
def test_scrambled_shipped_specs_format_back_to_the_same_nets(
        data: st.DataObject, tmp_path_factory: pytest.TempPathFactory) -> None:
    work = tmp_path_factory.mktemp("scrambled")
    for spec in SPECS:
        (work / spec.name).write_text(data.draw(scrambled(spec.read_text(encoding="utf-8"))),
                                      encoding="utf-8")
    for spec in SPECS:
        # field.gk and field_world.gk have no task to build; they are built as imports
        if spec.name not in ("field.gk", "field_world.gk"):
            assert_formats_well(work / spec.name)
    field = (work / "field.gk").read_text(encoding="utf-8")
    formatted = format_text(field)
    assert format_text(formatted) == formatted and comments(formatted) == comments(field)


def test_scrambled_specs_format_to_the_shipped_layout(tmp_path: Path) -> None:
    """Spaces between tokens changed, lines kept: the canonical layout is the shipped one."""
    for spec in SPECS:
        text = spec.read_text(encoding="utf-8")
        pieces = _PIECES.findall(text)
        squeezed = "".join(("\t " + p.lstrip(" ")) if p.isspace() and "\n" not in p else p
                           for p in pieces)
        assert squeezed != text
        assert format_text(squeezed) == text


# -- the fuzzer's specs, with comments ---------------------------------------------
@st.composite
def commented_specs(draw: Draw) -> str:
    text = draw(valid_specs()).text
    out: list[str] = []
    n = 0
    for piece in _PIECES.findall(text):
        out.append(piece)
        if piece.isspace() and draw(st.integers(0, 5)) == 0:
            n += 1
            out.append(draw(st.sampled_from([f"# c{n}\n", f"\n// note {n}\n", f"  #{n}\n  "])))
    return "".join(out)


@FUZZ
@given(text=commented_specs())
def test_fuzzed_specs_with_comments_format_idempotently_to_the_same_nets(
        text: str, tmp_path_factory: pytest.TempPathFactory) -> None:
    path = tmp_path_factory.mktemp("fmt") / "spec.gk"
    path.write_text(text, encoding="utf-8")
    assert_formats_well(path)


# -- the layout, by example ---------------------------------------------------------
def test_layout_by_example() -> None:
    text = ("predicate A = true, B  # two\nconst k = 2 # a rate\n"
            "action Go { effects B rate { B: 1, not A: k, } }\n"
            "task T { choose C { X weight 1: do Go  Y weight k: { do Go until B or A\n"
            "# last\n} } }\n  root T")
    assert format_text(text) == (
        "predicate A = true, B  # two\n"
        "const k = 2            # a rate\n"
        "action Go {\n"
        "    effects B\n"
        "    rate { B: 1,\n"
        "           not A: k }\n"
        "}\n"
        "task T {\n"
        "    choose C {\n"
        "        X weight 1: do Go\n"
        "        Y weight k: {\n"
        "            do Go until B or A\n"
        "            # last\n"
        "        }\n"
        "    }\n"
        "}\n"
        "root T\n")


def test_a_comment_inside_a_line_breaks_it_and_stays_after_its_token() -> None:
    text = "predicate A, # first\n B\nexclusive G { A, # one\n B, }\n"
    formatted = format_text(text)
    assert formatted == ("predicate A,  # first\n"
                         "    B\n"
                         "exclusive G { A,  # one\n"
                         "    B }\n")
    assert format_text(formatted) == formatted


def test_bad_input_is_a_positioned_syntax_error() -> None:
    with pytest.raises(GkError) as exc:
        format_text("task T {\n    do\n}\n", "t.gk")
    (d,) = exc.value.diagnostics
    assert d.code == "GK002" and d.span is not None and (d.span.file, d.span.line) == ("t.gk", 3)


# -- the command --------------------------------------------------------------------
def test_fmt_rewrites_and_check_names_what_would_change(tmp_path: Path) -> None:
    messy, tidy = tmp_path / "messy.gk", tmp_path / "tidy.gk"
    messy.write_text("predicate A\naction Go { effects A rate 1 }\n", encoding="utf-8")
    tidy.write_text("predicate A\n", encoding="utf-8")
    check = run_gkdsl("fmt", "--check", messy, tidy)
    assert (check.returncode, check.stdout) == (1, f"would reformat {messy}\n")
    assert "{ effects" in messy.read_text(encoding="utf-8")
    done = run_gkdsl("fmt", messy, tidy)
    assert (done.returncode, done.stdout) == (0, f"reformatted {messy}\n")
    assert messy.read_text(encoding="utf-8") == (
        "predicate A\naction Go {\n    effects A\n    rate 1\n}\n")
    assert run_gkdsl("fmt", "--check", messy, tidy).returncode == 0


def test_fmt_writes_nothing_when_a_file_does_not_parse(tmp_path: Path) -> None:
    good, bad = tmp_path / "good.gk", tmp_path / "bad.gk"
    good.write_text("predicate   A\n", encoding="utf-8")
    bad.write_text("predicate A\naction Go { effects A rate }\n", encoding="utf-8")
    result = run_gkdsl("fmt", good, bad)
    assert result.returncode == 2
    assert result.stderr.startswith(f"{bad}:2:28: error[GK002]: unexpected '}}'")
    assert "^" in result.stderr and "Traceback" not in result.stderr
    assert good.read_text(encoding="utf-8") == "predicate   A\n"
    missing = run_gkdsl("fmt", tmp_path / "none.gk")
    assert missing.returncode == 2 and "error[GK001]" in missing.stderr


def test_the_shipped_specs_survive_a_copy_and_format(tmp_path: Path) -> None:
    for spec in SPECS:
        shutil.copy(spec, tmp_path / spec.name)
    assert_formats_well(tmp_path / "goalkeeper.gk")
