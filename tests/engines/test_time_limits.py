"""Tests that the search engines stop at --time-limit even inside one long expansion."""

from __future__ import annotations

import pytest

from mocct_smt import Status, load_instance, solve

from ..conftest import DOMAINS


@pytest.mark.parametrize("engine", ["exact", "astar"])
def test_time_limit_stops_inside_one_expansion(engine: str) -> None:
    """Tests that on F3 (4 robots, 9 objects: enumerating the root alone outlasts the limit; checked only between expansions, a 20 s limit once ran 35 s) a 0.5 s limit ends the search within seconds, honestly reported as stopped."""
    inst = load_instance(DOMAINS / "paper" / "f3.yaml")
    result = solve(inst, engine, time_limit=0.5)
    assert result.status in (Status.UNKNOWN, Status.FEASIBLE)
    assert result.stats["stopped"] == "time limit"
    assert result.stats["time_s"] < 5.0
