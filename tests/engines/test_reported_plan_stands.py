"""A plan an engine has reported stands: a limit reached right after the report never loses it.

Whatever an engine does after it reported an incumbent (choosing its next
phase, building a bound, starting helpers), a limit reached there must end
the solve with that plan or a better one, ``feasible`` (or ``optimal``),
never ``unknown``. The clock stands still until the first report and then
jumps past the limit, so the limit passes at the first place the engine asks
the deadline after reporting: every such place, for every engine, on
instances of each shape (auto lost its first plan this way when the limit
passed while it chose its race).
"""

from __future__ import annotations

import pytest

from mocct_smt import Instance
from mocct_smt.api import solve
from mocct_smt.engines import engine_names
from mocct_smt.engines.base import ProgressEvent
from mocct_smt.generate import cooperative_instance, generate_instance
from mocct_smt.plan import Status
from mocct_smt.validate import validate_steps

ENGINES = [e for e in engine_names() if not e.startswith("pddl:")]

#: Figure 5's setting small and larger (2 and 3 robots), and a cooperative lab instance (heavy objects, pairs).
SHAPES = {
    "fig5-n5-m2": lambda: generate_instance(5, 2, 1),
    "fig5-n9-m3": lambda: generate_instance(9, 3, 2, combine="sum"),
    "coop-n16-m3": lambda: cooperative_instance(16, 3, 0),
}


class ReportClock:
    """The deadlines' clock: still until the first reported plan (or, for an engine that reports none, the
    :data:`READS_BEFORE_JUMP`-th reading), then far past every limit."""

    def __init__(self) -> None:
        self.t, self.reads = 1000.0, 0

    def __call__(self) -> float:
        self.reads += 1
        if self.reads == READS_BEFORE_JUMP:
            self.jump()
        return self.t

    def jump(self) -> None:
        if self.t < 1e6:
            self.t += 1e6


#: Readings of the clock after which it jumps anyway (an engine that never reports stops there).
READS_BEFORE_JUMP = 2_000


@pytest.mark.parametrize("shape", sorted(SHAPES))
@pytest.mark.parametrize("engine", ENGINES)
def test_a_limit_right_after_the_first_reported_plan_keeps_it(
    engine: str, shape: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that an engine stopped by the limit just after reporting a plan returns a plan at most as costly."""
    from mocct_smt import deadline

    clock = ReportClock()
    monkeypatch.setattr(deadline, "clock", clock)
    inst = Instance.from_dict(SHAPES[shape]())
    reported: list[float] = []

    def limit_passes_at_the_first_plan(event: ProgressEvent) -> None:
        if event.incumbent is not None and not reported:
            reported.append(event.incumbent)
            clock.jump()

    res = solve(inst, engine, time_limit=5, progress=limit_passes_at_the_first_plan)
    if res.steps is not None:
        assert validate_steps(inst, res.steps).cost == pytest.approx(res.cost)
    if reported:
        assert res.status in (Status.FEASIBLE, Status.OPTIMAL), (engine, res.status, res.stats)
        assert res.steps is not None and res.cost is not None
        assert res.cost <= reported[0] + 1e-6
    else:  # no report before the clock jumped: the limit stopped it, or it finished
        assert res.status is not Status.INFEASIBLE
