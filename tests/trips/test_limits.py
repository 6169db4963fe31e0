"""The parts of ``trips`` whose work grows with the objects ask the deadline, without a real clock.

At 1 000 objects (a TSPLIB tour of 1 000 cities) ``trips --time-limit 10``
never ended: its first start, 999 one-site trips, took seconds to schedule
(each step weighs every trip), the greedy insertion tried every place of
trips of hundreds of stops, and PyVRP's set-up ran 7 s on a tenth of the
time. Each test here makes the deadline say stop at one chosen question — a
stop request that answers yes at its k-th question, or the deadlines' clock
(:data:`mocct_smt.deadline.clock`) moved past the limit — so that what is
tested is where the code asks, not how fast the machine is. The real times
are ``bench/time_limits.py``'s (``bench/results/time_limits_scale_final.md``).
"""

from __future__ import annotations

import math
import random

import numpy as np
import pytest

from mocct_smt import Status, solve, validate_steps
from mocct_smt.bounds import heuristic, premises
from mocct_smt.deadline import Deadline, active
from mocct_smt.errors import DeadlineReached
from mocct_smt.model import Instance
from mocct_smt.routing import solver, trivial_plan
from mocct_smt.routing.view import routing_view
from mocct_smt.trips import Scheduler, TripContext, TripGeometry, TripSearch, fleet_trips
from mocct_smt.trips import schedule as schedule_module
from mocct_smt.trips.starts import direct_trips
from tests.fake_clock import JumpClock

from ..engines._random import routing_instance
from ._instances import coop


class Asks:
    """A stop request that answers yes from its ``yes_at``-th question on, and counts the questions."""

    def __init__(self, yes_at: float) -> None:
        self.yes_at, self.n = yes_at, 0

    def __call__(self) -> bool:
        self.n += 1
        return self.n >= self.yes_at

    def deadline(self) -> Deadline:
        return Deadline(None, stop=self)


def _ctx(inst: Instance) -> TripContext:
    ctx = TripContext.build(inst)
    assert ctx is not None
    return ctx


def test_a_schedule_asks_the_deadline_at_every_step() -> None:
    """Tests that scheduling 60 one-site trips of one robot (60 steps, each weighing every trip left) stops at the
    question the deadline answers yes to, one per step, and asks none after it."""
    ctx = _ctx(routing_instance(60, 1))
    trips = direct_trips(ctx)
    assert Scheduler(ctx).schedule(trips) is not None  # it ends without a deadline
    for yes_at in (1, 7, 40):
        asks = Asks(yes_at)
        with active(asks.deadline()), pytest.raises(DeadlineReached):
            Scheduler(ctx).schedule(trips)
        assert asks.n == yes_at


def test_the_insertions_into_a_long_trip_ask_the_deadline_at_every_place() -> None:
    """Tests that the insertions of a site into a trip of 50 stops (51 places, each a trip of 50 stops to build and
    price) ask the deadline at each place."""
    ctx = _ctx(routing_instance(51, 1))
    geo = TripGeometry(ctx)
    trip = geo.new(tuple((x,) for x in ctx.loose[:50]))
    assert len(geo.insertions(trip, ctx.loose[50])) >= 51
    asks = Asks(20)
    with active(asks.deadline()), pytest.raises(DeadlineReached):
        geo.insertions(trip, ctx.loose[50])
    assert asks.n == 20


