"""Tests of the encoding's static bounds: implied constraints that leave every answer unchanged.

Two checks, on the seeded random small instances shared by the engine tests
(every mode, both combines, the goal forms F1, F2, F3): the exported question
has the same answer with and without the bounds, for z3 and cvc5, one unit
below the scaled optimum (``unsat``) and at it (``sat``); and every plan of
the step model, with the encoding's tight costs, satisfies every bound.
"""

from __future__ import annotations

import random
import subprocess
import sys
from pathlib import Path

import pytest
import z3

from mocct_smt import Instance, solve
from mocct_smt.cli import main
from mocct_smt.encode import Encoding, Z3Terms
from mocct_smt.encode.recheck import check_cvc5
from mocct_smt.encode.smtlib import export_smtlib
from mocct_smt.generate import generate_instance
from mocct_smt.plan import Status
from mocct_smt.steps import Step, apply_step, initial_state, is_goal, successors
from tests.conftest import SPEC_EXAMPLES
from tests.engines._random import random_instance

SEEDS = range(12)


def _z3(text: str) -> str:
    s = z3.Solver()
    s.from_string(text)
    return str(s.check())


def _answers(text: str) -> tuple[str, str]:
    return _z3(text), check_cvc5(text)


@pytest.mark.parametrize("i", SEEDS)
def test_same_answers_with_and_without_bounds(i: int) -> None:
    """Tests that z3 and cvc5 answer the question at K - 1 (unsat) and K (sat) alike with and without the bounds.

    ``K`` is the encoding's scaled optimum, z3's own proof without bounds,
    checked against the optimum of the ``exact`` engine.
    """
    inst = random_instance(i)
    exact = solve(inst, "exact")
    res = solve(inst, "smt", bounds="none", dive_seconds=0, close_gap=False)
    assert res.status is exact.status
    if exact.status is Status.INFEASIBLE:
        for bounds in ("static", "none"):
            assert _answers(export_smtlib(inst, inst.horizon, bounds=bounds)) == ("unsat", "unsat")
        return
    assert exact.status is Status.OPTIMAL and exact.cost is not None
    k = int(res.stats["scaled_cost"])
    assert abs(k / 10**6 - exact.cost) <= res.stats["rounding_slack"] + 1e-6
    if k == 0:
        return  # the initial state is a goal state: nothing below
    for bounds in ("static", "none"):
        assert _answers(export_smtlib(inst, inst.horizon, k - 1, bounds=bounds)) == ("unsat", "unsat"), bounds
        assert _answers(export_smtlib(inst, inst.horizon, k, bounds=bounds)) == ("sat", "sat"), bounds


def _plans(inst: Instance, limit: int, seed: int) -> list[tuple[Step, ...]]:
    """Goal-reaching plans of the step model within the horizon (every step to each next state), a seeded sample."""
    out: list[tuple[Step, ...]] = []

    def walk(state: object, plan: tuple[Step, ...]) -> None:
        if is_goal(inst, state):  # type: ignore[arg-type]
            out.append(plan)
        if len(plan) == inst.horizon:
            return
        steps: list[Step] = []
        successors(inst, state, every_step=lambda _s, _c, step: steps.append(step))  # type: ignore[arg-type]
        for step in steps:
            walk(apply_step(state, step), (*plan, step))  # type: ignore[arg-type]

    walk(initial_state(inst), ())
    rng = random.Random(seed)
    return out if len(out) <= limit else rng.sample(out, limit)


@pytest.mark.parametrize("i", SEEDS)
def test_every_plan_satisfies_the_bounds(i: int) -> None:
    """Tests that every plan of a random small instance, at its tight scaled cost, satisfies the static bounds."""
    inst = random_instance(i)
    ctx = z3.Context()
    terms = Z3Terms(ctx)
    enc = Encoding(inst, terms, symmetry=False, cost_to_go=False, static_bounds=True)
    for _ in range(inst.horizon):
        enc.add_step()
    lit = enc.goal_literal()
    solver = z3.Solver(ctx=ctx)
    for f in enc.take_new():
        terms.assert_into(solver, f)
    index = {enc.operation(i): i for i in range(len(enc.actions))}
    plans = _plans(inst, 60, i)
    assert plans or solve(inst, "exact").status is Status.INFEASIBLE
    for plan in plans:
        fixed = [lit, enc.total() <= enc.scaled_cost(plan)]
        for t, sv in enumerate(enc.steps):
            chosen = {index[op] for op in plan[t]} if t < len(plan) else set()
            assert chosen <= set(sv.acts)
            fixed += [v if a in chosen else z3.Not(v) for a, v in sv.acts.items()]
        assert solver.check(*fixed) == z3.sat, plan


