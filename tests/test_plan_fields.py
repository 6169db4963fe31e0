"""verify checks every field of SPEC Section 5 (issue 10, items 10 and 7).

Each tampered plan gives exit 1, one line on stderr naming the field, and
nothing written; flags that do not apply are usage errors (exit 2).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from mocct_smt.cli import main
from mocct_smt.engines import NEVER_PROVE

from .conftest import DOMAINS

SOLO = DOMAINS / "tiny" / "one-solo.yaml"
PAIR = DOMAINS / "tiny" / "heavy-pair.yaml"


def _plan(inst: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> dict[str, Any]:
    assert main(["solve", str(inst), "--engine", "exact", "--json"]) == 0
    doc: dict[str, Any] = json.loads(capsys.readouterr().out)
    return doc


def _op(doc: dict[str, Any]) -> dict[str, Any]:
    op: dict[str, Any] = doc["steps"][0][0]
    return op


def _set(path: Callable[[dict[str, Any]], dict[str, Any]], key: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def tamper(doc: dict[str, Any]) -> None:
        path(doc)[key] = value

    return tamper


def _top(doc: dict[str, Any]) -> dict[str, Any]:
    return doc


# (name, instance, tamper, the error after "mocct-smt: PLAN")
TAMPERED = [
    ("lengths wrong", SOLO, _set(_op, "lengths", {"r1": 50.0}),
     ": invalid plan: step 1, unit r1: 'lengths' gives r1 a path of 50, but its path is 100"),
    ("lengths other robot", SOLO, _set(_op, "lengths", {"r2": 100.0}),
     ": invalid plan: step 1, unit r1: 'lengths' must map each of the unit's robots to its path length, got r2"),
    ("unknown robot", SOLO, _set(_op, "robots", ["r9"]), ": invalid plan: step 1, unit r9: unknown robot 'r9'"),
    ("unknown robot in a pair", PAIR, _set(_op, "robots", ["r1", "r9"]),
     ": invalid plan: step 1, unit r1+r9: unknown robot 'r9'"),
    ("robot twice in a unit", SOLO, _set(_op, "robots", ["r1", "r1"]),
     ": step 1, unit r1+r1: robot r1 is listed twice (a unit is one robot or two different ones)"),
    ("robot in two units", PAIR, lambda d: d["steps"][0].append({**_op(d), "robots": ["r2"], "lengths": None}),
     ": invalid plan: step 1: robot r2 is in two units (r1+r2 and r2)"),
    ("lowered cost", SOLO, lambda d: d.update(cost=99.0),
     ": invalid plan: the plan declares cost 99.000000, but its steps cost 100.000000"),
    ("lower bound 1e-7 above", SOLO, _set(_top, "lower_bound", 100.0000001),
     ": invalid plan: the plan declares lower bound 100.0000001, above its cost 100"),
    ("lengths not a number", SOLO, _set(_op, "lengths", {"r1": "100"}),
     ": step 1, unit r1: 'lengths' must be finite numbers >= 0"),
    ("split yes", SOLO, _set(_op, "split", "yes"), ": step 1, unit r1: 'split' must be true or false, got 'yes'"),
    ("dock on solo", SOLO, _set(_op, "dock", True), ": invalid plan: step 1, unit r1: 'dock' is a flag of pair units only"),
    ("dock 1", PAIR, _set(_op, "dock", 1), ": step 1, unit r1+r2: 'dock' must be true or false, got 1"),
    ("split on pair", PAIR, _set(_op, "split", False), ": invalid plan: step 1, unit r1+r2: 'split' is a flag of solo units only"),
    ("optimal from basic", SOLO, lambda d: d.update(engine="basic", status="optimal"),
     ": 'status' is 'optimal', but engine 'basic' never proves an optimum (its plans are 'feasible')"),
    ("optimal from fast-downward", SOLO, lambda d: d.update(engine="pddl:fast-downward", status="optimal"),
     ": 'status' is 'optimal', but engine 'pddl:fast-downward' never proves an optimum (its plans are 'feasible')"),
    ("status bogus", SOLO, _set(_top, "status", "bogus"),
     ": 'status' must be one of optimal, feasible, infeasible, unknown, got 'bogus'"),
    ("infeasible with steps", SOLO, _set(_top, "status", "infeasible"),
     ": 'status' is 'infeasible', which has no plan, but 'steps' holds one"),
    ("unknown with steps", SOLO, _set(_top, "status", "unknown"),
     ": 'status' is 'unknown', which has no plan, but 'steps' holds one"),
    ("horizon -1", SOLO, _set(_top, "horizon", -1), ": 'horizon' must be a positive integer, got -1"),
    ("horizon text", SOLO, _set(_top, "horizon", "1"), ": 'horizon' must be a positive integer, got '1'"),
    ("horizon below steps", PAIR, lambda d: d.update(horizon=1, steps=d["steps"] * 2),
     ": 'steps' has 2 steps, more than the plan's 'horizon' 1"),
    ("lower bound above cost", SOLO, _set(_top, "lower_bound", 150.0),
     ": invalid plan: the plan declares lower bound 150.000000, above its cost 100.000000"),
    ("lower bound above steps' cost", SOLO, lambda d: d.update(cost=None, lower_bound=150.0),
     ": invalid plan: the plan declares lower bound 150.000000, above its cost 100.000000"),
    ("lower bound negative", SOLO, _set(_top, "lower_bound", -1), ": 'lower_bound' must be a finite number >= 0, got -1"),
    ("cost text", SOLO, _set(_top, "cost", "100"), ": 'cost' must be a finite number >= 0, got '100'"),
    ("cost 400 digits", SOLO, _set(_top, "cost", 10**400),
     ": 'cost' must be a finite number >= 0, got 1000000000000000000000000000000000000..."),
    ("instance a number", SOLO, _set(_top, "instance", 3), ": 'instance' must be a string, got 3"),
    ("engine a list", SOLO, _set(_top, "engine", ["exact"]), ": 'engine' must be a string, got ['exact']"),
    ("stats a list", SOLO, _set(_top, "stats", []), ": 'stats' must be a mapping, got []"),
]


@pytest.mark.parametrize(("name", "inst", "tamper", "error"), TAMPERED, ids=[t[0] for t in TAMPERED])
def test_verify_rejects_a_tampered_field(
    name: str,
    inst: Path,
    tamper: Callable[[dict[str, Any]], None],
    error: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """Tests that a plan with one tampered field exits 1 with one line naming it, and -o writes nothing."""
    doc = _plan(inst, tmp_path, capsys)
    tamper(doc)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(doc))
    out = tmp_path / "checked.json"
    assert main(["verify", str(inst), str(plan), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err == f"mocct-smt: {plan}{error}\n"
    assert not out.exists()


def test_the_untampered_plans_verify(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests the premise: the plans tampered above verify as written, with no warning."""
    for inst in (SOLO, PAIR):
        plan = tmp_path / f"{inst.stem}.json"
        plan.write_text(json.dumps(_plan(inst, tmp_path, capsys)))
        assert main(["verify", str(inst), str(plan)]) == 0
        assert capsys.readouterr().err == ""


