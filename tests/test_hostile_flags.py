"""Hostile input, class 2: flags and outputs.

Every bad flag value is a GK error with a caret under the argument; no output
overwrites an input of the run; an unwritable folder is a GK001, not an
internal error; --format json errors are a JSON object on stdout; Ctrl-C during
start-up or during a write leaves no traceback and no temporary file.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from hostile import (
    BODY,
    assert_clean,
    assert_error,
    caret_under,
    run_capped,
    spec,
    strict_json,
)
from util import DATA

THREE_WAY = DATA / "hostile" / "three_way.gk"


@pytest.fixture
def three_way(tmp_path: Path) -> Path:
    return Path(shutil.copy(THREE_WAY, tmp_path / "three_way.gk"))


# -- seeds, roots, conditions, rewards ----------------------------------------------
@pytest.mark.parametrize("command", ["simulate", "sweep", "learn"])
@pytest.mark.parametrize("value", ["-1", "-9223372036854775809", "18446744073709551616",
                                   "1.5", "seven"])
def test_bad_seed_is_a_gk004_under_the_value(three_way: Path, command: str,
                                             value: str) -> None:
    extra = ["--choice", "How", "--runs", "0"] if command == "sweep" else []
    result = run_capped(command, three_way, "--seed", value, *extra)
    assert_error(result, "GK004", "--seed")
    assert caret_under(result.stderr, value), result.stderr


@pytest.mark.parametrize("command", ["compile", "check", "analyze", "simulate", "learn"])
@pytest.mark.parametrize("value", ["", " ", "../escape", "a/b", "T.", ".T", "A.B.x", "T..x",
                                   "1T", "A.1T", "T\x1b[2J"])
def test_root_that_is_not_a_task_name_is_refused(tmp_path: Path, three_way: Path,
                                                 command: str, value: str) -> None:
    result = run_capped(command, three_way, "--root", value, cwd=tmp_path)
    assert_error(result, "GK004", "is not a task name")
    assert not list(tmp_path.glob("*.pnml")), "nothing may be written"


@pytest.mark.parametrize("command", ["compile", "check"])
def test_robot_task_root_is_for_teams(tmp_path: Path, three_way: Path, command: str) -> None:
    """`--root T.x` passes the flag's type (a team's roots are Robot.Task) and is an
    unknown root of a one-robot spec, with nothing written."""
    result = run_capped(command, three_way, "--root", "T.x", cwd=tmp_path)
    assert_error(result, "GK104", "T.x")
    assert not list(tmp_path.glob("*.pnml")), "nothing may be written"


def test_empty_root_gets_a_caret_where_it_stands(three_way: Path) -> None:
    result = run_capped("compile", three_way, "--root", "", "-o", "out")
    assert_error(result, "GK004", "'' is not a task name")
    line, carets = result.stderr.splitlines()[1:3]
    assert line[carets.index("^") - 1:carets.index("^") + 4] == "  -o "  # after --root


@pytest.mark.parametrize("flag", ["--never", "--always", "--reachable", "--terminal"])
@pytest.mark.parametrize("value", ["", " ", ",", "not", "Saved,,Goal"])
def test_empty_or_broken_condition_flag_has_a_position(three_way: Path, flag: str,
                                                       value: str) -> None:
    result = run_capped("check", three_way, flag, value)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("<command line>:1:"), result.stderr
    assert_clean(result)


@pytest.mark.parametrize("value", ["", "x when Saved", "0 when Saved", "nan when Saved",
                                   "1e999 when Saved", "5 when Nope", "5 Saved"])
def test_bad_reward_flag_has_a_position(three_way: Path, value: str) -> None:
    result = run_capped("learn", three_way, "--reward", value, "--episodes", "10")
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("<command line>:1:"), result.stderr
    assert_clean(result)


# -- sweep weights ------------------------------------------------------------------
@pytest.mark.parametrize("weights", ["0:1:1e-9", "0:1:1e-300", "0:1:0", "0:1:-0.1",
                                     "0:1:nan", "0:1:inf", "nan:1:0.1", "1:0:0.1",
                                     ",".join(["0.5"] * 1001), "0.1,1e308", "inf", ""])
def test_sweep_range_is_capped_and_checked(three_way: Path, weights: str) -> None:
    result = run_capped("sweep", three_way, "--choice", "How", "--weights", weights,
                        "--runs", "0", timeout=60)
    assert_error(result, "GK004", "--weights")


@pytest.mark.parametrize(("fixes", "message"), [
    (["Risky=0.7", "Idle=0.6"], "sum to 1.3, more than 1"),
    (["Risky=1", "Idle=1"], "more than 1"),
    (["Safe=0.5"], "the option being swept"),
])
def test_fix_weights_past_one_are_refused(three_way: Path, fixes: list[str],
                                          message: str) -> None:
    flags = [a for f in fixes for a in ("--fix", f)]
    result = run_capped("sweep", three_way, "--choice", "How", "--runs", "0", *flags)
    assert_error(result, "GK004", message)
    assert "How.Safe" not in result.stdout, "no row may be printed"


def test_fix_leaving_every_option_at_zero_is_refused(three_way: Path) -> None:
    result = run_capped("sweep", three_way, "--choice", "How", "--weights", "0,0.5",
                        "--fix", "Risky=0", "--fix", "Idle=0", "--runs", "0")
    assert_error(result, "GK004", "every option of How has weight 0")
    assert "0.5" not in result.stdout  # checked before the first point is analysed


# -- outputs ------------------------------------------------------------------------
def test_junit_onto_the_input_is_refused(three_way: Path) -> None:
    before = three_way.read_bytes()
    result = run_capped("check", three_way, "--junit", three_way)
    assert_error(result, "GK001", "it is an input of this run")
    assert caret_under(result.stderr, str(three_way))
    assert three_way.read_bytes() == before


def test_junit_onto_an_imported_file_is_refused(tmp_path: Path) -> None:
    shared = spec(tmp_path, "shared.gk", ["predicate B"])
    main = spec(tmp_path, "main.gk", ['import "shared.gk"', "predicate A",
                                      "action Go { effects A, B rate 1 }", "task T { do Go }",
                                      "root T"])
    result = run_capped("check", main, "--junit", "./shared.gk", cwd=tmp_path)
    assert_error(result, "GK001", "it is an input of this run")
    assert shared.read_text(encoding="utf-8") == "predicate B\n"


def test_junit_onto_a_pnml_target_is_refused(tmp_path: Path) -> None:
    source = DATA / "pipe" / "minimal.xml"
    target = Path(shutil.copy(source, tmp_path / "net.xml"))
    link = tmp_path / "link.xml"
    link.symlink_to(target)
    result = run_capped("check", target, "--junit", link)
    assert_error(result, "GK001", "it is an input of this run")
    assert target.read_bytes() == source.read_bytes()


def test_learn_output_onto_the_spec_is_refused(three_way: Path) -> None:
    before = three_way.read_bytes()
    result = run_capped("learn", three_way, "-o", three_way, "--episodes", "10",
                        "--repeats", "1")
    assert_error(result, "GK001", "it is an input of this run")
    assert three_way.read_bytes() == before


def test_sweep_output_onto_the_spec_is_refused(three_way: Path) -> None:
    before = three_way.read_bytes()
    for flag in ("-o",):
        result = run_capped("sweep", three_way, "--choice", "How", "--runs", "0",
                            "--weights", "0.5", flag, three_way)
        assert_error(result, "GK001", "it is an input of this run")
        assert three_way.read_bytes() == before


def _locked_folders(tmp_path: Path) -> list[Path]:
    """Folders this test's gkdsl cannot write: one made read-only (unless the tests run
    as root, whom modes do not stop), and /sys/kernel, which refuses even root."""
    folders = []
    if os.geteuid() != 0:
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o555)
        folders.append(locked)
    if Path("/sys/kernel").is_dir():
        folders.append(Path("/sys/kernel"))
    return folders


@pytest.mark.parametrize("command", ["compile", "check", "sweep", "learn"])
def test_unwritable_output_folder_is_a_gk001(tmp_path: Path, three_way: Path,
                                             command: str) -> None:
    folders = _locked_folders(tmp_path)
    if not folders:
        pytest.skip("no folder here refuses writes")
    for folder in folders:
        out = folder / "gkdsl-out.file"
        flags = {"compile": ["-o", str(folder)], "check": ["--junit", str(out)],
                 "sweep": ["--choice", "How", "--runs", "0", "--weights", "0.5", "-o",
                           str(out)],
                 "learn": ["--episodes", "10", "--repeats", "1", "--runs", "0", "-o",
                           str(out)]}
        result = run_capped(command, three_way, *flags[command], cwd=tmp_path)
        assert_error(result, "GK001", "cannot write")
        assert "Permission denied" in result.stderr
        assert caret_under(result.stderr, flags[command][-1]), result.stderr
        assert not any(p.name.startswith(("gkdsl-out", ".gkdsl-out", "three_way"))
                       for p in folder.iterdir())


def test_output_folder_that_is_a_file(three_way: Path, tmp_path: Path) -> None:
    (tmp_path / "plain").write_text("x", encoding="utf-8")
    result = run_capped("compile", three_way, "-o", tmp_path / "plain" / "sub")
    assert_error(result, "GK001", "cannot write")


# -- --format json errors -----------------------------------------------------------
@pytest.mark.parametrize(("args", "code"), [
    (["check", "{spec}", "--format", "json", "--max-states", "-1"], "GK004"),
    (["check", "missing.gk", "--format=json"], "GK001"),
    (["check", "{bad}", "--format", "json"], "GK002"),
    (["analyze", "{spec}", "--format", "json", "--measure", "P(nope"], "GK006"),
    (["simulate", "{spec}", "--format", "json", "--seed", "-3"], "GK004"),
    (["learn", "{spec}", "--format", "json", "--reward", ""], "GK004"),
    (["check", "{spec}", "--format", "json", "--bogus"], "GK004"),
])
def test_json_errors_are_an_object_on_stdout(tmp_path: Path, three_way: Path,
                                             args: list[str], code: str) -> None:
    bad = spec(tmp_path, "bad.gk", ["predicate A", "task T {"])
    argv = [a.format(spec=three_way, bad=bad) for a in args]
    result = run_capped(*argv, cwd=tmp_path)
    assert result.returncode == 2
    document = strict_json(result.stdout)
    assert isinstance(document, dict)
    assert document["code"] == code and document["ok"] is False
    assert {"message", "file", "line", "column"} <= document.keys()
    assert isinstance(document["line"], int) and isinstance(document["column"], int)
    assert_clean(result)


def test_json_error_for_one_of_several_check_targets(tmp_path: Path, three_way: Path) -> None:
    result = run_capped("check", three_way, tmp_path / "missing.gk", "--format", "json")
    assert result.returncode == 2
    documents = strict_json(result.stdout)
    assert isinstance(documents, list) and len(documents) == 2
    assert documents[1]["code"] == "GK001" and documents[1]["target"].endswith("missing.gk")


# -- Ctrl-C -------------------------------------------------------------------------
_INTERRUPT_AT_IMPORT = """
import sys
class _Stop:
    def find_spec(self, name, path=None, target=None):
        if name == {module!r}:
            raise KeyboardInterrupt
        return None
