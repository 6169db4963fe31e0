"""smt's statistics are SmtStats, and its plan files carry the fields they carried before (13bf2e0's dicts)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest

from mocct_smt import Instance, load_instance, solve
from mocct_smt.bounds.prices import StepPrices
from mocct_smt.generate import generate_instance
from mocct_smt.plan import Status, result_to_json
from mocct_smt.stats import SmtStats

ROOT = Path(__file__).resolve().parents[2]
EX02 = ROOT / "tests" / "data" / "spec_examples" / "ex02-merge-then-tow.yaml"

# The stats fields of smt's plan files as 13bf2e0 (before SmtStats) wrote them, z3's own counters
# (z3_*, present as z3 reports them) aside.
BY_THE_BOUND = {"bounds", "dive", "horizon_reached", "horizons", "lower_bound", "phases_s", "proof", "scale",
                "scaled_cost", "scaled_lower_bound", "time_s"}
Z3_SEARCH = {"actions", "bounds", "horizon_reached", "horizons", "phases_s", "proof", "proof_stopped_early",
             "rounding_slack", "scale", "scaled_cost", "scaled_lower_bound", "time_s"}
PROPAGATOR = {"bound_cuts", "bound_propagations", "bound_prunes", "merge_cuts"}
GOAL_AT_START = {"bounds", "horizon_reached", "horizons", "proof", "rounding_slack", "scale", "scaled_cost",
                 "scaled_lower_bound", "time_s"}


def _ex02(**_: Any) -> Instance:
    return load_instance(EX02)


def _sum4(**_: Any) -> Instance:
    return Instance.from_dict(generate_instance(4, 2, 1, combine="sum"))


def _max3(**_: Any) -> Instance:
    return Instance.from_dict(generate_instance(3, 2, 5))


def _goal_at_start(**_: Any) -> Instance:
    return Instance.from_dict({"combine": "max", "goals": [{"id": "G1", "at": [0, 0]}],
                               "robots": [{"id": "r1", "at": "G1"}], "objects": [{"id": "o1", "at": [3, 4]}],
                               "goal": "true"})


SUM4_OPTIMUM = 939.9297991048181

CASES: list[tuple[str, Any, dict[str, Any], Status, set[str]]] = [
    ("ex02", _ex02, {}, Status.OPTIMAL, BY_THE_BOUND),
    ("ex02 static", _ex02, {"bounds": "static"}, Status.OPTIMAL, Z3_SEARCH | {"warm_start"}),
    ("ex02 none", _ex02, {"bounds": "none"}, Status.OPTIMAL, Z3_SEARCH | {"warm_start"}),
    ("ex02 propagator", _ex02, {"bounds": "propagator", "close_gap": False}, Status.OPTIMAL,
     Z3_SEARCH | PROPAGATOR | {"warm_start", "dive"}),
    ("sum4 z3", _sum4, {"close_gap": False, "warm_start": "off"}, Status.OPTIMAL, Z3_SEARCH | PROPAGATOR | {"dive"}),
    ("sum4 incremental", _sum4, {"incremental": True, "close_gap": False}, Status.OPTIMAL,
     Z3_SEARCH | PROPAGATOR | {"dive"}),
    ("sum4 at the optimum", _sum4, {"upper_bound": SUM4_OPTIMUM}, Status.OPTIMAL, BY_THE_BOUND),
    ("sum4 below the optimum", _sum4, {"upper_bound": SUM4_OPTIMUM - 1}, Status.INFEASIBLE,
     (Z3_SEARCH | PROPAGATOR | {"dive"}) - {"scaled_cost", "scaled_lower_bound"}),
    ("max3 no cut", _max3, {"cut": False}, Status.OPTIMAL, Z3_SEARCH | PROPAGATOR | {"warm_start"}),
    ("max3 static", _max3, {"bounds": "static", "dive_seconds": 0}, Status.OPTIMAL, Z3_SEARCH | {"warm_start"}),
    ("goal at the start", _goal_at_start, {}, Status.OPTIMAL, GOAL_AT_START),
]


def _plan_stats(inst: Instance, stats: Any, result: Any) -> dict[str, Any]:
    doc = result_to_json(inst, result)
    json.dumps(doc, allow_nan=False)  # a plan file's JSON
    assert set(doc["stats"]) == set(stats)
    out: dict[str, Any] = doc["stats"]
    return out


@pytest.mark.parametrize(("name", "make", "opts", "status", "fields"), CASES, ids=[c[0] for c in CASES])
def test_every_result_has_smt_stats_and_the_fields_of_before(
    name: str, make: Any, opts: dict[str, Any], status: Status, fields: set[str]
) -> None:
    """Tests that each result's stats are SmtStats and its plan file has the fields 13bf2e0's had."""
    inst = make()
    got = solve(inst, "smt", time_limit=120, **opts)
    assert got.status is status, name
    assert isinstance(got.stats, SmtStats)
    written = _plan_stats(inst, got.stats, got)
    z3_own = {k for k in written if k.startswith("z3_")}
    assert z3_own <= {f for f in SmtStats.field_names() if f.startswith("z3_")}
    assert set(written) - z3_own == fields, name
    if "z3_conflicts" in fields or "actions" in written:
        assert "z3_conflicts" in written and "z3_memory" in written


# the shapes of a result stopped by its time limit: before z3 (in the bounds, the dives or the
# encoding) or in z3's search
STOPPED_SHAPES = (
    {"horizon_reached", "horizons", "stopped", "time_s"},
    {"bounds", "horizon_reached", "horizons", "phases_s", "scale", "stopped", "time_s"},
    {"bounds", "dive", "horizon_reached", "horizons", "phases_s", "scale", "stopped", "time_s"},
)


@pytest.mark.parametrize("opts", [{}, {"bounds": "static"}])
@pytest.mark.parametrize("limit", [0.05, 1.5])
def test_a_result_at_the_time_limit_has_smt_stats(limit: float, opts: dict[str, Any]) -> None:
    """Tests that a solve stopped by its time limit still reports SmtStats, with the fields of before."""
    inst = Instance.from_dict(generate_instance(9, 3, 1))
    got = solve(inst, "smt", time_limit=limit, **opts)
    assert got.status in (Status.FEASIBLE, Status.UNKNOWN)
    assert isinstance(got.stats, SmtStats) and got.stats.stopped == "time limit"
    written = set(_plan_stats(inst, got.stats, got))
    in_z3 = (Z3_SEARCH - {"proof", "scaled_lower_bound"}) | {"stopped", "warm_start"}
    if opts.get("bounds") != "static":
        in_z3 |= PROPAGATOR | {"dive"}
    if got.steps is None:
        in_z3 -= {"scaled_cost"}
    shaped = {k for k in written if not k.startswith("z3_")}
    assert shaped in STOPPED_SHAPES or shaped == in_z3, sorted(shaped)


@pytest.mark.parametrize("dive", [0.0, 1.0])
def test_the_fallback_keeps_smt_stats(dive: float, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that the fallback to the horizons in turn (a fresh solve) reports SmtStats with the fields of before."""
    import mocct_smt.engines.smt as smt

    monkeypatch.setattr(smt, "FIRST_PLAN_SECONDS", 0.001)  # every first check "finds no plan in time"
    monkeypatch.setattr(StepPrices, "dive", lambda self, s, left, cutoff=math.inf: None)  # the dives find no plan
    inst = Instance.from_dict(generate_instance(4, 2, 0, combine="sum"))
    got = solve(inst, "smt", time_limit=120, warm_start="off", close_gap=False, dive_seconds=dive)
    assert got.status is Status.OPTIMAL and isinstance(got.stats, SmtStats)
    assert got.stats.first_plan_fallback is not None and got.stats.horizons[0]["horizon"] == 1
    written = {k for k in _plan_stats(inst, got.stats, got) if not k.startswith("z3_")}
    assert written == Z3_SEARCH | PROPAGATOR | {"first_plan_fallback"} | ({"dive"} if dive else set())


