"""The premise fuzz: every catalog bound against exact over the goal grammar and the shapes; the mutation test.

The fast subset here; ``bench/premise_fuzz.py`` runs the larger one and
prints its counts per goal form and shape. The witness corpus
(``tests/data/premise_witnesses/``) holds, for every premise of every
bound, an instance on which the bound overshoots a plan once that one
premise is left out of its module's ``PREMISES``: so removing any premise
check fails :func:`test_dropping_a_premise_breaks_its_bound`.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mocct_smt import Status, solve
from mocct_smt.audit import (
    ENGINES,
    check_bounds,
    check_engines,
    checked_bound,
    fuzz_case,
    premise_dropped,
    shapes,
)
from mocct_smt.bounds import CATALOG, failing_premises, obtain, premises_of
from mocct_smt.loader import load_instance
from mocct_smt.plan import PlanOp
from mocct_smt.validate import validate_plan

WITNESSES = Path(__file__).resolve().parents[1] / "data" / "premise_witnesses"
CASES = range(0, 72)
CHUNK = 6
ENGINE_CASES = range(0, 72, 6)


def _witness_pairs(path: Path) -> list[tuple[str, str]]:
    line = path.read_text(encoding="utf-8").splitlines()[0]
    assert line.startswith("# witnesses: "), f"{path.name}: the first line names what it witnesses"
    return [tuple(item.strip().split("/")) for item in line.removeprefix("# witnesses: ").split(",")]  # type: ignore[misc]


WITNESSED = [(path, bound, premise) for path in sorted(WITNESSES.glob("*.yaml")) for bound, premise in _witness_pairs(path)]


@pytest.mark.parametrize("start", range(CASES.start, CASES.stop, CHUNK))
def test_every_bound_is_at_most_the_cost_left_on_fuzzed_instances(start: int) -> None:
    """Tests that every catalog bound, at every state of exact's optimal plan, is at most the cost still to pay."""
    for i in range(start, start + CHUNK):
        inst, _ = fuzz_case(i, max_objects=4)
        rep = check_bounds(inst)
        assert not rep.violations, (i, inst.goal_text, rep.violations)


def test_the_fast_subset_covers_every_goal_form_and_shape() -> None:
    """Tests that the subset's goals use every construct the issue names, and its instances every shape."""
    forms: set[str] = set()
    seen: set[str] = set()
    for i in CASES:
        inst, used = fuzz_case(i, max_objects=4)
        forms |= used
        seen |= shapes(inst)
    assert {"or-sites", "object-site", "not-at", "num", "count", "mass", "tag", "exists", "and", "or"} <= forms
    assert {"cmp==", "cmp>=", "cmp<="} <= forms
    assert {"roads", "roads+coords", "asymmetric", "pairs-skim", "heavy>C1", "C2>>C1", "tails", "docked",
            "robots-away", "short-horizon"} <= seen


def test_the_fast_subset_checks_every_bound() -> None:
    """Tests that on the subset every catalog bound with a builder applies somewhere and is checked (no vacuous pass)."""
    checked: set[str] = set()
    for i in range(0, 24):
        checked |= set(check_bounds(fuzz_case(i, max_objects=4)[0]).checked)
    missing = {n for n, e in CATALOG.items() if e.builder is not None and n != "routing"} - checked
    assert not missing


@pytest.mark.parametrize("i", ENGINE_CASES)
def test_no_engine_claims_more_than_exact_proves(i: int) -> None:
    """Tests every engine's optimal, lower bound and plan cost against exact's optimum (or its infeasibility)."""
    inst, _ = fuzz_case(i, max_objects=4)
    ref = check_bounds(inst, only=set())
    if ref.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        pytest.skip("exact did not end within its expansions")
    rep = check_engines(inst, ref.optimum, ref.status, time_limit=30)
    assert not rep.violations, (i, inst.goal_text, rep.violations)


def test_every_premise_of_every_bound_has_a_witness() -> None:
    """Tests that the corpus holds a witness for each (bound, premise) the catalog states, and nothing else."""
    stated = {(b, p.name) for b in CATALOG for p in premises_of(b)}
    assert {(b, p) for _, b, p in WITNESSED} == stated


@pytest.mark.parametrize(("path", "bound", "premise"), WITNESSED, ids=lambda v: getattr(v, "name", v))
def test_a_witness_fails_that_premise_alone_and_its_bound_holds(path: Path, bound: str, premise: str) -> None:
    """Tests that on its witness the premise is the bound's only failing one, and the bound (refused) is sound."""
    inst = load_instance(path)
    assert [p.name for p in failing_premises(inst, bound)] == [premise]
    rep = check_bounds(inst, only={checked_bound(bound)})
    assert rep.status is Status.OPTIMAL and not rep.violations


@pytest.mark.parametrize(("path", "bound", "premise"), WITNESSED, ids=lambda v: getattr(v, "name", v))
def test_dropping_a_premise_breaks_its_bound(path: Path, bound: str, premise: str) -> None:
    """Tests the mutation: without that premise in its module's PREMISES, the bound exceeds the cost left."""
    inst = load_instance(path)
    with premise_dropped(bound, premise):
        rep = check_bounds(inst, only={checked_bound(bound)})
    assert rep.violations


CLAIMS = WITNESSES.parent / "premise_claims"


@pytest.mark.parametrize("path", [*sorted(WITNESSES.glob("*.yaml")), CLAIMS / "object-site-or.yaml"], ids=lambda p: p.name)
def test_no_engine_overclaims_on_the_witnesses(path: Path) -> None:
    """Tests every engine's claims on the witnesses (where the premises fail) and on issue 30's cases against exact."""
    inst = load_instance(path)
    ref = check_bounds(inst, only=set())
    rep = check_engines(inst, ref.optimum, ref.status, engines=ENGINES, time_limit=30)
    assert not rep.violations


def test_the_nine_objects_with_two_goals_are_not_proven_by_a_routing_bound() -> None:
    """Tests issue 30's two_goals9: the routing bound does not apply; auto's optimum is astar's (124.712)."""
    inst = load_instance(CLAIMS / "two_goals9.yaml")
    assert obtain(inst, "routing") is None
    auto = solve(inst, "auto", time_limit=120)
    astar = solve(inst, "astar", time_limit=120)
    assert astar.status is Status.OPTIMAL and astar.cost is not None
    assert math.isclose(astar.cost, 124.712, abs_tol=5e-4)
    assert auto.cost is not None and auto.cost <= 197.88
    if auto.status is Status.OPTIMAL:
        assert math.isclose(auto.cost, astar.cost, rel_tol=1e-9)
    assert auto.lower_bound is None or auto.lower_bound <= astar.cost + 1e-6


def test_lns_root_bound_is_below_the_one_step_plan_on_the_circle() -> None:
    """Tests issue 30's 13 objects on a circle: lns's lower bound is at most the valid one-step plan (86.22)."""
    inst = load_instance(CLAIMS / "circle13.yaml")
    plan = [[PlanOp(("r1", "r2"), tuple(o.id for o in inst.objects), "o1", "G1")]]
    checked = validate_plan(inst, plan)  # (raises on an invalid plan)
    assert math.isclose(checked.cost, 86.22, abs_tol=0.01)
    result = solve(inst, "lns", time_limit=5)
    assert result.lower_bound is None or result.lower_bound <= checked.cost + 1e-6
    assert result.stats.get("lower_bound_kind") != "astar root heuristic" or obtain(inst, "h_req") is None
