"""Hostile input, class 1: what gkdsl may read, and what it may quote.

Imports reach only regular .gk files under the spec's folder or an
--import-path folder; targets must be regular files of bounded size; only
files parsed as specs (and the PNML target itself) are ever quoted. Each case
runs the real command under a time and memory cap and asserts that nothing
of a file the user did not give appears in the output.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hostile import BODY, assert_clean, assert_error, run_capped, spec

SECRET = "SECRET-7f3a9c-DO-NOT-PRINT"


@pytest.fixture
def secret_outside(tmp_path: Path) -> Path:
    """A file outside the project folder, holding a secret on a line that would be
    quoted if gkdsl parsed it (not valid .gk, so a syntax error on line 1)."""
    path = tmp_path / "outside" / "secret.gk"
    path.parent.mkdir()
    path.write_text(f"{SECRET} = 1\n", encoding="utf-8")
    return path


def _importer(folder: Path, name: str) -> Path:
    return spec(folder, "main.gk", [f'import "{name}"', *BODY])


# -- imports ----------------------------------------------------------------------
def test_absolute_import_outside_the_folder_is_refused(tmp_path: Path,
                                                       secret_outside: Path) -> None:
    main = _importer(tmp_path / "project", str(secret_outside))
    result = run_capped("check", main)
    assert_error(result, "GK001", "imports must stay inside the spec's folder", SECRET)
    assert "main.gk:1:1" in result.stderr  # the caret is under the import


def test_dotdot_import_out_of_the_folder_is_refused(tmp_path: Path,
                                                    secret_outside: Path) -> None:
    main = _importer(tmp_path / "project", "../outside/secret.gk")
    assert_error(run_capped("compile", main, "-o", tmp_path / "out"), "GK001",
                 "imports must stay inside", SECRET)
    assert not (tmp_path / "out").exists()


def test_outside_file_that_does_not_exist_reads_the_same(tmp_path: Path,
                                                         secret_outside: Path) -> None:
    """No oracle: a missing file outside the roots gets the same refusal as a present one."""
    present = run_capped("check", _importer(tmp_path / "a", "../outside/secret.gk"))
    absent = run_capped("check", _importer(tmp_path / "b", "../outside/absent.gk"))
    assert_error(absent, "GK001", "imports must stay inside")
    assert present.stderr.replace("secret", "absent").replace("/a/", "/b/") == \
        absent.stderr.replace("/a/", "/b/")


@pytest.mark.parametrize("name", ["/proc/self/environ", "/etc/shadow", "/etc/passwd",
                                  "/dev/zero", "../../../../../../proc/self/environ",
                                  "sub", "main"])
def test_import_of_anything_but_a_gk_file_is_refused(tmp_path: Path, name: str) -> None:
    (tmp_path / "sub").mkdir()
    main = _importer(tmp_path, name)
    result = run_capped("check", main)
    assert_error(result, "GK001", "imports name .gk files", SECRET, "root:x:0:0")


def test_symlink_to_proc_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GK_HOSTILE_SECRET", SECRET)
    (tmp_path / "env.gk").symlink_to("/proc/self/environ")
    result = run_capped("check", _importer(tmp_path, "env.gk"))
    assert_error(result, "GK001", "imports must stay inside", SECRET)


def test_symlinked_folder_out_of_the_root_is_refused(tmp_path: Path,
                                                     secret_outside: Path) -> None:
    project = tmp_path / "project"
    project.mkdir()
    (project / "lib").symlink_to(secret_outside.parent)
    result = run_capped("check", _importer(project, "lib/secret.gk"))
    assert_error(result, "GK001", "imports must stay inside", SECRET)


def test_symlink_inside_the_root_is_followed(tmp_path: Path) -> None:
    spec(tmp_path, "real/shared.gk", ["predicate B"])
    (tmp_path / "shared.gk").symlink_to(tmp_path / "real" / "shared.gk")
    main = spec(tmp_path, "main.gk", ['import "shared.gk"', "predicate A",
                                      "action Go { effects A, B rate 1 }", "task T { do Go }",
                                      "root T"])
    result = run_capped("check", main)
    assert result.returncode == 0, result.stderr
    assert_clean(result)


def test_fifo_import_does_not_block(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "pipe.gk")
    result = run_capped("check", _importer(tmp_path, "pipe.gk"), timeout=60)
    assert_error(result, "GK001", "not a regular file")


def test_huge_import_is_refused_without_reading_it(tmp_path: Path) -> None:
    with open(tmp_path / "huge.gk", "wb") as fh:
        fh.truncate(9 * 1024 * 1024)  # sparse: costs no disk
    result = run_capped("check", _importer(tmp_path, "huge.gk"), memory=512 * 1024 * 1024)
    assert_error(result, "GK001", "more than the")


def test_import_path_flag_adds_a_root(tmp_path: Path) -> None:
    spec(tmp_path, "lib/shared.gk", ["predicate B"])
    main = spec(tmp_path, "project/main.gk", [
        'import "shared.gk"', "predicate A", "action Go { effects A, B rate 1 }",
        "task T { do Go }", "root T"])
    without = run_capped("check", main)
    assert_error(without, "GK001", "no such file")
    found = run_capped("check", main, "--import-path", tmp_path / "lib")
    assert found.returncode == 0, found.stderr
    assert_clean(found)


def test_import_path_does_not_open_its_parent(tmp_path: Path, secret_outside: Path) -> None:
    (tmp_path / "lib").mkdir()
    main = _importer(tmp_path / "project", "../outside/secret.gk")
    result = run_capped("check", main, "--import-path", tmp_path / "lib")
    assert_error(result, "GK001", "imports must stay inside", SECRET)


# -- quoting: only files parsed as specs -------------------------------------------
_ISO = ('<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="pg">\n')


def _unbounded_pnml(folder: Path, origin_file: str) -> Path:
    """An unbounded net (t puts a token on p forever) whose place claims to come from
    line 1 of ``origin_file``: GK505 points at that span."""
    body = (f'<place id="p"><toolspecific tool="gkdsl" version="1"><origin file="{origin_file}" '
            'line="1" column="1" end_line="1" end_column="5">place p</origin></toolspecific>'
            '</place>\n<transition id="t"/>\n<arc id="a" source="t" target="p"/>\n')
    path = folder / "net.pnml"
    path.write_text(_ISO + body + "</page></net></pnml>\n", encoding="utf-8")
    return path


def test_pnml_origin_cannot_quote_another_file(tmp_path: Path, secret_outside: Path) -> None:
    net = _unbounded_pnml(tmp_path, str(secret_outside))
    result = run_capped("check", net)
    assert result.returncode == 2, result.stderr
    assert "error[GK505]" in result.stderr and f"{secret_outside}:1:1" in result.stderr
    assert_clean(result, SECRET)


def test_pnml_origin_cannot_quote_the_environment(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GK_HOSTILE_SECRET", SECRET)
    for command in ("check", "analyze"):
        result = run_capped(command, _unbounded_pnml(tmp_path, "/proc/self/environ"))
        assert result.returncode == 2, result.stderr
        assert_clean(result, SECRET, "GK_HOSTILE_SECRET")


def test_pnml_errors_still_quote_the_pnml_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.pnml"
    path.write_text(_ISO + '<place id="p"><initialMarking><text>-3</text></initialMarking>'
                    '</place>\n</page></net></pnml>\n', encoding="utf-8")
    result = run_capped("check", path)
    assert_error(result, "GK502", "")
    assert "   4 | <place" in result.stderr


# -- targets that are not regular files ---------------------------------------------
@pytest.mark.parametrize("command", ["check", "analyze", "simulate"])
@pytest.mark.parametrize("target", ["/dev/zero", "/dev/urandom", "/dev/null",
                                    "/proc/self/environ", "/proc/self/mem"])
def test_device_and_proc_targets_are_refused(command: str, target: str,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GK_HOSTILE_SECRET", SECRET)
    result = run_capped(command, target, timeout=60, memory=512 * 1024 * 1024)
    assert_error(result, "GK001", "not a regular file", SECRET)


def test_stdin_that_never_ends_does_not_block(tmp_path: Path) -> None:
    """/dev/stdin with a writer that never closes it (a CI job's open pipe)."""
    fifo = tmp_path / "stdin"
    os.mkfifo(fifo)
    keep = os.open(fifo, os.O_RDWR | os.O_NONBLOCK)  # a writer that stays
    try:
        for target in ("/dev/stdin", "/dev/fd/0"):
            result = run_capped("check", target, stdin=keep, timeout=60)
            assert_error(result, "GK001", "not a regular file")
    finally:
        os.close(keep)


@pytest.mark.parametrize("name", ["net.pnml", "spec.gk"])
def test_fifo_target_does_not_block(tmp_path: Path, name: str) -> None:
    os.mkfifo(tmp_path / name)
    keep = os.open(tmp_path / name, os.O_RDWR | os.O_NONBLOCK)
    try:
        for command in ("check", "compile") if name.endswith(".gk") else ("check",):
            result = run_capped(command, tmp_path / name, timeout=60)
            assert_error(result, "GK001", "not a regular file")
    finally:
        os.close(keep)


@pytest.mark.parametrize(("name", "size"), [("huge.pnml", 65 * 1024 * 1024),
                                            ("huge.gk", 9 * 1024 * 1024)])
def test_huge_target_is_refused_before_reading(tmp_path: Path, name: str, size: int) -> None:
    with open(tmp_path / name, "wb") as fh:
        fh.truncate(size)
    result = run_capped("check", tmp_path / name, memory=512 * 1024 * 1024)
    assert_error(result, "GK001", "more than the")


def test_directory_target_is_refused(tmp_path: Path) -> None:
    (tmp_path / "d.gk").mkdir()
    for target in (tmp_path, tmp_path / "d.gk"):
        assert_error(run_capped("check", target), "GK001", "is a directory")


def test_unreadable_fifo_via_symlink_does_not_block(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "net.pnml").symlink_to(tmp_path / "fifo")
    assert_error(run_capped("check", tmp_path / "net.pnml", timeout=60), "GK001",
                 "not a regular file")


def test_import_name_with_a_nul_byte_is_refused_under_the_import(tmp_path: Path) -> None:
    """A NUL inside the import's string (a spec may hold any byte) is no file name:
    os.stat would raise ValueError, an internal error before."""
    main = _importer(tmp_path, "a\x00b.gk")
    result = run_capped("check", main)
    assert_error(result, "GK001", "a file name has no NUL")
    assert "main.gk:1:1" in result.stderr and "a\\x00b.gk" in result.stderr
