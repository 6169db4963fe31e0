"""The time limit as a class: every engine, instance sizes from small to large, limits of 1-5 s.

Each solve must come back with an honest status (a plan always exists here,
so never ``infeasible``), a plan that validates, and within a generous bound
of its limit by the engine's own clock (``stats["time_s"]`` ≤ 3 × limit +
10 s: the machine may be loaded; the precise
"within max(1 s, 5 %)" is measured by ``bench/time_limits.py``). The full
matrix is ``slow`` (``--runslow``); three quick representatives run by default.
"""

from __future__ import annotations

import math

import pytest

from mocct_smt import Instance, Status, solve, validate_steps
from mocct_smt.generate import generate_instance

from ._random import routing_instance

ENGINES = ("exact", "astar", "smt", "basic", "ons", "lns", "auto")
#: (objects, robots) of generate, and the routing shapes (customers, robots)
SIZES = (("gen", 10, 1), ("gen", 30, 3), ("gen", 100, 6), ("gen", 400, 10), ("routing", 20, 1), ("routing", 20, 2))


def _instance(kind: str, n: int, m: int) -> Instance:
    if kind == "routing":
        return routing_instance(n, m)
    return Instance.from_dict(generate_instance(n, m, 0))


def _check(engine: str, inst: Instance, limit: float) -> None:
    res = solve(inst, engine, time_limit=limit)
    took = res.stats["time_s"]
    assert took <= 3 * limit + 10, f"{engine}: {took:.1f} s for a {limit} s limit"
    assert res.status in (Status.OPTIMAL, Status.FEASIBLE, Status.UNKNOWN), res.status
    if res.status in (Status.FEASIBLE, Status.UNKNOWN):
        assert res.stats.get("stopped"), f"{engine}: a {res.status.value} result that does not say why it stopped"
    if res.status is Status.UNKNOWN:
        assert res.steps is None
    else:
        assert res.steps is not None and res.cost is not None
        assert math.isclose(validate_steps(inst, res.steps).cost, res.cost, rel_tol=1e-9, abs_tol=1e-9)
    if res.status is Status.OPTIMAL:
        assert res.lower_bound is not None and res.cost is not None
        assert math.isclose(res.lower_bound, res.cost, rel_tol=1e-9, abs_tol=1e-9)
    elif res.lower_bound is not None and res.cost is not None:
        assert res.lower_bound <= res.cost + 1e-9


@pytest.mark.parametrize(
    ("engine", "size"),
    [("astar", ("routing", 20, 1)), ("smt", ("gen", 100, 10)), ("exact", ("gen", 30, 3))],
)
def test_quick_representatives_end_near_their_limit(engine: str, size: tuple[str, int, int]) -> None:
    """Tests that the three cases that once ran far past their limit (the exponential walk bound at the root, smt's encoding of 100 x 10, a large first expansion) end near a 1 s limit with an honest status and a valid plan if any."""
    _check(engine, _instance(*size), 1.0)


@pytest.mark.slow
@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}-{s[1]}x{s[2]}")
@pytest.mark.parametrize("engine", ENGINES)
def test_every_engine_at_every_size_ends_near_its_limit(engine: str, size: tuple[str, int, int]) -> None:
    """Tests that every engine, on instances from 10 objects and 1 robot to 400 objects and 10 robots and on routing-shaped ones, ends near a 2 s limit with an honest status and a valid plan if any."""
    _check(engine, _instance(*size), 2.0)


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
def test_a_five_second_limit_on_a_large_instance(engine: str) -> None:
    """Tests the same at 5 s on 400 objects and 6 robots (astar and auto once took 35 s there)."""
    _check(engine, _instance("gen", 400, 6), 5.0)
