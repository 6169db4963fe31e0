"""Tests of ``mocct-smt verify --against``: the plan's cost, the proven optimum and the gap."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mocct_smt import load_instance, solve
from mocct_smt.cli import main

from .conftest import DOMAINS


def test_verify_against_astar_reports_gap(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verifying an ons plan against astar reports its cost, the proven optimum and the gap in percent."""
    # Figure 5 setting, n = 5, seed 31: one of the few small instances where ons is not optimal (2.4%)
    instance = tmp_path / "n5-s31.yaml"
    assert main(["generate", "--objects", "5", "--robots", "2", "--seed", "31", "-o", str(instance)]) == 0
    plan = tmp_path / "plan.json"
    assert main(["solve", str(instance), "--engine", "ons", "-o", str(plan)]) == 0
    capsys.readouterr()
    assert main(["verify", str(instance), str(plan), "--against", "astar", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    inst = load_instance(instance)
    opt = solve(inst, "astar")
    assert opt.cost is not None
    assert doc["valid"] is True
    assert doc["reference_status"] == "optimal"
    assert doc["reference_cost"] == pytest.approx(opt.cost)
    assert doc["gap_percent"] == pytest.approx(100 * (doc["cost"] - opt.cost) / opt.cost, abs=1e-5)
    assert doc["gap_percent"] > 1.0


def test_verify_against_human_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that the human form prints the optimum and a 0% gap for an optimal plan."""
    instance = DOMAINS / "tiny" / "two-solos-max.yaml"
    plan = tmp_path / "plan.json"
    assert main(["solve", str(instance), "--engine", "astar", "-o", str(plan)]) == 0
    capsys.readouterr()
    assert main(["verify", str(instance), str(plan), "--against", "astar"]) == 0
    out = capsys.readouterr().out
    assert "valid plan: cost 120.000 in 1 step(s)" in out
    assert "optimum (astar): 120.000; gap 0.000%" in out


def test_verify_warns_when_the_plan_names_another_instance(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a plan whose 'instance' is another instance's name is still checked, with a warning naming both."""
    plan = tmp_path / "plan.json"
    src = DOMAINS / "tiny" / "two-solos-sum.yaml"
    assert main(["solve", str(src), "--engine", "exact", "-o", str(plan)]) == 0
    doc = json.loads(plan.read_text())
    doc["instance"] = "elsewhere"
    plan.write_text(json.dumps(doc))
    capsys.readouterr()
    assert main(["verify", str(src), str(plan)]) == 0
    err = capsys.readouterr().err
    assert f"mocct-smt: warning: {plan} was written for instance 'elsewhere', not 'two-solos-sum'" in err
