"""Tests of ``mocct-smt verify`` on a planner's PDDL plan (``sas_plan``) for an exported instance."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

from mocct_smt import load_instance, solve
from mocct_smt.cli import main
from mocct_smt.pddl import build_task

from .conftest import DOMAINS

TINY = DOMAINS / "tiny" / "two-solos-sum.yaml"


def _hand_plan(numeric: bool) -> str:
    """r1 takes o1 and r2 takes o2 to G1, written with the export's own action names."""
    task = build_task(load_instance(TINY), numeric=numeric)
    inst = task.inst
    o1, o2, g1 = (inst.site_index[s] for s in ("o1", "o2", "G1"))
    lines = []
    for r, o in ((0, o1), (1, o2)):
        start = inst.robots[r].start
        drive = next(
            n
            for n, i in task.actions.items()
            if i.kind == "approach" and i.robots == (r,) and i.pos == start and i.anchor == o
        )
        move = next(
            n
            for n, i in task.actions.items()
            if i.is_transfer and i.robots == (r,) and i.sources == (o,) and i.dest == g1
        )
        lines += [f"({drive.upper()})", f"({move})"]
    return "\n".join(lines) + "\n; cost = 22000000 (general cost)\n"


def test_fast_downward_run_by_hand_is_verified_and_mapped_back(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests the external path: export-pddl, Fast Downward's own driver on the files, then verify maps its sas_plan back to an optimal step plan and writes it with -o."""
    spec = importlib.util.find_spec("up_fast_downward")  # a pinned dependency (make install)
    assert spec is not None and spec.submodule_search_locations
    driver = Path(next(iter(spec.submodule_search_locations))) / "downward" / "fast-downward.py"
    assert main(["export-pddl", str(TINY), "-o", str(tmp_path)]) == 0
    subprocess.run(
        [sys.executable, str(driver), "domain.pddl", "problem.pddl", "--search", "astar(blind())"],
        cwd=tmp_path,
        check=True,
        capture_output=True,
        timeout=120,
    )
    capsys.readouterr()
    out = tmp_path / "mapped.json"
    assert main(["verify", str(TINY), str(tmp_path / "sas_plan"), "--json", "-o", str(out)]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["valid"] is True and doc["format"] == "pddl"
    assert doc["cost"] == pytest.approx(solve(load_instance(TINY), "exact").cost)
    # the written plan is a JSON plan that verifies on its own
    assert json.loads(out.read_text())["engine"] == "pddl-plan"
    assert main(["verify", str(TINY), str(out), "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["format"] == "json" and again["cost"] == pytest.approx(doc["cost"])


@pytest.mark.parametrize("numeric", [False, True])
def test_hand_written_pddl_plan_in_either_variant(tmp_path: Path, capsys: pytest.CaptureFixture[str], numeric: bool) -> None:
    """Tests that a plan in the export's names (any case, with comments) verifies for its variant (--numeric for the numeric one)."""
    plan = tmp_path / "sas_plan"
    plan.write_text(_hand_plan(numeric))
    args = ["verify", str(TINY), str(plan), "--json"] + (["--numeric"] if numeric else [])
    assert main(args) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["valid"] is True and doc["steps"] == 1 and doc["cost"] == pytest.approx(220.0)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("(approach-0-2-0)\n(fly-away)\n", "sas_plan:2: action 'fly-away' is not in the classical PDDL export of this instance (a plan for another instance, or for the --numeric export (pass --numeric)?)"),
        # actions with arguments are read as a plan for the lifted export (the default of export-pddl)
        ("(approach-0-2-0 r1 o1)\n", "sas_plan: action 1: action 'approach-0-2-0' is not in the lifted classical PDDL export of this instance (a plan for another instance or variant?)"),
        ("(approach-0-2-0)\nmove r1\n", "sas_plan:2: not a PDDL plan action: 'move r1'"),
        ("(solo-0-0-2-1)\n", "sas_plan: the PDDL plan does not replay: robot r1 transfers without driving to the anchor"),
        ("; only a comment\n", "sas_plan: the PDDL plan has no actions"),
    ],
)
def test_bad_pddl_plan_is_one_line_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str) -> None:
    """Tests that a PDDL plan that is not one of this export gives one line naming file, line and rule, exit 1, and writes nothing."""
    plan = tmp_path / "sas_plan"
    plan.write_text(text)
    out = tmp_path / "mapped.json"
    assert main(["verify", str(TINY), str(plan), "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert err == f"mocct-smt: {plan.parent}/{message}"
    assert not out.exists()


def test_pddl_plan_that_misses_the_goal_is_invalid(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a well-formed PDDL plan that leaves the goal false is an invalid plan (exit 1), as the validator says."""
    plan = tmp_path / "sas_plan"
    plan.write_text("\n".join(_hand_plan(False).splitlines()[:2]) + "\n")
    assert main(["verify", str(TINY), str(plan)]) == 1
    err = capsys.readouterr().err
    assert "invalid plan" in err and "goal" in err


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"\xff\xfe(", "plan: not a text file (byte 0 is not UTF-8)"),
        (b"  \n\n", "plan: the plan file is empty"),
        (b"Found Plan:\n0.0: (approach-0-2-0)\n", "plan:1: neither a JSON plan nor a PDDL plan: 'Found Plan:'"),
        (b"\xef\xbb\xbf{\"steps\": 3}", "plan: 'steps' must be a list of steps"),
    ],
)
def test_unreadable_plan_file_is_one_line_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str], data: bytes, message: str) -> None:
    """Tests that a binary, empty, unrecognised or BOM-prefixed plan file gives one line naming the file and the rule, exit 1, never a traceback."""
    plan = tmp_path / "plan"
    plan.write_bytes(data)
    assert main(["verify", str(TINY), str(plan)]) == 1
    assert capsys.readouterr().err.strip() == f"mocct-smt: {tmp_path}/{message}"


def test_unwritable_output_is_one_line_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that -o naming a directory gives one line naming the path, exit 1, for verify and solve alike."""
    plan = tmp_path / "sas_plan"
    plan.write_text(_hand_plan(False))
    assert main(["verify", str(TINY), str(plan), "-o", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip() == f"mocct-smt: {tmp_path}: cannot write the file (Is a directory)"
    assert main(["solve", str(TINY), "--engine", "exact", "-o", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip() == f"mocct-smt: {tmp_path}: cannot write the file (Is a directory)"
