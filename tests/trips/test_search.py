"""Tests of the pair-aware improvement search (:mod:`mocct_smt.trips.search`) and its starts (:mod:`mocct_smt.trips.starts`)."""

from __future__ import annotations

import math

import pytest

from mocct_smt import solve, validate_steps
from mocct_smt.deadline import Deadline
from mocct_smt.trips import (
    Scheduler,
    TripContext,
    TripGeometry,
    TripSearch,
    plan_trips,
    trips_apply,
)
from mocct_smt.trips.geometry import trip_sites
from mocct_smt.trips.starts import direct_trips, fleet_trips, trips_of_steps

from ._instances import SHAPES, coop, fig5

NEVER = Deadline(None)


def _every_site_once(ctx: TripContext, trips: list) -> bool:  # type: ignore[type-arg]
    sites = sorted(x for t in trips for x in trip_sites(t))
    return sites == list(ctx.loose)


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_plans_validate_and_are_never_worse_than_the_direct_start(name: str) -> None:
    """Tests that on every shape the search's plan passes the validator at the cost it reports, is no dearer than the
    direct trips' schedule, and that its history only falls."""
    inst = SHAPES[name]()
    got = plan_trips(inst, NEVER, seed=1, max_iterations=150, fleet=False)
    assert got is not None
    assert validate_steps(inst, got.steps).cost == pytest.approx(got.cost)
    out = got.outcome
    assert got.cost <= out.starts["direct"] + 1e-9
    assert out.start_cost == min(out.starts.values())
    costs = [c for _, c in out.history]
    assert all(b < a for a, b in zip(costs, costs[1:], strict=False)) and costs[-1] == pytest.approx(got.cost)


def test_never_worse_than_a_given_start() -> None:
    """Tests that a plan given as a start (ons's, read back as trips) bounds the search's plan."""
    inst = SHAPES["fig5-7"]()
    ons = solve(inst, "ons", time_limit=30)
    assert ons.steps is not None and ons.cost is not None
    got = plan_trips(inst, NEVER, initial=[("ons", ons.steps)], max_iterations=50, fleet=False)
    assert got is not None
    if "ons" in got.outcome.starts:
        assert got.outcome.starts["ons"] == pytest.approx(Scheduler(TripContext.build(inst)).schedule(  # type: ignore[arg-type]
            trips_of_steps(TripContext.build(inst), ons.steps)).cost)  # type: ignore[arg-type, union-attr]
    assert got.cost <= min(got.outcome.starts.values()) + 1e-9


def test_the_same_seed_gives_the_same_plan() -> None:
    """Tests that two runs with one seed and one number of rounds give the same plan, byte for byte, and a known cost."""
    inst = coop(12, 2, 0, "sum")
    a = plan_trips(inst, NEVER, seed=7, max_iterations=120, fleet=False)
    b = plan_trips(inst, NEVER, seed=7, max_iterations=120, fleet=False)
    assert a is not None and b is not None
    assert a.steps == b.steps and a.cost == b.cost
    assert a.cost < a.outcome.starts["direct"]


def test_the_search_beats_the_direct_plan_on_the_lab_family() -> None:
    """Tests that on a clustered instance with heavy objects the search finds a plan well below the direct one:
    bundles merge on the way, so fewer tows reach the goal than there are objects, and a pair tows some of them."""
    inst = coop(15, 2, 0, "sum")
    got = plan_trips(inst, NEVER, seed=0, max_iterations=300, fleet=False)
    assert got is not None
    assert got.cost < 0.85 * got.outcome.starts["direct"]
    goal = inst.goal_sites[0]
    into_goal = [op for step in got.steps for op in step if op.dest == goal]
    assert len(into_goal) < inst.n_objects
    assert any(len(op.robots) == 2 for op in into_goal)