class _Stats:
    """A stand-in for z3's ``Statistics``: the counters a solver shows after a check."""

    def __init__(self, shown: dict[str, int]) -> None:
        self.shown = shown

    def keys(self) -> list[str]:
        return list(self.shown)

    def get_key_value(self, key: str) -> int:
        return self.shown[key]


class _Solver:
    def __init__(self, shown: dict[str, int]) -> None:
        self.shown = shown

    def statistics(self) -> _Stats:
        return _Stats(self.shown)


def test_z3_counters_sum_the_tactic_check_and_the_incremental_core() -> None:
    """Tests that the counters of a first (tactic) check are kept when the core starts again at one check, zeros included."""
    from mocct_smt.engines.smt import _Z3Counters

    counters = _Z3Counters()
    assert counters.total("decisions") is None  # no check yet
    counters.after_check(_Solver({"memory": 3}))  # the tactic answered before any search: no counters
    assert counters.total("decisions") is None
    counters.after_check(_Solver({"num checks": 1, "decisions": 59, "conflicts": 7}))  # the tactic's core
    counters.after_check(_Solver({"num checks": 1, "decisions": 16}))  # the incremental core, first check
    counters.after_check(_Solver({"num checks": 2, "decisions": 30, "conflicts": 2}))  # its counters grow
    assert (counters.total("decisions"), counters.total("conflicts"), counters.total("propagations")) == (89, 9, 0)


def test_z3_counters_are_never_below_one_checks(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a static solve with the goal asserted counts the first (tactic) check's decisions and the core's."""
    from mocct_smt.engines import smt

    seen: list[int] = []
    take = smt._Z3Counters.after_check

    def spy(self: Any, solver: Any) -> None:
        st = solver.statistics()
        names = set(st.keys())
        seen.append(st.get_key_value("decisions") if "decisions" in names else 0)
        take(self, solver)

    monkeypatch.setattr(smt._Z3Counters, "after_check", spy)
    inst = Instance.from_dict(generate_instance(2, 2, 1, combine="max"))
    got = solve(inst, "smt", bounds="static", dive_seconds=0, close_gap=False, warm_start="off")
    # the first check is the tactic's, the next one starts the incremental core's counters again
    assert got.status is Status.OPTIMAL and len(seen) >= 2 and seen[1] < seen[0]
    assert got.stats["z3_decisions"] >= seen[0] + seen[-1]
