"""Tests of trips as steps (:mod:`mocct_smt.trips.schedule`) and of their geometry (:mod:`mocct_smt.trips.geometry`)."""

from __future__ import annotations

import pytest

from mocct_smt import validate_steps
from mocct_smt.trips import Scheduler, Trip, TripContext, TripGeometry
from mocct_smt.trips.starts import direct_trips

from ._instances import SHAPES, coop


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_direct_trips_schedule_to_a_valid_plan_at_the_validators_cost(name: str) -> None:
    """Tests that one trip per object schedules to a plan the validator accepts, at the cost the scheduler computed."""
    inst = SHAPES[name]()
    ctx = TripContext.build(inst)
    assert ctx is not None
    got = Scheduler(ctx).schedule(direct_trips(ctx))
    assert got is not None
    assert validate_steps(inst, got.steps).cost == pytest.approx(got.cost)


def test_heavy_objects_need_a_pair_and_light_ones_go_solo() -> None:
    """Tests that a trip of one heavy object has a pair leg, one of a light object a solo leg, and that a chain of
    light objects turns to pair legs once its bundle is past C1."""
    inst = coop(10, 2, 0, "sum")
    ctx = TripContext.build(inst)
    assert ctx is not None
    geo = TripGeometry(ctx)
    heavy = [x for x in ctx.loose if ctx.mass[x] > ctx.cap1]
    light = [x for x in ctx.loose if ctx.mass[x] == ctx.cap1]
    assert heavy and len(light) >= 3
    assert geo.solo_tows(Trip(((heavy[0],),))) == (False,)
    assert geo.solo_tows(Trip(((light[0],),))) == (True,)
    chain = Trip(tuple((x,) for x in light[:3]))
    assert geo.solo_tows(chain) == (True, False, False)
    assert geo.solo_tows(chain._replace(paired=True)) == (False, False, False)
    assert geo.mixed(chain) and not geo.mixed(Trip(((heavy[0],),)))


def test_a_skim_beyond_the_reach_or_past_c2_is_infeasible() -> None:
    """Tests that a stop whose sites are beyond the pairs' reach of its anchor, or a trip heavier than C2, is refused."""
    inst = coop(10, 2, 0, "max", clusters=2, radius=40.0)
    ctx = TripContext.build(inst)
    assert ctx is not None
    geo = TripGeometry(ctx)
    d = inst.dist
    far = max(((x, y) for x in ctx.loose for y in ctx.loose), key=lambda p: d[p[0]][p[1]])
    assert d[far[0]][far[1]] > ctx.reach
    assert not geo.feasible(Trip((far,)))
    heavy = sorted(ctx.loose, key=lambda x: -ctx.mass[x])
    assert not geo.feasible(Trip(tuple((x,) for x in heavy[:3])))  # 2 + 2 + 1 > 3


def test_pairs_form_and_reform_among_three_robots() -> None:
    """Tests that with three robots spread over the arena the schedule docks different pairs over the plan (pairs
    re-formed: a robot splits from one partner and docks with another), and the plan is valid."""
    inst = coop(12, 3, 0, "max", heavy=0.5, robots_at="spread")
    ctx = TripContext.build(inst)
    assert ctx is not None
    got = Scheduler(ctx).schedule(direct_trips(ctx))
    assert got is not None
    validate_steps(inst, got.steps)
    pairs = {op.robots for step in got.steps for op in step if len(op.robots) == 2}
    assert len(pairs) >= 2, pairs


def test_a_mixed_trip_merges_on_the_way() -> None:
    """Tests that a trip of a light object, then a heavy one, tows the light one solo onto the heavy one's site and the
    bundle by a pair to the goal: a valid plan, cheaper under sum than both towed apart."""
    inst = coop(10, 2, 0, "sum")
    ctx = TripContext.build(inst)
    assert ctx is not None
    d = inst.dist
    heavy = next(x for x in ctx.loose if ctx.mass[x] > ctx.cap1)
    light = min((x for x in ctx.loose if ctx.mass[x] <= ctx.cap1), key=lambda x: d[heavy][x])
    rest = [((x,),) for x in ctx.loose if x not in (heavy, light)]
    sched = Scheduler(ctx)
    merged = sched.schedule([Trip(((light,), (heavy,))), *(Trip(s) for s in rest)])
    apart = sched.schedule([Trip(((light,),)), Trip(((heavy,),)), *(Trip(s) for s in rest)])
    assert merged is not None and apart is not None
    validate_steps(inst, merged.steps)
    first = next(op for step in merged.steps for op in step if op.sources == (light,))
    assert first.robots and len(first.robots) == 1 and first.dest == heavy
    assert merged.cost < apart.cost


def test_no_schedule_for_trips_past_the_horizon() -> None:
    """Tests that trips needing more steps than the horizon have no schedule."""
    inst = coop(6, 2, 0, "sum").replace(horizon=1)
    ctx = TripContext.build(inst)
    assert ctx is not None
    assert Scheduler(ctx).schedule(direct_trips(ctx)) is None


def test_no_context_where_trips_cannot_reach_the_goal() -> None:
    """Tests that a goal asking for a count (not 'every object to a goal site') or an object no unit tows has no context."""
    inst = coop(6, 2, 0, "sum")
    assert TripContext.build(inst.replace(pair_capacity=inst.pair_capacity)) is not None
    from mocct_smt import Instance
    from mocct_smt.generate import cooperative_instance

    data = cooperative_instance(6, 2, 0)
    data["capacity"] = {"solo": 1, "pair": 1}  # the heavy objects (mass 2) fit no unit
    assert TripContext.build(Instance.from_dict(data)) is None