sys.meta_path.insert(0, _Stop())
"""

_INTERRUPT_IN = """
import os, signal, {module}
_real = {module}.{function}
def _interrupted(*args, **kwargs):
    os.kill(os.getpid(), signal.SIGINT)  # a real Ctrl-C, delivered in the middle
    return _real(*args, **kwargs)
{module}.{function} = _interrupted
"""


@pytest.mark.parametrize("module", ["gkdsl.cli.main", "gkdsl.cli.check", "gkdsl.analysis.graph",
                                    "gkdsl.cli.output", "gkdsl.compile.pipeline", "numpy"])
def test_ctrl_c_during_start_up(three_way: Path, module: str) -> None:
    result = run_capped("check", three_way,
                        prelude=_INTERRUPT_AT_IMPORT.format(module=module))
    assert result.returncode == 130, result.stderr
    assert "gkdsl: interrupted" in result.stderr
    assert_clean(result)


@pytest.mark.parametrize(("module", "function"), [
    ("tempfile", "mkstemp"), ("os", "fdopen"), ("os", "chmod"), ("os", "replace")])
def test_ctrl_c_during_a_write_leaves_no_temporary_file(tmp_path: Path, three_way: Path,
                                                        module: str, function: str) -> None:
    out = tmp_path / "out"
    result = run_capped("compile", three_way, "-o", out, "--layers",
                        prelude=_INTERRUPT_IN.format(module=module, function=function))
    assert result.returncode == 130, result.stderr
    assert_clean(result)
    leftovers = [p.name for p in out.iterdir() if p.name.startswith(".")] if out.exists() \
        else []
    assert leftovers == []
    written = sorted(p.name for p in out.iterdir()) if out.exists() else []
    # all files or none, and each one whole
    assert written in ([], sorted(f"three_way{s}" for s in _ALL_SUFFIXES)), written
    for name in written:
        assert (out / name).read_text(encoding="utf-8").rstrip().endswith(">")


_ALL_SUFFIXES = (".pnml", ".pipe.xml", ".environment.pnml", ".environment.pipe.xml",
                 ".executor.pnml", ".executor.pipe.xml", ".coordinator.pnml",
                 ".coordinator.pipe.xml")


def test_ctrl_c_outside_writes_is_one_line(three_way: Path) -> None:
    prelude = _INTERRUPT_IN.format(module="os", function="getcwd")
    result = run_capped("check", three_way, prelude=prelude)
    assert result.returncode in (0, 130)
    assert_clean(result)


def test_spec_with_only_a_body_still_works(tmp_path: Path) -> None:
    """The refusals above do not refuse an ordinary run."""
    result = run_capped("check", spec(tmp_path, "ok.gk", BODY), "--format", "json")
    assert result.returncode == 0, result.stderr
    assert isinstance(strict_json(result.stdout), dict)