@pytest.mark.parametrize("kind", ["worst", "random"])
def test_a_round_of_destroy_and_repair_asks_the_deadline_inside(kind: str) -> None:
    """Tests that a destroy (the worst removal prices every site of every trip; every removal re-anchors its trip)
    and the repair (every place of the nearest trips) ask the deadline inside one round."""
    ctx = _ctx(routing_instance(40, 1))
    geo = TripGeometry(ctx)
    search = TripSearch(ctx, 0)
    trips = [geo.new(tuple((x,) for x in ctx.loose[:20])), geo.new(tuple((x,) for x in ctx.loose[20:]))]
    counted = Asks(math.inf)
    with active(counted.deadline()):
        kept, removed = search.destroy(kind, trips)
        search.repair(kept, removed, 0.0, "heaviest")
    assert counted.n > 40, "a round of 40 sites asks tens of times"
    asks = Asks(counted.n // 2)
    with active(asks.deadline()), pytest.raises(DeadlineReached):
        kept, removed = TripSearch(ctx, 0).destroy(kind, trips)
        TripSearch(ctx, 0).repair(kept, removed, 0.0, "heaviest")
    assert asks.n == counted.n // 2


def test_the_search_keeps_its_best_start_when_the_limit_comes_inside_a_later_start() -> None:
    """Tests that the starts are scheduled fewest trips first and a limit inside a later one leaves the best so far:
    one route of 30 stops (scheduled in 30 steps of one trip) is kept when the limit comes inside the 30 one-site
    trips' schedule."""
    ctx = _ctx(routing_instance(30, 1))
    geo = TripGeometry(ctx)
    route = [geo.new(tuple((x,) for x in ctx.loose))]
    alone = Asks(math.inf)
    with active(alone.deadline()):
        Scheduler(ctx).schedule(route)
    asks = Asks(alone.n + 5)  # the route's schedule and a few steps of the direct trips'
    out = TripSearch(ctx, 0).run([("direct", direct_trips(ctx)), ("route", route)], asks.deadline())
    assert out.stopped == "stop requested" and out.start_kind == "route" and out.iterations == 0
    assert out.best is not None and "direct" not in out.starts
    assert validate_steps(ctx.inst, out.best.steps).cost == pytest.approx(out.best.cost)


def test_the_trips_engine_returns_the_direct_plan_when_the_limit_comes_before_its_first_schedule(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that when the time limit comes inside the search's first schedule (as at 1 000 objects), trips returns
    the direct plan, valid, ``feasible``, stopped at the time limit (not ``unknown`` without a plan)."""
    inst = coop(14, 3, 0, "sum")
    real = schedule_module.Scheduler.schedule

    def schedule(self: Scheduler, trips: object) -> object:
        clock.jump()  # the limit passes while the first start is scheduled
        return real(self, trips)  # type: ignore[arg-type]

    monkeypatch.setattr(schedule_module.Scheduler, "schedule", schedule)
    res = solve(inst, "trips", time_limit=5.0)
    direct = trivial_plan(inst)
    assert direct is not None
    assert res.status is Status.FEASIBLE and res.stats["stopped"] == "time limit"
    assert res.steps is not None and tuple(res.steps) == direct[0]
    assert res.cost == pytest.approx(validate_steps(inst, direct[0]).cost)


def test_pyvrp_runs_only_where_its_set_up_fits_the_time_left(clock: JumpClock, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that PyVRP, whose set-up (neighbours, an exhaustive local search) no deadline interrupts, is not started
    where that set-up, by :func:`~mocct_smt.routing.solver.setup_seconds`, outlasts the time left: both the trips'
    fleet start and the route plan do without it, and run it where the time suffices."""
    inst = routing_instance(30, 2)
    ctx, view = _ctx(inst), routing_view(inst)
    assert view is not None
    needed = solver.setup_seconds(30)
    assert needed == pytest.approx(solver.SETUP_SECONDS_PER_MEGA * 0.03**2)
    short, long = Deadline(clock.t + 0.5 * needed), Deadline(clock.t + 2 * needed)
    assert not solver.affordable(short, 30) and solver.affordable(long, 30) and solver.affordable(Deadline(None), 30)
    started: list[int] = []

    def solve_model(*args: object) -> object:
        started.append(1)
        raise DeadlineReached("time limit")  # what its own stop says once started; the test asks only whether

    monkeypatch.setattr(solver, "solve_model", solve_model)
    from mocct_smt.trips import starts as starts_module

    monkeypatch.setattr(starts_module, "solve_model", solve_model)
    assert fleet_trips(ctx, short) is None and solver.pyvrp_trips(inst, view, short) is None
    assert not started
    with pytest.raises(DeadlineReached):
        fleet_trips(ctx, long)
    with pytest.raises(DeadlineReached):
        solver.pyvrp_trips(inst, view, long)
    assert len(started) == 2


def _goal_sets_instance(seed: int) -> Instance:
    """A routing-shaped instance whose objects may end at one of several goal sites, in different sets."""
    rng = random.Random(seed)
    pts = [(rng.uniform(0, 100), rng.uniform(0, 100)) for _ in range(12)]
    names = ["G1", "G2", "G3"] + [f"o{i}" for i in range(9)]
    goals = ["G1", "G2", "G3"]
    allowed = [rng.sample(goals, rng.randint(1, 3)) for _ in range(9)]
    goal = " and ".join("(" + " or ".join(f"at(o{i}, {g})" for g in allowed[i]) + ")" for i in range(9))
    return Instance.from_dict({
        "name": f"goal-sets-{seed}", "mode": "single-only", "combine": "sum", "capacity": {"solo": 9},
        "distances": {"sites": names, "matrix": [[round(math.dist(a, b)) for b in pts] for a in pts]},
        "goals": [{"id": g} for g in goals],
        "objects": [{"id": f"o{i}", "mass": 1} for i in range(9)],
        "robots": [{"id": "r1", "at": "G1"}],
        "goal": goal,
    })


@pytest.mark.parametrize("seed", range(4))
def test_h_reqs_tables_per_goal_set_equal_the_tables_per_object_and_ask_the_deadline(seed: int) -> None:
    """Tests that the ways from every site to each object's allowed sites, now one table per distinct set (999
    customers of one depot share one: per object it took seconds at 1 000 sites), equal the table of each object,
    and that building them stops at a deadline already past."""
    inst = _goal_sets_instance(seed)
    req = heuristic.site_requirements(inst)
    assert len(set(req.allowed.values())) > 1
    got = heuristic._setting(inst).to_allowed
    d = inst.dist
    assert got == {o: tuple(min(d[x][a] for a in sites) for x in range(inst.n_sites)) for o, sites in req.allowed.items()}
    with active(Deadline(None, stop=lambda: True)), pytest.raises(DeadlineReached):
        heuristic._setting(inst)


def _symmetric_by_entries(d: list[list[float]]) -> bool:
    """The symmetric-roads premise entry by entry, as it was written before numpy."""
    n = len(d)
    finite = all(math.isfinite(v) for row in d for v in row)
    return finite and all(math.isclose(d[i][j], d[j][i], rel_tol=1e-9, abs_tol=1e-9) for i in range(n) for j in range(i))


@pytest.mark.parametrize("seed", range(30))
def test_the_symmetric_roads_premise_in_numpy_equals_it_entry_by_entry(monkeypatch: pytest.MonkeyPatch, seed: int) -> None:
    """Tests that the symmetric-roads premise, in numpy from :data:`~mocct_smt.bounds.premises.NUMPY_SITES` sites on
    (a million entries in Python took seconds at 1 000 sites), says what ``math.isclose`` said entry by entry: on
    symmetric matrices, ones off by a little more or less than the tolerance (relative and absolute), and with an
    infinite entry."""
    monkeypatch.setattr(premises, "NUMPY_SITES", 1)
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 8))
    m = rng.uniform(0, 10.0 ** rng.integers(-12, 6), size=(n, n))
    m = (m + m.T) / 2
    np.fill_diagonal(m, 0.0)
    i, j = (int(v) for v in rng.integers(0, n, size=2))
    change = int(rng.integers(0, 4))
    if change == 1:
        m[i, j] += m[i, j] * float(rng.choice([0.5e-9, 2e-9]))
    elif change == 2:
        m[i, j] += float(rng.choice([0.5e-9, 2e-9]))
    elif change == 3:
        m[i, j] = math.inf
    d = m.tolist()

    class Dist:
        dist = d

    assert premises._symmetric_roads(Dist()) is _symmetric_by_entries(d)  # type: ignore[arg-type]
