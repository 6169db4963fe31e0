"""Tests of the goal walker: the compiled PDDL goal holds exactly where the goal does."""

from __future__ import annotations

import itertools
from typing import Any

import pytest

from mocct_smt import Instance
from mocct_smt.generate import F1, generate_instance
from mocct_smt.pddl import GroundingCapError, build_task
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
                __import__("fractions").Fraction(sum(inst.objects[i].mass for i in here))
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
