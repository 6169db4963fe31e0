"""Tests of the command line: outputs, exit codes, and one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from mocct_smt.cli import main

from .conftest import BAD, DOMAINS, SPEC_EXAMPLES
from .test_model import BROKEN


def run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    out, err = capsys.readouterr()
    return code, out, err


def test_solve_json_then_verify(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that solve --json prints one plan document that verify accepts at the same cost."""
    inst = str(SPEC_EXAMPLES / "ex02-merge-then-tow.yaml")
    code, out, _ = run(["solve", inst, "--engine", "exact", "--json"], capsys)
    assert code == 0
    doc = json.loads(out)
    assert doc["status"] == "optimal" and doc["engine"] == "exact"
    assert doc["cost"] == pytest.approx(642.6549190084311)
    plan = tmp_path / "plan.json"
    plan.write_text(out)
    code, out, _ = run(["verify", inst, str(plan), "--json"], capsys)
    assert code == 0
    assert json.loads(out)["cost"] == pytest.approx(doc["cost"])


def test_solve_human_output_has_step_tables(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that the human-readable plan shows each step as a table of unit, from, to, cost."""
    code, out, _ = run(["solve", str(SPEC_EXAMPLES / "ex11-split.yaml")], capsys)
    assert code == 0
    assert "optimal" in out and "step 1" in out
    assert "unit" in out and "from" in out and "to" in out
    assert "r1 split" in out


def test_infeasible_exit_code(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a proven infeasible instance exits 3."""
    code, out, _ = run(["solve", str(SPEC_EXAMPLES / "ex07-infeasible.yaml"), "--json"], capsys)
    assert code == 3
    assert json.loads(out)["status"] == "infeasible"


def test_invalid_plan_exit_code(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verify reports an invalid plan in one line with exit code 1."""
    plan = tmp_path / "bad.json"
    plan.write_text(json.dumps({"steps": [[{"robots": ["r1"], "from": ["o1", "o2"], "anchor": "o1", "to": "G1"}]]}))
    code, _, err = run(["verify", str(SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"), str(plan)], capsys)
    assert code == 1
    assert err.strip().count("\n") == 0
    assert "invalid plan: step 1, unit r1: a solo unit moves one bundle, got 2 sources" in err


@pytest.mark.parametrize("name", sorted(BROKEN))
def test_bad_instance_one_line(name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that each broken instance gives exactly one line naming file, line, field; exit 1; nothing written."""
    line, field, message = BROKEN[name]
    out_file = tmp_path / "plan.json"
    code, out, err = run(["solve", str(BAD / name), "-o", str(out_file)], capsys)
    assert code == 1
    assert out == ""
    assert not out_file.exists()
    lines = err.rstrip("\n").split("\n")
    assert len(lines) == 1
    where = f"{BAD / name}:{line}"
    assert lines[0].startswith(f"mocct-smt: {where}: {field + ': ' if field else ''}")
    assert message in lines[0]
    assert "Traceback" not in err


def test_unavailable_engine(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an engine not built yet is a usage error with a clear message, not a traceback."""
    code, _, err = run(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--engine", "nosuch"], capsys)
    assert code == 2
    assert "unknown engine 'nosuch'" in err


def test_usage_error_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a malformed command line exits 2."""
    with pytest.raises(SystemExit) as info:
        main(["solve"])
    assert info.value.code == 2


def test_generate_reproducible(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that generate with a seed writes the same instance twice, which loads and solves."""
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    assert run(["generate", "--objects", "3", "--robots", "2", "--seed", "7", "-o", str(a)], capsys)[0] == 0
    assert run(["generate", "--objects", "3", "--robots", "2", "--seed", "7", "-o", str(b)], capsys)[0] == 0
    assert a.read_text() == b.read_text()
    code, out, _ = run(["solve", str(a), "--json"], capsys)
    assert code == 0 and json.loads(out)["status"] == "optimal"
    text = a.read_text()
    assert "capacity: {solo: 1, pair: 3}" in text and "tail_length: 100" in text


def test_console_script_runs() -> None:
    """Tests the installed entry point end to end in a subprocess (no traceback on bad input)."""
    proc = subprocess.run(
        [sys.executable, "-m", "mocct_smt.cli", "solve", str(BAD / "malformed.yaml")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1


def test_fig1_solve_json_verifies(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests the foundation's 'done means': solve the Figure 1 scenario with exact --json, and verify accepts it."""
    inst = str(DOMAINS / "paper" / "fig1.yaml")
    plan = tmp_path / "fig1.json"
    code, out, _ = run(["solve", inst, "--engine", "exact", "--json", "-o", str(plan)], capsys)
    assert code == 0
    doc = json.loads(out)
    assert doc["status"] == "optimal"
    assert json.loads(plan.read_text()) == doc
    code, out, _ = run(["verify", inst, str(plan), "--json"], capsys)
    assert code == 0
    assert json.loads(out)["cost"] == pytest.approx(doc["cost"])


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["generate", "--objects", "2", "--side", "nan"], "argument --side: must be a finite number > 0, got 'nan'"),
        (["generate", "--objects", "2", "--tail-length", "-1"], "argument --tail-length: must be a finite number >= 0, got '-1'"),
        (["generate", "--objects", "2", "--seed", "-3"], "argument --seed: must be a whole number >= 0, got '-3'"),
        (["export-smt", "{inst}", "--bound", "inf", "-o", "{tmp}/x.smt2"], "argument --bound: must be a finite number >= 0, got 'inf'"),
        (["export-smt", "{inst}", "--bound-scaled", "-5", "-o", "{tmp}/x.smt2"], "argument --bound-scaled: must be a whole number >= 0, got '-5'"),
        (["solve", "{inst}", "--engine", "smt", "--time-limit", "inf"], "argument --time-limit: must be a finite number of seconds > 0, got 'inf'"),
    ],
)
def test_bad_numbers_are_usage_errors(args: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that non-finite or negative numbers on the command line are usage errors (exit 2) naming the option, not tracebacks, and nothing is written."""
    inst = str(DOMAINS / "tiny" / "one-solo.yaml")
    with pytest.raises(SystemExit) as exc:
        main([a.format(inst=inst, tmp=tmp_path) for a in args])
    assert exc.value.code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1] == f"mocct-smt: error: {message}"
    assert list(tmp_path.iterdir()) == []


def test_generate_header_reproduces_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that the command quoted in a generated file's first line (shell-split) writes the same instance again, with every option and inexact decimals."""
    import shlex

    first = tmp_path / "a.yaml"
    opts = [
        "--objects", "4", "--robots", "4", "--seed", "7", "--side", "123.4567", "--goals", "2",
        "--goal-at", "random", "--solo-capacity", "1.0000001", "--pair-capacity", "4",
        "--tail-length", "1234567", "--mode", "pair-only", "--combine", "sum", "--tags", "pink,yellow",
        "--goal", "forall o. pink(o) -> at(o, G1)",
    ]
    assert main(["generate", *opts, "-o", str(first)]) == 0
    header = first.read_text().splitlines()[0]
    argv = shlex.split(header.removeprefix("# mocct-smt ").split(" (paper Section")[0])
    second = tmp_path / "b.yaml"
    assert main([*argv, "-o", str(second)]) == 0
    assert second.read_text() == first.read_text()


def test_output_into_a_file_path_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that export-pddl -o naming an existing file gives one line naming it, exit 1, never a traceback."""
    blocker = tmp_path / "p.json"
    blocker.write_text("{}")
    code, _, err = run(["export-pddl", str(DOMAINS / "tiny" / "one-solo.yaml"), "-o", str(blocker)], capsys)
    assert code == 1
    assert err.strip().splitlines()[-1] == (
        f"mocct-smt: {blocker}: is not a directory (export-pddl writes DIR/domain.pddl and DIR/problem.pddl)"
    )


def test_written_files_follow_the_umask(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that plans are written with the mode a plain open() gives (0644 under umask 022), not mkstemp's private 0600."""
    import os

    old = os.umask(0o022)
    try:
        plan = tmp_path / "plan.json"
        assert main(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--engine", "exact", "-o", str(plan)]) == 0
    finally:
        os.umask(old)
    assert plan.stat().st_mode & 0o777 == 0o644


def test_plot_names_the_invalid_plan_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that plot, like verify, names the plan file when the plan is invalid."""
    plan = tmp_path / "plan.json"
    assert main(["solve", str(DOMAINS / "tiny" / "two-solos-sum.yaml"), "--engine", "exact", "-o", str(plan)]) == 0
    capsys.readouterr()
    code, _, err = run(["plot", str(DOMAINS / "tiny" / "one-solo.yaml"), str(plan), "-o", str(tmp_path / "f.png")], capsys)
    assert code == 1
    assert err.strip() == f"mocct-smt: {plan}: invalid plan: step 1, unit r2: unknown robot 'r2'"
    assert not (tmp_path / "f.png").exists()


def test_existing_file_keeps_its_mode(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that overwriting a private plan keeps it private, as open() would."""
    plan = tmp_path / "plan.json"
    plan.write_text("{}")
    plan.chmod(0o600)
    assert main(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--engine", "exact", "-o", str(plan)]) == 0
    assert plan.stat().st_mode & 0o777 == 0o600


def test_export_pddl_writes_both_files_or_neither(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that when problem.pddl cannot be written, domain.pddl is not written either (one line, exit 1)."""
    (tmp_path / "problem.pddl").mkdir()
    code, _, err = run(["export-pddl", str(DOMAINS / "tiny" / "two-solos-sum.yaml"), "-o", str(tmp_path)], capsys)
    assert code == 1
    assert err.strip() == f"mocct-smt: {tmp_path}/problem.pddl: cannot write the file (Is a directory)"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["problem.pddl"]


def test_verify_against_unknown_engine_writes_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verify --against with a misspelt engine is a usage error before -o writes anything."""
    plan = tmp_path / "plan.json"
    assert main(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--engine", "exact", "-o", str(plan)]) == 0
    capsys.readouterr()
    out = tmp_path / "out.json"
    code, _, err = run(["verify", str(DOMAINS / "tiny" / "one-solo.yaml"), str(plan), "--against", "SMT", "-o", str(out)], capsys)
    assert code == 2
    assert "unknown engine 'SMT'; did you mean 'smt'?" in err
    assert not out.exists()


def test_misspelt_engine_gets_a_suggestion(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a misspelt engine name is answered with the closest engine."""
    code, _, err = run(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--engine", "astr"], capsys)
    assert code == 2
    assert "unknown engine 'astr'; did you mean 'astar'?" in err


def test_an_override_that_breaks_a_rule_is_named(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that when --mode makes the file break a rule, the one-line error says the override was given."""
    code, _, err = run(["solve", str(DOMAINS / "tiny" / "one-solo.yaml"), "--mode", "pair-only"], capsys)
    assert code == 1
    assert err.strip().endswith("(robots pair in file order when 'pairs' is absent) (with --mode pair-only)")
    assert len(err.strip().splitlines()) == 1


# ---------------------------------------------------------------------- issue 23: --version, --quiet, --verbose, the API default

ONE_SOLO = str(DOMAINS / "tiny" / "one-solo.yaml")


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that mocct-smt --version prints 'mocct-smt 0.1.0' on stdout and exits 0."""
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out == "mocct-smt 0.1.0\n"


def test_version_falls_back_to_the_package(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that without an installed distribution (a source tree on PYTHONPATH) the version is mocct_smt.__version__."""
    import importlib.metadata

    import mocct_smt
    from mocct_smt.cli import version

    def missing(name: str) -> str:
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(importlib.metadata, "version", missing)
    monkeypatch.setattr(mocct_smt, "__version__", "9.9.9")
    assert version() == "9.9.9"


def test_quiet_prints_nothing_but_keeps_json_and_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that solve --quiet prints nothing on stdout or stderr, still writes -o, and still prints --json's document; the exit code is the status's."""
    plan = tmp_path / "plan.json"
    assert run(["solve", ONE_SOLO, "--engine", "exact", "--quiet", "-o", str(plan)], capsys) == (0, "", "")
    assert json.loads(plan.read_text())["cost"] == 100.0
    code, out, err = run(["solve", ONE_SOLO, "--engine", "exact", "-q", "--json"], capsys)
    assert (code, err) == (0, "") and json.loads(out)["status"] == "optimal"
    assert run(["solve", str(SPEC_EXAMPLES / "ex07-infeasible.yaml"), "--quiet"], capsys) == (3, "", "")


def test_quiet_still_reports_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --quiet does not hide an error: one line on stderr, exit 1."""
    code, out, err = run(["solve", str(tmp_path / "missing.yaml"), "--quiet"], capsys)
    assert (code, out) == (1, "")
    assert err == f"mocct-smt: {tmp_path / 'missing.yaml'}: no such file\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--quiet", "--verbose"], "mocct-smt: error: argument -v/--verbose: not allowed with argument -q/--quiet"),
        (["--quiet", "--progress"], "mocct-smt: --quiet and --progress do not go together (--quiet hides the progress)"),
    ],
)
def test_quiet_conflicts_are_usage_errors(args: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --quiet with --verbose or --progress exits 2 with one line, before any solve."""
    try:
        code = main(["solve", ONE_SOLO, *args])
    except SystemExit as exc:
        code = int(exc.code or 0)
    assert code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1] == message


def test_verbose_reports_every_statistic(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that solve --verbose adds the lower bound of an optimal plan and every statistic, nested ones flattened."""
    code, out, _ = run(["solve", ONE_SOLO, "--engine", "auto", "--verbose"], capsys)
    assert code == 0
    lines = out.splitlines()
    assert lines[1] == "cost 100.000 in 1 step(s), horizon 1, lower bound 100.000"
    stats = lines[lines.index("stats:") + 1:]
    assert "  proved_by astar" in stats
    # astar searched below auto's first plan (the direct one) and found nothing cheaper: that plan is optimal
    assert "  engines.first plan.kind direct" in stats
    assert "  engines.astar.status unknown" in stats
    # without it: one stats line of the top-level numbers, no lower bound of an optimal plan
    code, out, _ = run(["solve", ONE_SOLO, "--engine", "auto"], capsys)
    assert out.splitlines()[1] == "cost 100.000 in 1 step(s), horizon 1"
    assert "engines.astar" not in out


def test_api_solve_defaults_to_auto() -> None:
    """Tests that mocct_smt.solve defaults to the engine the command line defaults to: auto."""
    import inspect

    from mocct_smt import load_instance, solve
    from mocct_smt.cli import build_parser

    assert inspect.signature(solve).parameters["engine"].default == "auto"
    assert build_parser().parse_args(["solve", "x.yaml"]).engine == "auto"
    assert solve(load_instance(ONE_SOLO)).engine == "auto"