def test_a_stop_request_ends_the_search_at_the_question_it_answers_yes_to() -> None:
    """Tests that the search stops at the first question its deadline answers yes to, and asks none after it: inside
    the starts' schedules (it asks there too, step by step: 999 one-site trips took seconds to schedule) and between
    rounds, where a yes right after the fifth round leaves five rounds and the best schedule so far."""
    inst = coop(10, 2, 0, "max")
    ctx = TripContext.build(inst)
    assert ctx is not None

    def counting(yes_at: float) -> tuple[dict[str, int], Deadline]:
        asked = {"n": 0}

        def stop() -> bool:
            asked["n"] += 1
            return asked["n"] >= yes_at

        return asked, Deadline(None, stop=stop)

    asked, never = counting(math.inf)
    TripSearch(ctx, 0).run([("direct", direct_trips(ctx))], never, max_iterations=5)
    five_rounds = asked["n"]
    for yes_at, rounds in ((1, 0), (3, 0), (five_rounds + 1, 5)):
        asked, dl = counting(yes_at)
        out = TripSearch(ctx, 0).run([("direct", direct_trips(ctx))], dl)
        assert out.stopped == "stop requested" and asked["n"] == yes_at and out.iterations == rounds
        assert (out.best is not None) == (rounds > 0)


def test_the_searchs_own_plan_reads_back_as_trips() -> None:
    """Tests that a plan of trips read back (:func:`trips_of_steps`) holds every loose site once, its solo tows onto a
    hub as feeders, and schedules again to a valid plan."""
    inst = coop(12, 3, 1, "sum")
    got = plan_trips(inst, NEVER, seed=0, max_iterations=60, fleet=False)
    assert got is not None
    ctx = TripContext.build(inst)
    assert ctx is not None
    back = trips_of_steps(ctx, got.steps)
    assert back is not None and _every_site_once(ctx, back)
    again = Scheduler(ctx).schedule(back)
    assert again is not None
    validate_steps(inst, again.steps)


def test_two_feeders_onto_one_hub_read_back_and_go_in_one_step() -> None:
    """Tests the shape of many optimal plans under max: two robots tow one light object each onto a third in one
    step, then dock and tow the bundle. Read back, the two are feeders of the hub's trip; scheduled, they go in
    one step and the pair in the next."""
    inst = fig5(8, 8)
    ctx = TripContext.build(inst)
    assert ctx is not None
    a, b, hub = 3, 6, 5
    from mocct_smt.steps import Operation

    goal = inst.goal_sites[0]
    rest = [x for x in ctx.loose if x not in (a, b, hub)]
    steps = [((Operation((0,), (a,), a, hub), Operation((1,), (b,), b, hub))), (Operation((0, 1), (hub,), hub, goal),)]
    steps += [(Operation((0,), (x,), x, goal),) for x in rest]
    validate_steps(inst, steps)
    back = trips_of_steps(ctx, steps)
    assert back is not None
    fed = next(t for t in back if t.feeders)
    assert fed.feeders == (a, b) and fed.stops == ((hub,),)
    got = Scheduler(ctx).schedule([fed])
    assert got is None  # the other objects are in no trip: the goal fails
    sched = Scheduler(ctx).schedule(back)
    assert sched is not None
    first = next(step for step in sched.steps if any(op.dest == hub for op in step))
    assert sorted(op.sources for op in first if op.dest == hub) == [(a,), (b,)]


def test_pyvrps_fleet_routes_are_trips_of_every_site() -> None:
    """Tests that PyVRP's routes of the mixed fleet are feasible trips holding every loose site once, the heavy
    objects only in pair trips, and that they schedule to a valid plan."""
    inst = coop(15, 2, 0, "sum")
    ctx = TripContext.build(inst)
    assert ctx is not None
    trips = fleet_trips(ctx, Deadline.after(0.5), seed=0)
    assert trips is not None and _every_site_once(ctx, trips)
    geo = TripGeometry(ctx)
    assert all(geo.feasible(t) for t in trips)
    got = Scheduler(ctx, geo).schedule(trips)
    assert got is not None
    validate_steps(inst, got.steps)


def test_trips_do_not_apply_to_a_count_goal() -> None:
    """Tests that a goal that is not 'objects to goal sites' (a count) has no plan of trips."""
    inst = coop(6, 2, 0, "max")
    assert trips_apply(inst)
    from mocct_smt import Instance
    from mocct_smt.generate import cooperative_instance

    data = cooperative_instance(6, 2, 0)
    data["goal"] = "num(G1) >= 3"
    assert not trips_apply(Instance.from_dict(data))
    assert plan_trips(Instance.from_dict(data), NEVER, max_iterations=5) is None
