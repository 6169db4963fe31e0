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


# Fast Downward's plan (lazy_greedy ff) for the lifted export of Figure 1, as it wrote it
FIG1 = DOMAINS / "paper" / "fig1.yaml"
FIG1_LIFTED_PLAN = """\
(approach r0-r1 s7-r1 s0-o1)
(tow r0-r1 s0-o1 s2-o3 l1-1 l1-1 l2-2 l0-0)
(approach r1-r2 s8-r2 s5-o6)
(tow r1-r2 s5-o6 s2-o3 l1-1 l2-2 l3-3 l0-0)
(next k1 k2)
(approach r0-r1 s2-o3 s1-o2)
(approach r1-r2 s2-o3 s1-o2)
(dock-begin r0-r1 r1-r2 m2-1-2 s1-o2 s6-g1 l1-1 l0-0)
(gather r0-r1 r1-r2 m2-1-2 s1-o2 s2-o3 s6-g1 l1-1 l3-3 l4-4 l0-0)
(pair-finish r0-r1 r1-r2 m2-1-2 s2-o3 s1-o2 s6-g1 l4-4 l0-0 l4-4)
; cost = 119380726 (general cost)
"""


def _repeat_line(text: str, n: int) -> str:
    lines = text.splitlines()
    return "\n".join(lines[:n] + [lines[n - 1]] + lines[n:]) + "\n"


def _drop_lines(text: str, *numbers: int) -> str:
    """``text`` without its lines ``numbers`` (from 1)."""
    return "\n".join(line for i, line in enumerate(text.splitlines(), 1) if i not in numbers) + "\n"


#: The reader's refusals of a lifted plan, one per rule: (name, the plan, the message after "action N: ").
_EXPORT_TAIL = " in the lifted classical PDDL export of this instance (a plan for another instance or variant?)"
MISREAD_LIFTED_PLANS = [
    ("too few arguments", FIG1_LIFTED_PLAN.replace("(next k1 k2)", "(next k1)"),
     "action 5: action 'next' has 1 arguments, fewer than"),
    ("argument of the wrong kind", FIG1_LIFTED_PLAN.replace("(approach r0-r1 s7-r1", "(approach s7-r1 r0-r1"),
     "action 1: argument 1 of 'approach' (s7-r1) is a site, not a robot,"),
    ("unknown object", FIG1_LIFTED_PLAN.replace("(approach r0-r1 s7-r1 s0-o1)", "(approach r0-r1 s7-r1 s99-o1)"),
     "action 1: object 's99-o1' is not"),
    ("gather without its begin", _drop_lines(FIG1_LIFTED_PLAN, 8),
     "action 8: 'gather' of r0-r1 r1-r2 without its begin is not valid"),
    ("finish without its begin", _drop_lines(FIG1_LIFTED_PLAN, 8, 9),
     "action 8: 'pair-finish' of r0-r1 r1-r2 without its begin is not valid"),
    ("begin off the anchor", FIG1_LIFTED_PLAN.replace("m2-1-2 s1-o2 s6-g1 l1-1", "m2-1-2 s2-o3 s6-g1 l1-1"),
     "action 8: site s2-o3 is not the anchor of m2-1-2"),
    ("gathered sites not the members", FIG1_LIFTED_PLAN.replace("m2-1-2 s1-o2 s2-o3", "m2-1-2 s1-o2 s6-g1"),
     "action 10: the gathered sites of m2-1-2 are not its members"),
    ("finish in the classical export", FIG1_LIFTED_PLAN.replace("; cost", "(finish)\n; cost"),
     "action 11: action 'finish' is not"),
]


@pytest.mark.parametrize(("text", "message"), [c[1:] for c in MISREAD_LIFTED_PLANS],
                         ids=[c[0] for c in MISREAD_LIFTED_PLANS])
def test_a_lifted_plan_that_breaks_a_reading_rule_is_refused_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str
) -> None:
    """Tests each rule of reading a lifted plan back: one line naming the action and the rule, exit 1."""
    plan = tmp_path / "sas_plan"
    plan.write_text(text)
    assert main(["verify", str(FIG1), str(plan)]) == 1
    assert capsys.readouterr().err == f"mocct-smt: {plan}: {message}{_EXPORT_TAIL}\n"


