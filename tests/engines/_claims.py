"""What a result cut by a count of expansions or a time limit may claim, against a proven answer."""

from __future__ import annotations

import math

import pytest

from mocct_smt import Instance, SolveResult, Status, validate_steps


def assert_claims_no_more_than_proven(inst: Instance, got: SolveResult, ref: SolveResult) -> None:
    """``got`` agrees with ``ref``'s proven answer where it finished, and otherwise (stopped by a count or a
    limit, whichever cut it) claims no more than it proved: a valid plan no cheaper, a lower bound no higher.

    A test whose solve has a limit asserts this, which holds wherever the limit cut, instead of depending on
    the clock (a loaded machine cuts sooner)."""
    if got.status in (Status.OPTIMAL, Status.INFEASIBLE):
        assert got.status is ref.status, (got.status, ref.status)
        if ref.cost is not None:
            assert got.cost is not None and math.isclose(got.cost, ref.cost, rel_tol=1e-6, abs_tol=1e-6)
        return
    assert got.status in (Status.FEASIBLE, Status.UNKNOWN), got.status
    assert got.stats["stopped"] in ("node limit", "time limit"), got.stats
    if got.steps is not None:
        assert ref.cost is not None and got.cost is not None and got.cost >= ref.cost * (1 - 1e-9) - 1e-9
        assert validate_steps(inst, got.steps).cost == pytest.approx(got.cost, rel=1e-9)
    if got.lower_bound is not None and ref.cost is not None:
        assert got.lower_bound <= ref.cost * (1 + 1e-9) + 1e-9
