"""Tests of where solve's --time-limit counts from: explicit state carried from main(argv), no module global."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest

import mocct_smt.cli as cli

SOLO = Path(__file__).resolve().parents[1] / "domains" / "tiny" / "one-solo.yaml"


def test_main_with_argv_counts_the_limit_from_the_solve(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a caller of main(argv) (a test, a notebook) gives solve no process start (the limit counts from
    the call), and main() without argv the process's own start (the parser's default of solve says which)."""
    given: list[float | None] = []
    monkeypatch.setattr(cli, "_lived", lambda started: given.append(started) or 0.0)
    assert cli.main(["solve", str(SOLO), "--engine", "astar", "--time-limit", "10", "--quiet"]) == 0
    assert given == [None]
    monkeypatch.setattr(cli, "_process_start", lambda: 1234.5)
    monkeypatch.setattr("sys.argv", ["mocct-smt", "solve", str(SOLO), "--engine", "astar", "--time-limit", "10", "-q"])
    assert cli.main() == 0
    assert given == [None, 1234.5]
    assert cli.build_parser(whole_process=True).parse_args(["solve", "x"]).whole_process is True
    assert cli.build_parser().parse_args(["solve", "x"]).whole_process is False


def test_the_seconds_lived_are_those_since_the_start(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests _lived on a fake clock: 0 without a start, the seconds since it (never negative) with one."""
    monkeypatch.setattr(cli, "time", SimpleNamespace(time=lambda: 1000.0))
    assert cli._lived(None) == 0.0
    assert cli._lived(992.5) == 7.5
    assert cli._lived(1001.0) == 0.0


def test_the_command_ends_its_process_at_once_with_the_report_out_and_the_exit_handlers_run(tmp_path: Path) -> None:
    """Tests that the command itself (``cli.console``, what ``mocct-smt`` and ``python -m mocct_smt`` run) ends with
    main's exit code, its report whole on stdout, and the ``atexit`` handlers run: it skips only the interpreter's
    teardown (freeing exact's unit rows at 1 000 sites took a second past ``--time-limit``), in a process of its own."""
    import json
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[1]
    script = (
        "import atexit, sys\n"
        "from mocct_smt import cli\n"
        "atexit.register(lambda: print('handlers ran', file=sys.stderr))\n"
        f"sys.argv = ['mocct-smt', 'solve', {str(SOLO)!r}, '--engine', 'astar', '--json', '-q']\n"
        "cli.console()\n"
        "print('not reached', file=sys.stderr)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=root, timeout=120,
                          env={"PYTHONPATH": str(root), "PATH": ""})
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["status"] == "optimal"
    assert done.stderr.strip().splitlines() == ["handlers ran"]
    bad = subprocess.run([sys.executable, "-c", script.replace(str(SOLO), str(tmp_path / "missing.yaml"))],
                         capture_output=True, text=True, cwd=root, timeout=120, env={"PYTHONPATH": str(root), "PATH": ""})
    assert bad.returncode == cli.main(["solve", str(tmp_path / "missing.yaml"), "-q"]) != 0
    assert bad.stderr.strip().splitlines()[-1] == "handlers ran"
