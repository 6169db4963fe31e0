"""Tests of mocct_smt/verify.py: a plan checked, its gap to a proven optimum, and the command line printing them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mocct_smt import PlanError, load_instance, solve, validate_plan
from mocct_smt.cli import main
from mocct_smt.generate import fuzz_data
from mocct_smt.plan import load_plan
from mocct_smt.verify import verify_plan


def _instance_and_plan(tmp_path: Path, i: int, engine: str) -> tuple[Path, Path]:
    """A fuzzed instance file and ``engine``'s plan of it (written by solve -o)."""
    inst = tmp_path / f"fuzz{i}.json"
    inst.write_text(json.dumps(fuzz_data(i)))
    plan = tmp_path / f"plan{i}.json"
    assert main(["solve", str(inst), "--engine", engine, "-o", str(plan), "--quiet"]) == 0
    return inst, plan


@pytest.mark.parametrize("i", range(8))
def test_verify_prints_the_librarys_gap(tmp_path: Path, capsys: pytest.CaptureFixture[str], i: int) -> None:
    """Tests on fuzzed instances that verify --against prints what verify_plan(...).compared(...) gives (--json and
    the report), that the gap is the plan's cost against astar's proven optimum, and -o writes plan_document()."""
    path, plan = _instance_and_plan(tmp_path, i, "ons")
    inst = load_instance(path)
    found = verify_plan(inst, plan).compared("astar")
    out = tmp_path / "checked.json"
    assert main(["verify", str(path), str(plan), "--against", "astar", "--json", "-o", str(out)]) == 0
    assert capsys.readouterr().out == json.dumps(found.to_json()) + "\n"
    assert json.loads(out.read_text()) == found.plan_document()
    assert main(["verify", str(path), str(plan), "--against", "astar"]) == 0
    assert capsys.readouterr().out == found.text() + "\n"
    optimum = solve(inst, "astar")
    cost = validate_plan(inst, load_plan(plan)).cost
    assert optimum.cost is not None and found.gap_percent is not None
    assert found.gap_percent == pytest.approx(0.0 if optimum.cost == 0 else 100 * (cost - optimum.cost) / optimum.cost)
    assert found.gap_percent >= -1e-9  # ons's plan is never cheaper than the optimum


def test_verify_without_against_reports_the_recomputed_cost(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verify alone prints the validator's cost and step costs, as verify_plan gives them, and no gap."""
    path, plan = _instance_and_plan(tmp_path, 3, "basic")
    inst = load_instance(path)
    found = verify_plan(inst, plan)
    checked = validate_plan(inst, load_plan(plan))
    assert found.to_json() == {"valid": True, "format": "json", "cost": round(checked.cost, 9),
                               "steps": len(checked.steps), "step_costs": [round(c, 9) for c in checked.step_costs]}
    assert found.gap_percent is None
    assert main(["verify", str(path), str(plan), "--json"]) == 0
    assert capsys.readouterr().out == json.dumps(found.to_json()) + "\n"
    assert main(["verify", str(path), str(plan)]) == 0
    assert capsys.readouterr().out == found.text() + "\n" == f"valid plan: cost {checked.cost:.3f} in {len(checked.steps)} step(s)\n"


def test_an_invalid_plan_is_a_result_with_the_rule_it_breaks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a plan declaring a wrong cost verifies as invalid with the validator's message, which verify
    --json prints and verify reports on stderr (exit 1); it has no gap, no report and no checked plan."""
    path, plan = _instance_and_plan(tmp_path, 1, "astar")
    doc = json.loads(plan.read_text())
    doc["cost"] = doc["cost"] + 1.0
    plan.write_text(json.dumps(doc))
    inst = load_instance(path)
    found = verify_plan(inst, plan)
    with pytest.raises(PlanError) as rule:
        validate_plan(inst, load_plan(plan))
    assert not found.valid and found.error == rule.value.message
    assert found.to_json() == {"valid": False, "error": rule.value.message}
    assert main(["verify", str(path), str(plan), "--json"]) == 1
    std = capsys.readouterr()
    assert std.out == json.dumps(found.to_json()) + "\n"
    assert std.err == f"mocct-smt: {plan}: invalid plan: {rule.value.message}\n"
    for call in (lambda: found.compared("astar"), found.text, found.plan_document):
        with pytest.raises(PlanError, match="invalid plan"):
            call()


def test_verify_plan_warns_of_another_instance_and_refuses_a_false_proof(tmp_path: Path) -> None:
    """Tests that a plan naming another instance is checked with a warning to the caller, and one claiming
    'optimal' for an engine that never proves an optimum is a PlanError (SPEC Section 5)."""
    path, plan = _instance_and_plan(tmp_path, 0, "ons")
    inst = load_instance(path)
    doc = json.loads(plan.read_text())
    plan.write_text(json.dumps({**doc, "instance": "elsewhere"}))
    warned: list[str] = []
    assert verify_plan(inst, plan, warn=warned.append).valid
    assert warned == [f"{plan} was written for instance 'elsewhere', not {inst.name!r}"]
    plan.write_text(json.dumps({**doc, "status": "optimal"}))
    with pytest.raises(PlanError, match="engine 'ons' never proves an optimum"):
        verify_plan(inst, plan)
