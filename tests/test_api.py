"""The Python API's shared core (mocct_smt/api.py): what every engine gets before it runs."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt import solve
from mocct_smt.api import no_goal_state
from mocct_smt.generate import generate_instance
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from tests.engines._random import random_instance

#: Every engine of this project (the pddl engines hand the goal to an outside planner, and get the same core).
ENGINES = ("exact", "astar", "smt", "basic", "ons", "lns", "auto")

#: Goals with no goal state: false outright, an atom and its negation, an object at two sites at once.
FALSE_GOALS = ("false", "at(o1, G1) & !at(o1, G1)", "at(o1, G1) & at(o1, o2)", "exists o. false")


def _with_goal(data: dict, goal: str) -> Instance:
    return Instance.from_dict({**data, "goal": goal})


@pytest.mark.parametrize("goal", FALSE_GOALS)
@pytest.mark.parametrize("engine", ENGINES)
def test_every_engine_proves_a_false_goal_infeasible_at_once(engine: str, goal: str) -> None:
    """Tests that a goal no state satisfies is 'infeasible' (a proof) from every engine, at once, not 'unknown' at the limit."""
    inst = _with_goal(generate_instance(8, 2, 0), goal)
    got = solve(inst, engine, time_limit=60)
    assert got.status is Status.INFEASIBLE, (engine, goal, got.status)
    assert got.stats["proof"] == "no goal state"
    assert got.steps is None and got.lower_bound is None
    assert "stopped" not in got.stats
    if engine == "auto":
        assert got.stats["proved_by"] == "no goal state"


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    i=st.integers(0, 10_000), engine=st.sampled_from(ENGINES), goal=st.sampled_from(FALSE_GOALS),
    mode=st.sampled_from(["both", "single-only", "pair-only"]), combine=st.sampled_from(["max", "sum"]),
)
def test_false_goals_on_random_instances(i: int, engine: str, goal: str, mode: str, combine: str) -> None:
    """Tests, on random instances of every mode and combine, that a false goal is infeasible for every engine."""
    robots = 2 * (1 + i % 2) if mode == "pair-only" else 1 + i % 3  # pair-only: every robot in a pair
    data = generate_instance(2 + i % 4, robots, i, mode=mode, combine=combine)
    assert solve(_with_goal(data, goal), engine, time_limit=60).status is Status.INFEASIBLE


@pytest.mark.parametrize("i", range(0, 36, 5))
def test_the_check_never_refuses_a_goal_with_a_plan(i: int) -> None:
    """Tests soundness: where exact finds a plan (or the goal holds at the start), the core does not call the goal impossible."""
    inst = random_instance(i)
    ref = solve(inst, "exact", time_limit=60)
    assert ref.steps is not None, i
    assert not no_goal_state(inst)


def test_a_goal_that_holds_somewhere_is_not_refused() -> None:
    """Tests that an ordinary goal, and one that is false only within the horizon, are left to the engine."""
    inst = Instance.from_dict(generate_instance(3, 2, 0))
    assert not no_goal_state(inst)
    short = Instance.from_dict({**generate_instance(3, 2, 0), "horizon": 1, "mode": "single-only"})
    assert not no_goal_state(short)  # infeasible within one step, maybe: the engine proves that, not the core


#: Every registered engine, the pddl planners included.
def _registered() -> tuple[str, ...]:
    from mocct_smt.engines import engine_names

    return tuple(engine_names())


#: (instance, time limit): one whose limit runs out before any search (a microsecond, which always passes), and one
#: every engine runs to its end on (the heuristic engines and the satisficing planners then end without a proof).
STOP_CASES = (("paper/fig1.yaml", 1e-6), ("paper/fig1.yaml", 60.0), ("tiny/two-solos-sum.yaml", 60.0))


@pytest.mark.parametrize(("path", "limit"), STOP_CASES, ids=[f"{p}@{t:g}s" for p, t in STOP_CASES])
@pytest.mark.parametrize("engine", _registered())
def test_every_result_without_a_proof_says_why_it_stopped(engine: str, path: str, limit: float) -> None:
    """Tests that every engine's result that is neither optimal nor infeasible has stats.stopped (issue 34, item 5):
    at a limit that ran out before the search (ons, lns and auto once said nothing there) and at its own end."""
    from mocct_smt.errors import EngineUnavailableError
    from mocct_smt.loader import load_instance

    from .conftest import DOMAINS

    if engine.startswith("pddl:") and limit > 1:
        path = "tiny/two-solos-sum.yaml"  # the planners' proofs take minutes on fig1
    inst = load_instance(DOMAINS / path)
    try:
        got = solve(inst, engine, time_limit=limit)
    except EngineUnavailableError as exc:
        pytest.skip(str(exc))
    if got.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        assert got.stats.get("stopped"), (engine, got.status, dict(got.stats))
    if limit < 1 and got.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        assert got.stats["stopped"] == "time limit", (engine, dict(got.stats))


@pytest.mark.parametrize(
    ("status", "stats", "limit", "ran", "why"),
    [
        (Status.FEASIBLE, {}, None, 5.0, "finished"),
        (Status.UNKNOWN, {}, 2.0, 1.0, "finished"),
        (Status.UNKNOWN, {}, 2.0, 2.0, "time limit"),
        (Status.FEASIBLE, {"stopped": "memory limit"}, 2.0, 3.0, "memory limit"),
        (Status.OPTIMAL, {}, 2.0, 3.0, None),
        (Status.INFEASIBLE, {}, None, 3.0, None),
    ],
)
def test_a_result_says_why_from_what_the_solve_knows(
    status: Status, stats: dict, limit: float | None, ran: float, why: str | None
) -> None:
    """Tests the rule behind item 5 without a clock: an engine's own reason stands; else the time limit it ran to, else
    'finished'; a proof needs no reason."""
    from mocct_smt.api import _said_why
    from mocct_smt.plan import SolveResult

    steps = None if status in (Status.UNKNOWN, Status.INFEASIBLE) else ()
    cost = None if steps is None else 0.0
    lower = 0.0 if status is Status.OPTIMAL else None
    res = SolveResult(status, steps, cost, lower, "toy", 1, stats)
    assert _said_why(res, limit, ran).stats.get("stopped") == why


def test_the_gap_is_of_the_best_numbers_of_every_phase() -> None:
    """Tests that the gap is measured on the best incumbent and the best lower bound of all events, not of one event
    alone: auto's first plan (an incumbent) and astar's f-bound (a lower bound) meet the gap together (item 4)."""
    from mocct_smt.api import _GapWatch
    from mocct_smt.engines.base import ProgressEvent

    seen: list[ProgressEvent] = []
    watch = _GapWatch(0.5, seen.append)
    watch.progress(ProgressEvent("auto", incumbent=433.2))
    watch.progress(ProgressEvent("astar", None, 200.0))
    assert not watch.reached.is_set()  # 53.8 %
    watch.progress(ProgressEvent("astar", None, 219.1))
    assert watch.reached.is_set()  # 49.4 %
    assert len(seen) == 3  # every event is passed on


#: The engines whose results carry a lower bound (their capabilities): the gap applies to them.
def _gap_engines() -> tuple[str, ...]:
    from mocct_smt.engines import ENGINE_SPECS

    return tuple(n for n in _registered() if ENGINE_SPECS[n].capabilities.lower_bounds)


GAP_ENGINES = _gap_engines()


@pytest.mark.parametrize("engine", GAP_ENGINES)
def test_every_engine_stops_at_the_gap(engine: str) -> None:
    """Tests that every engine with lower bounds, auto across its phases, stops once its best plan and bound meet
    --gap, with stopped: gap (auto went on to prove f3 at 38 s with a 49 % gap at 1.2 s; item 4). exact's first plans
    come late on f3 (minutes): it runs on fig1."""
    from mocct_smt.loader import load_instance

    from .conftest import DOMAINS

    inst = load_instance(DOMAINS / "paper" / ("fig1.yaml" if engine == "exact" else "f3.yaml"))
    got = solve(inst, engine, time_limit=600, gap=0.9)
    assert got.status is Status.FEASIBLE and got.stats["stopped"] == "gap", (got.status, dict(got.stats))
    assert got.cost is not None and got.lower_bound is not None
    assert (got.cost - got.lower_bound) / got.cost <= 0.9