def test_the_lifted_fig1_plan_verifies(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests the premise of the tampered plans below: Fast Downward's plan for Figure 1 verifies, cost comment included."""
    plan = tmp_path / "sas_plan"
    plan.write_text(FIG1_LIFTED_PLAN)
    assert main(["verify", str(FIG1), str(plan)]) == 0
    assert capsys.readouterr().out == "valid plan: cost 605.000 in 2 step(s)\n"


@pytest.mark.parametrize(
    ("instance", "text", "numeric", "message"),
    [
        (FIG1, _repeat_line(FIG1_LIFTED_PLAN, 1), False,
         "the PDDL plan does not replay: robot r1 drives again (approach) before its transfer (a repeated action?)"),
        (FIG1, _repeat_line(FIG1_LIFTED_PLAN, 5), False,
         "the PDDL plan does not replay: a step boundary closes step 1 in step 2 (a repeated or misplaced 'next')"),
        (FIG1, _repeat_line(FIG1_LIFTED_PLAN, 8), False,
         "action 9: 'dock-begin' of r0-r1 r1-r2 again before their 'pair-finish' (a repeated action)"),
        (FIG1, FIG1_LIFTED_PLAN.replace("(next k1 k2)", "(next k1 k1)"), False,
         "action 5: 'next k1 k1' does not go to the following step, which is not valid in the lifted classical "
         "PDDL export of this instance (a plan for another instance or variant?)"),
        (FIG1, FIG1_LIFTED_PLAN.replace("119380726", "1"), False,
         "sas_plan:11: the plan says '; cost = 1', but its actions cost 119380726 in the export's units "
         "(path lengths × 100000)"),
        (TINY, _repeat_line(_hand_plan(False), 1), False,
         "the PDDL plan does not replay: robot r1 drives again (approach) before its transfer (a repeated action?)"),
        (TINY, _hand_plan(False).replace("22000000", "21000000"), False,
         "sas_plan:5: the plan says '; cost = 21000000', but its actions cost 22000000 in the export's units "
         "(path lengths × 100000)"),
        (TINY, _hand_plan(True).replace("22000000", "1"), True,
         "sas_plan:5: the plan says '; cost = 1', but its actions cost 22000000 in the export's units "
         "(path lengths × 100000)"),
    ],
    ids=["repeated drive", "repeated next", "repeated dock-begin", "next to itself", "false cost", "ground repeated drive",
         "ground false cost", "numeric false cost"],
)
def test_a_tampered_pddl_plan_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], instance: Path, text: str, numeric: bool, message: str
) -> None:
    """Tests that a PDDL plan with a repeated action or a false '; cost = N' comment is refused like a JSON plan: one line, exit 1, nothing written."""
    plan = tmp_path / "sas_plan"
    plan.write_text(text)
    out = tmp_path / "mapped.json"
    flags = ["--numeric"] if numeric else []
    assert main(["verify", str(instance), str(plan), "-o", str(out), *flags]) == 1
    err = capsys.readouterr().err
    prefix = f"mocct-smt: {plan}" + ("" if message.startswith("sas_plan") else ": ")
    expected = message[len("sas_plan"):] if message.startswith("sas_plan") else message
    assert err == f"{prefix}{expected}\n"
    assert not out.exists()


# ENHSP's plan for the lifted --numeric export of Figure 1 (combine: max): its metric, by
# unified-planning's plan validator, is 62612698 (the step maxima), not the sum of the paths
FIG1_NUMERIC_PLAN = """\
(approach r0-r1 s7-r1 s2-o3)
(approach r1-r2 s8-r2 s0-o1)
(tow r1-r2 s0-o1 s6-g1)
(approach r1-r2 s6-g1 s4-o5)
(tow r0-r1 s2-o3 s6-g1)
(approach r0-r1 s6-g1 s3-o4)
(next k1 k2)
(tow r1-r2 s4-o5 s6-g1)
(approach r1-r2 s6-g1 s4-o5)
(tow r0-r1 s3-o4 s6-g1)
(finish)
"""


def test_the_cost_comment_of_a_numeric_max_plan_is_its_step_maxima(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that under combine: max the lifted numeric export's cost (each step's longest path) is what a '; cost = N' comment is checked against."""
    plan = tmp_path / "sas_plan"
    plan.write_text(FIG1_NUMERIC_PLAN + "; cost = 62612698 (general cost)\n")
    assert main(["verify", str(FIG1), str(plan), "--numeric"]) == 0
    capsys.readouterr()
    plan.write_text(FIG1_NUMERIC_PLAN + "; cost = 100000000 (general cost)\n")
    assert main(["verify", str(FIG1), str(plan), "--numeric"]) == 1
    assert capsys.readouterr().err == (
        f"mocct-smt: {plan}:12: the plan says '; cost = 100000000', but its actions cost 62612698 in the "
        "export's units (path lengths × 100000)\n"
    )