def test_a_5000_digit_cost_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a plan whose cost has 5000 digits (beyond Python's int limit) exits 1 with one line."""
    doc = _plan(SOLO, tmp_path, capsys)
    text = json.dumps({**doc, "cost": 0}).replace('"cost": 0', '"cost": 1' + "0" * 4999)
    plan = tmp_path / "plan.json"
    plan.write_text(text)
    assert main(["verify", str(SOLO), str(plan)]) == 1
    import sys

    limit = sys.get_int_max_str_digits()
    assert capsys.readouterr().err == f"mocct-smt: {plan}: malformed JSON: a number has more than {limit} digits\n"


@pytest.mark.parametrize("opener", ["[", '{"steps": '])
def test_a_plan_nested_100000_deep_is_one_line(opener: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a JSON plan nested 100 000 deep exits 1 with one line, no RecursionError."""
    closer = "]" if opener == "[" else "}"
    plan = tmp_path / "deep.json"
    plan.write_text(opener * 100_000 + closer * 100_000)
    assert main(["verify", str(SOLO), str(plan)]) == 1
    assert capsys.readouterr().err == f"mocct-smt: {plan}: the JSON is nested too deeply to be a plan\n"


def test_numeric_does_not_apply_to_a_json_plan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verify --numeric on a JSON plan is a usage error saying the flag does not apply."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(_plan(SOLO, tmp_path, capsys)))
    assert main(["verify", str(SOLO), str(plan), "--numeric"]) == 2
    assert capsys.readouterr().err == (
        f"mocct-smt: --numeric applies to PDDL plans (a planner's sas_plan) only; {plan} is a JSON plan\n"
    )


@pytest.mark.parametrize("engine", ["basic", "ons", "pddl:fast-downward", "pddl:enhsp"])
def test_against_an_engine_that_proves_nothing_is_refused(
    engine: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that verify --against a heuristic engine is a usage error, before any solve or write."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(_plan(SOLO, tmp_path, capsys)))
    out = tmp_path / "checked.json"
    assert main(["verify", str(SOLO), str(plan), "--against", engine, "-o", str(out)]) == 2
    assert capsys.readouterr().err == (
        f"mocct-smt: --against {engine}: '{engine}' never proves an optimum, so it cannot measure a gap; "
        "use an engine that always proves its optimum (astar, auto, exact, pddl:fast-downward-opt, pddl:symk-opt, smt)\n"
    )
    assert not out.exists()


def test_never_prove_matches_the_planners() -> None:
    """Tests that the refused pddl engines are exactly the planners that are not optimal."""
    from mocct_smt.engines import engine_names
    from mocct_smt.pddl.planners import PLANNERS

    for name, (*_, optimal) in PLANNERS.items():
        assert (f"pddl:{name}" in NEVER_PROVE) is (not optimal), name
    # every name is a registered engine (or one the SPEC announces: lns)
    assert set(NEVER_PROVE) - set(engine_names()) <= {"lns"}


def test_against_a_proving_engine_still_works(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --against astar reports the gap as before."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(_plan(SOLO, tmp_path, capsys)))
    assert main(["verify", str(SOLO), str(plan), "--against", "astar", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["gap_percent"] == 0.0 and doc["reference_status"] == "optimal"


@pytest.mark.parametrize("rid", ["\x1e", "r\n1", "r\u20281"])
def test_an_id_holding_a_line_break_stays_one_line(rid: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a plan's robot id with a line break (any str.splitlines() splits at) gives one error line."""
    doc = _plan(SOLO, tmp_path, capsys)
    _op(doc)["robots"] = [rid]
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(doc))
    assert main(["verify", str(SOLO), str(plan)]) == 1
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.endswith("\n")
    assert rid.encode("unicode_escape").decode() in err
