"""Every engine keeps ``--time-limit`` at the sizes of the lab family, on a fake clock (no test depends on real time).

The deadlines' clock (:data:`mocct_smt.deadline.clock`) is replaced by a
clock that moves on by a fixed tick each time it is read. An engine's time
then passes only as it asks the clock, so what these tests check is the
arithmetic of its budgets: that every phase takes its share of what is left
and no phase starts the limit over, and that the engine stops, with its best
plan, once the clock says the time is up (within max(1 s, 5 %) of the
limit, as the SPEC allows). How often an engine asks the clock in real time
is measured by ``bench/cooperative.py`` (``solve_s`` against the limit).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from mocct_smt import Status, load_instance, solve, validate_steps
from mocct_smt import deadline as deadline_module
from mocct_smt.deadline import Deadline, now

ROOT = Path(__file__).resolve().parents[2]
COOP = ROOT / "domains" / "cooperative"


class FakeClock:
    """A clock that starts at 1000 and moves on by ``tick`` seconds each time it is read."""

    def __init__(self, tick: float) -> None:
        self.t, self.tick, self.reads = 1000.0, tick, 0

    def __call__(self) -> float:
        self.t += self.tick
        self.reads += 1
        return self.t


@pytest.fixture
def fake_clock(monkeypatch: pytest.MonkeyPatch) -> FakeClock:
    clock = FakeClock(0.02)
    monkeypatch.setattr(deadline_module, "clock", clock)
    return clock


def test_the_fake_clock_drives_every_deadline(fake_clock: FakeClock) -> None:
    """Tests that a deadline reads the replaced clock: it expires once that clock has moved past it, whatever the real time."""
    dl = Deadline.after(0.1)
    assert dl.reason() is None
    for _ in range(20):
        now()
    assert dl.reason() == "time limit"


#: engine -> extra options (auto on one core: its children would not share the fake clock).
ENGINES = {
    "trips": {},
    "ons": {},
    "basic": {},
    "lns": {},
    "astar": {},
    "exact": {},
    "auto": {"cores": 1},
}


@pytest.mark.parametrize("stem", ["coop-n25-m3-max", "fig5-n20-s3"])
@pytest.mark.parametrize("engine", sorted(ENGINES))
def test_every_engine_stops_within_the_allowance_of_its_limit(fake_clock: FakeClock, engine: str, stem: str) -> None:
    """Tests that each engine, given 10 s of the fake clock on an instance of the lab family (25 objects, 3 robots)
    and of Figure 5's setting at 20 objects, returns within max(1 s, 5 %) of the limit by that clock and, where it
    says it stopped at the time limit, not before it (so it read that clock, not another), and that any plan it
    returns is valid. (``smt`` is left out: z3 keeps its own time, in real milliseconds.)"""
    inst = load_instance(COOP / f"{stem}.yaml")
    limit = 10.0
    start = fake_clock.t
    got = solve(inst, engine, time_limit=limit, **ENGINES[engine])
    elapsed = fake_clock.t - start
    assert elapsed <= limit + max(1.0, 0.05 * limit), (engine, elapsed)
    if got.stats.get("stopped") == "time limit":
        # it stopped at the fake clock's limit, not at another clock's (auto keeps a little back for its teardown)
        assert elapsed >= 0.95 * limit, (engine, elapsed)
    assert got.status in (Status.FEASIBLE, Status.UNKNOWN, Status.OPTIMAL)
    if got.status is not Status.OPTIMAL:
        assert got.stats.get("stopped") or got.stats.get("fallback"), got.stats
    if got.steps is not None:
        validate_steps(inst, got.steps)


def test_a_search_that_never_stops_on_its_own_stops_at_the_fake_limit(fake_clock: FakeClock) -> None:
    """Tests that the trips search, with no round limit, ends when the fake clock passes its time limit (and not
    before): its rounds, and their schedules and insertions, which ask it inside, are what moves the clock (20 s:
    a thousand readings, enough for the starts and some rounds)."""
    inst = load_instance(COOP / "coop-n15-m2-sum.yaml")
    start = fake_clock.t
    got = solve(inst, "trips", time_limit=20.0, ons=False, fleet=False)
    elapsed = fake_clock.t - start
    assert 20.0 <= elapsed <= 21.0
    assert got.stats["stopped"] == "time limit" and got.stats["iterations"] > 0


@pytest.mark.parametrize("engine", sorted(ENGINES))
def test_every_engine_keeps_its_limit_without_the_solves_backstop(fake_clock: FakeClock, engine: str) -> None:
    """Tests the same of each engine called directly from the registry, without :func:`mocct_smt.solve`'s backstop
    deadline (which stops whatever runs past the limit): the engine's own budgets keep the limit."""
    from mocct_smt.engines import EngineOptions, engine_options, get_engine

    inst = load_instance(COOP / "coop-n25-m3-max.yaml")
    limit = 10.0
    start = fake_clock.t
    got = get_engine(engine)(inst, EngineOptions(Deadline.after(limit), engine_options(engine, ENGINES[engine])))
    elapsed = fake_clock.t - start
    assert elapsed <= limit + max(1.0, 0.05 * limit), (engine, elapsed)
    if got.stats.get("stopped") == "time limit":
        # auto keeps a little of the limit back for its teardown (engines/auto.py, TEARDOWN_SHARE)
        assert elapsed >= 0.95 * limit, (engine, elapsed)
