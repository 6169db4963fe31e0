"""Tests of the ``trips`` engine (the pair-aware improvement search) and of ``auto`` on the cooperative shape."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mocct_smt import Instance, Status, load_instance, solve, validate_steps
from mocct_smt.errors import EngineOptionError
from mocct_smt.generate import cooperative_instance
from mocct_smt.routing import trivial_plan

ROOT = Path(__file__).resolve().parents[2]
TINY = sorted((ROOT / "domains" / "tiny").glob("*.yaml"))
COOP = ROOT / "domains" / "cooperative"


@pytest.mark.parametrize("path", TINY, ids=lambda p: p.stem)
def test_plans_on_the_corpus_are_valid_and_never_below_exacts_optimum(path: Path) -> None:
    """Tests that on every tiny instance trips returns a valid plan (its own or ons's), never cheaper than
    exact's optimum, with a lower bound no higher than it, and ``optimal`` only where its cost meets that bound."""
    inst = load_instance(path)
    got = solve(inst, "trips", time_limit=30, max_iterations=40)
    best = solve(inst, "exact", time_limit=60)
    assert got.status in (Status.FEASIBLE, Status.OPTIMAL)
    assert got.steps is not None and got.cost is not None
    validate_steps(inst, got.steps)
    assert best.cost is not None and got.cost >= best.cost - 1e-6
    if got.lower_bound is not None:
        assert got.lower_bound <= best.cost + 1e-6
    if got.status is Status.OPTIMAL:
        assert math.isclose(got.cost, best.cost, rel_tol=1e-6)


@pytest.mark.parametrize("seed", range(3))
def test_small_cooperative_instances_meet_exacts_optimum_when_optimal(seed: int) -> None:
    """Tests that on small instances of the lab family (4 objects) trips's plan is no cheaper than exact's optimum,
    its bound no higher, and auto's ``optimal`` is exact's."""
    inst = Instance.from_dict(cooperative_instance(4, 2, seed, combine="sum" if seed % 2 else "max"))
    best = solve(inst, "exact", time_limit=120)
    assert best.status is Status.OPTIMAL and best.cost is not None
    got = solve(inst, "trips", time_limit=30, max_iterations=60)
    assert got.cost is not None and got.cost >= best.cost - 1e-6
    assert got.lower_bound is not None and got.lower_bound <= best.cost + 1e-6
    auto = solve(inst, "auto", time_limit=120)
    assert auto.status is Status.OPTIMAL and auto.cost is not None
    assert math.isclose(auto.cost, best.cost, rel_tol=1e-6)


def test_never_worse_than_the_initial_plan() -> None:
    """Tests that a given plan bounds the result: trips returns it, or a cheaper one."""
    inst = load_instance(COOP / "coop-n15-m2-max.yaml")
    direct = trivial_plan(inst)
    assert direct is not None
    got = solve(inst, "trips", time_limit=30, max_iterations=30, initial=direct[0], ons=False, fleet=False)
    assert got.cost is not None and got.cost <= direct[1] + 1e-9
    assert got.stats["starts"]["initial"] <= direct[1] + 1e-9


def test_lns_where_trips_do_not_apply() -> None:
    """Tests that on a goal trips cannot plan (a count) the engine returns lns's plan (started from ons), saying so."""
    inst = load_instance(ROOT / "domains" / "tiny" / "two-goals.yaml")
    got = solve(inst, "trips", time_limit=10)
    assert got.stats.get("fallback") == "lns" and got.steps is not None


def test_options_are_checked() -> None:
    """Tests that a misspelt option or a round count below 1 is an option error."""
    inst = load_instance(TINY[0])
    with pytest.raises(EngineOptionError):
        solve(inst, "trips", max_iteration=3)
    with pytest.raises(EngineOptionError):
        solve(inst, "trips", max_iterations=0)


def test_stats_name_the_starts_and_the_rounds() -> None:
    """Tests that the statistics give every start's cost, the one the search started from, its rounds and the bound's kind."""
    inst = load_instance(COOP / "coop-n15-m2-sum.yaml")
    got = solve(inst, "trips", time_limit=30, max_iterations=20, ons=False)
    stats = got.stats
    assert {"direct", "insertion"} <= set(stats["starts"]) and stats["start_kind"] in stats["starts"]
    assert stats["iterations"] == 20 and stats["lower_bound_kind"]
    assert got.cost is not None and got.cost <= min(stats["starts"].values()) + 1e-9


@pytest.mark.parametrize("cores", [1, 2])
def test_auto_improves_a_cooperative_instance_with_trips(cores: int) -> None:
    """Tests that auto, on an instance of the lab family above the smt size, runs trips (in this process; astar beside
    it on two cores) and returns a valid plan cheaper than the direct plan, with a lower bound below it."""
    inst = load_instance(COOP / "coop-n15-m2-sum.yaml")
    direct = trivial_plan(inst)
    assert direct is not None
    got = solve(inst, "auto", time_limit=4, cores=cores)
    assert "trips" in got.stats["engines"]
    assert (cores == 2) == ("astar" in got.stats["engines"])
    assert got.steps is not None and got.cost is not None and got.cost < direct[1]
    validate_steps(inst, got.steps)
    assert got.lower_bound is not None and 0 < got.lower_bound <= got.cost
