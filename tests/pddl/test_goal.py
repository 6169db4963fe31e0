"""Tests of the goal walker: the compiled PDDL goal holds exactly where the goal does."""

from __future__ import annotations

import itertools
from decimal import Decimal
from typing import Any

import pytest

from mocct_smt import Instance
from mocct_smt.generate import F1, generate_instance
from mocct_smt.pddl import GroundingCapError, build_task
from mocct_smt.pddl.errors import GoalFalseError
from mocct_smt.pddl.goal import MAX_COMPARISON_ATOMS

GOALS = [
    F1,
    "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2",
    "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2) - 1",
    "mass(G1) >= 2 | !(exists o. yellow(o) & at(o, G2))",
    "2 * num(G1) - count(o. at(o, G2)) != 1 -> at(o1, G3)",
]


def _inst(goal: str) -> Instance:
    data = generate_instance(3, 1, seed=3, goals=3, goal_at="random", mode="single-only", goal=goal, tags=["pink", "yellow"])
    data["objects"][0]["mass"] = 2
    data["capacity"] = {"solo": 2, "pair": 4}
    return Instance.from_dict(data)


def _truth(task: Any, obj_site: tuple[int, ...]) -> bool:
    """The compiled goal with every fluent replaced by its value in the state."""
    inst, em = task.inst, task.env.expression_manager
    problem = task.problem
    f_in = problem.fluent("in")
    subst: dict[Any, Any] = {}
    items = [problem.object(task.names.name("object", i)) for i in range(inst.n_objects)]
    sites = [problem.object(task.names.name("site", s)) for s in range(inst.n_sites)]
    for i in range(inst.n_objects):
        for s in range(inst.n_sites):
            subst[f_in(items[i], sites[s])] = em.Bool(obj_site[i] == s)
    if task.numeric:
        for s in range(inst.n_sites):
            here = [i for i in range(inst.n_objects) if obj_site[i] == s]
            subst[problem.fluent("num")(sites[s])] = em.Int(len(here))
            subst[problem.fluent("mass")(sites[s])] = em.Real(
                sum((inst.objects[i].exact_mass for i in here), __import__("fractions").Fraction(0))
            )
    (goal,) = problem.goals
    value = task.env.simplifier.simplify(goal.substitute(subst))
    assert value.is_bool_constant()
    return bool(value.bool_constant_value())


@pytest.mark.parametrize("numeric", [False, True], ids=["classical", "numeric"])
@pytest.mark.parametrize("goal", GOALS)
def test_compiled_goal_agrees_with_the_goal_on_every_state(goal: str, numeric: bool) -> None:
    """Tests that the PDDL goal and the goal evaluator agree on every placement of the objects."""
    inst = _inst(goal)
    task = build_task(inst, numeric=numeric)
    bundle = inst.bundle_sites
    seen = {True: 0, False: 0}
    for obj_site in itertools.product(bundle, repeat=inst.n_objects):
        want = bool(inst.goal_test(obj_site))
        assert _truth(task, obj_site) == want, obj_site
        seen[want] += 1
    assert seen[True] and seen[False]  # the goal is neither valid nor unsatisfiable here


def test_comparison_over_too_many_atoms_names_the_comparison() -> None:
    """Tests that a num comparison over more objects than the cap is refused with its text (classical only)."""
    n = MAX_COMPARISON_ATOMS + 1
    data = generate_instance(n, 1, seed=0, mode="single-only", goal="num(G1) >= 2")
    inst = Instance.from_dict(data)
    with pytest.raises(GroundingCapError) as err:
        build_task(inst)
    msg = str(err.value)
    assert f"'num(G1) >= 2' (classical variant) over {n} truth-valued terms" in msg
    assert "--numeric keeps num and mass as fluents" in msg
    # the numeric variant keeps num(G1) as a fluent and needs no enumeration
    build_task(inst, numeric=True)


@pytest.mark.parametrize("numeric", [False, True], ids=["classical", "numeric"])
def test_mass_comparisons_are_exact(numeric: bool) -> None:
    """Tests that a mass sum 1e-10 short of the goal's integer does not reach it (no float tolerance).

    Three objects of mass 0.3333333333 weigh 0.9999999999 < 1 together; a
    float comparison with a tolerance (as the walker once had) calls that 1.
    """
    data = generate_instance(3, 1, seed=3, goals=1, mode="single-only", goal="mass(G1) >= 1")
    for o in data["objects"]:
        o["mass"] = Decimal("0.3333333333")
    data["objects"][0]["mass"] = Decimal("0.3333333334")  # with it, the three weigh exactly 1
    inst = Instance.from_dict(data)
    task = build_task(inst, numeric=numeric)
    g1 = inst.site_index["G1"]
    for obj_site in itertools.product(inst.bundle_sites, repeat=inst.n_objects):
        assert _truth(task, obj_site) == bool(inst.goal_test(obj_site)), obj_site
    assert _truth(task, (g1, g1, g1))
    data["objects"][0]["mass"] = Decimal("0.3333333333")
    inst = Instance.from_dict(data)
    if numeric:  # mass stays a fluent: false in the one state that comes closest
        assert not _truth(build_task(inst, numeric=True), (g1, g1, g1))
    else:  # no state reaches 1: the goal simplifies to false, a proof of infeasibility
        with pytest.raises(GoalFalseError):
            build_task(inst)