def test_static_bounds_state_something() -> None:
    """Tests that on a Figure 5 instance the bounds raise the first step's bound on the remaining cost above zero."""
    inst = Instance.from_dict(generate_instance(4, 2, 0))
    text = export_smtlib(inst, inst.horizon, 0)
    assert "rem_4_0" in text and "ap_1_" in text
    assert _z3(text) == "unsat"
    assert "rem_" not in export_smtlib(inst, inst.horizon, 0, bounds="none")


def test_static_smt_imports_no_heuristic() -> None:
    """Tests that smt with bounds="static" proves an optimum without importing a search heuristic or the propagator."""
    code = (
        "import sys\n"
        "from mocct_smt import Instance, solve\n"
        "from mocct_smt.generate import generate_instance\n"
        "inst = Instance.from_dict(generate_instance(4, 2, 1))\n"
        "r = solve(inst, 'smt', bounds='static', dive_seconds=0, close_gap=False)\n"
        "assert r.status.value == 'optimal' and r.stats['proof'] == 'search' and r.stats['bounds'] == 'static'\n"
        # the goal's site requirements are read by the API for every engine (a goal with no goal
        # state is infeasible at once): a reading of the goal, not a search heuristic
        "goal_reading = {'mocct_smt.bounds', 'mocct_smt.bounds.requirements', 'mocct_smt.bounds.premises',\n"
        "                'mocct_smt.bounds.catalog'}\n"
        "bad = [m for m in sys.modules if m.startswith(('mocct_smt.bounds', 'mocct_smt.engines.astar',\n"
        "       'mocct_smt.engines.smt_bounds'))\n"
        "       and m not in goal_reading]\n"
        "print(r.cost, bad)\n"
        "assert not bad, bad\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    astar = solve(Instance.from_dict(generate_instance(4, 2, 1)), "astar")
    assert astar.cost is not None and abs(float(proc.stdout.split()[0]) - astar.cost) < 1e-6


def test_export_smt_bounds_flag(tmp_path: Path) -> None:
    """Tests that export-smt states the bounds by default and leaves them out with --bounds none."""
    out = tmp_path / "e.smt2"
    path = SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"
    for flag, present in (([], True), (["--bounds", "none"], False), (["--bounds", "static"], True)):
        assert main(["export-smt", str(path), "--horizon", "2", "--bound", "642.65", "-o", str(out), *flag]) == 0
        text = out.read_text()
        assert ("rem_2_0" in text) is present
        assert check_cvc5(text) == "unsat"


def test_group_bound_prices_the_start_near_the_optimum() -> None:
    """Tests that with the delivery groups' bound the start alone proves 80 % of a Figure 5 optimum, and without it not.

    The bounds are stated under a fresh literal instead of the goal's, so
    only they stand between the total and 0 (idling is allowed): at state 0
    each is a constant bound on the total. The other static bounds reach
    58–64 % there.
    """
    inst = Instance.from_dict(generate_instance(5, 2, 0))
    astar = solve(inst, "astar")
    assert astar.status is Status.OPTIMAL and astar.cost is not None
    below = int(0.8 * astar.cost * 10**6)
    for groups, answer in ((True, "unsat"), (False, "sat")):
        ctx = z3.Context()
        terms = Z3Terms(ctx)
        enc = Encoding(inst, terms, symmetry=False, cost_to_go=False, static_bounds=True, group_bound=groups)
        for _ in range(inst.horizon):
            enc.add_step()
        lit = terms.bool_var("bounds_on")
        enc.remaining_bounds(lit)
        solver = z3.Solver(ctx=ctx)
        for f in enc.take_new():
            terms.assert_into(solver, f)
        assert str(solver.check(lit, enc.total() <= below)) == answer, groups
