"""Tests of the earliest-step order (``Encoding(earliest=True)``): it removes reorderings, never the optimum."""

from __future__ import annotations

import pytest
import z3

from mocct_smt import Instance, solve
from mocct_smt.encode.smtlib import export_smtlib
from mocct_smt.generate import fuzz_instance, generate_instance
from mocct_smt.plan import Status

STATIC = {"bounds": "static", "dive_seconds": 0, "close_gap": False}


def _leave_then_arrive(combine: str) -> Instance:
    """``q`` must arrive at ``p``'s site after ``p`` has left it: an action that must wait for a source to empty."""
    return Instance.from_dict(
        {
            "mode": "single-only",
            "combine": combine,
            "goals": [{"id": "G1", "at": [0, 0]}],
            "robots": [{"id": "ra", "at": "p"}, {"id": "rb", "at": "q"}],
            "objects": [{"id": "p", "at": [100, 0]}, {"id": "q", "at": [200, 0]}],
            "goal": "at(p, G1) & at(q, p)",
        },
        source="<leave-then-arrive>",
    )


def _answer(text: str) -> str:
    s = z3.Solver()
    s.from_string(text)
    return str(s.check())


@pytest.mark.parametrize("combine", ["max", "sum"])
def test_an_action_waits_for_its_destination_to_empty(combine: str) -> None:
    """Tests that a destination emptied by the step before does not count as free (the plan of cost 200 is kept)."""
    inst = _leave_then_arrive(combine)
    exact = solve(inst, "exact")
    assert exact.status is Status.OPTIMAL and exact.cost == pytest.approx(200.0)
    res = solve(inst, "smt", **STATIC)
    assert res.status is Status.OPTIMAL and res.cost == pytest.approx(exact.cost)
    k = int(res.stats["scaled_cost"])
    assert _answer(export_smtlib(inst, 2, k - 1)) == "unsat"
    assert _answer(export_smtlib(inst, 2, k)) == "sat"


def _cases() -> list[Instance]:
    out = [fuzz_instance(i) for i in range(24)]
    for combine in ("max", "sum"):
        for mode in ("both", "single-only", "pair-only"):
            out.append(Instance.from_dict(generate_instance(4, 2, 1, combine=combine, mode=mode)))
    return out


@pytest.mark.parametrize("mode", ["static", "both"])
@pytest.mark.parametrize("inst", _cases(), ids=lambda i: i.name)
def test_static_smt_keeps_the_optimum(inst: Instance, mode: str) -> None:
    """Tests that smt with the static bounds and the earliest order (alone, or with the propagator) proves astar's optimum.

    Or its infeasibility. ``both`` also puts the earliest order beside the
    propagator's merge cut: the plans both keep include an optimal one.
    """
    astar = solve(inst, "astar")
    res = solve(inst, "smt", **{**STATIC, "bounds": mode})
    assert res.stats["bounds"] == mode
    assert res.status is astar.status
    if astar.cost is not None:
        assert res.cost == pytest.approx(astar.cost, rel=1e-6, abs=1e-4)


def test_a_partner_left_by_a_split_may_wait() -> None:
    """Tests that a robot whose partner split off in the step before may act after it (it pays no split then).

    Under ``sum`` the optimum tows one object per step, each with its own
    robot (250 with the split, then 200); in one step both robots would pay
    the split (250 + 250), and one robot towing both pays the way between.
    """
    inst = Instance.from_dict(
        {
            "combine": "sum",
            "costs": {"split": 50},
            "goals": [{"id": "G1", "at": [0, 0]}, {"id": "G2", "at": [0, 200]}, {"id": "G3", "at": [-200, 0]}],
            "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
            "pairs": [["r1", "r2"]],
            "objects": [{"id": "o1", "at": [0, 100]}, {"id": "o2", "at": [-100, 0]}],
            "goal": "at(o1, G2) & at(o2, G3)",
        },
        source="<split-then-wait>",
    )
    exact = solve(inst, "exact")
    assert exact.status is Status.OPTIMAL and exact.cost == pytest.approx(450.0)
    res = solve(inst, "smt", **STATIC)
    assert res.status is Status.OPTIMAL and res.cost == pytest.approx(450.0)
