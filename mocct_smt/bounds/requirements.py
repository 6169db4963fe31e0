"""What the goal requires of where objects end, which sites it names, and when hull perimeters obey ``dist``'s triangle inequality.

Read once by the bounds that need it (:mod:`.heuristic`, :mod:`.walk`,
:mod:`.count`, :mod:`.steps_needed`, :mod:`.delivery`) and by the route view
(:mod:`mocct_smt.routing.view`).

*Requirements from the goal* (:func:`site_requirements`). The grounded goal
(:func:`mocct_smt.goals.ground`) is read, with polarity, for necessary
conditions of the form "object o ends at one of the sites ``A_o``":
``at(o, X)`` gives ``{X}``, ``!at(o, X)`` every other bundle site, a
conjunction intersects, a disjunction unites (a child that constrains nothing
makes the union unconstrained), ``->`` is ``!a | b``; comparisons, counts and
masses constrain nothing (sound: "no information"). ``false`` makes the goal
unsatisfiable (:attr:`SiteRequirements.impossible`). Each rule keeps the
condition necessary: a state where a conjunction holds satisfies every
conjunct's condition, hence their intersection; one where a disjunction holds
satisfies one disjunct's, hence the union. So every goal state puts each
constrained object at a site of its ``A_o``, which is all the bounds assume.

*Sites the goal names* (:func:`goal_named_sites`): the sites of the grounded
goal's ``at``, ``num`` and ``mass`` atoms, the destinations the paper's
planners (:mod:`mocct_smt.engines.paper`) and ``lns``'s window repairs offer
besides the goal sites.

*Hull perimeters and* ``dist`` (:func:`euclidean`). The bounds that charge a
pair's skim set through the triangle inequality (``g(S) ≥ 2·dist(a, x)`` for
``x ∈ S``) need ``dist`` to be the Euclidean distance of the coordinates the
hulls are measured in, or no skim set of two sites (no coordinates).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..deadline import check
from ..goals import Node, Op
from ..model import Instance

__all__ = ["SiteRequirements", "euclidean", "goal_named_sites", "only_at_atoms", "site_requirements"]


@dataclass(frozen=True)
class SiteRequirements:
    """Necessary conditions of a goal on where objects end.

    Attributes
    ----------
    impossible
        The goal is unsatisfiable (its necessary conditions contradict).
    allowed
        ``allowed[o]``: the sites object ``o`` may end at in any goal state;
        objects not listed are unconstrained.
    """

    impossible: bool
    allowed: dict[int, frozenset[int]]


# A condition: None = impossible; else a mapping object -> allowed sites
# (objects absent are unconstrained).
_Cond = dict[int, frozenset[int]] | None


def _and(conds: list[_Cond]) -> _Cond:
    out: dict[int, frozenset[int]] = {}
    for c in conds:
        if c is None:
            return None
        for o, sites in c.items():
            out[o] = out[o] & sites if o in out else sites
    if any(not sites for sites in out.values()):
        return None
    return out


def _or(conds: list[_Cond]) -> _Cond:
    live = [c for c in conds if c is not None]
    if not live:
        return None
    out = dict(live[0])
    for c in live[1:]:
        out = {o: out[o] | c[o] for o in out if o in c}
    return out


def site_requirements(inst: Instance) -> SiteRequirements:
    """Read the grounded goal of ``inst`` for per-object site requirements.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    SiteRequirements
        Sound necessary conditions (the module docstring's argument).
    """
    grounded = inst.grounded_goal
    universe = frozenset(inst.bundle_sites)
    obj_index = inst.object_index
    site_index = inst.site_index

    def pos(node: Node) -> _Cond:
        """Necessary conditions of ``node`` holding."""
        check()
        op = node.op
        if op is Op.TRUE:
            return {}
        if op is Op.FALSE:
            return None
        if op is Op.AT:
            return {obj_index[node.args[0].name]: frozenset({site_index[node.name]})}
        if op is Op.AND:
            return _and([pos(a) for a in node.args])
        if op is Op.OR:
            return _or([pos(a) for a in node.args])
        if op is Op.NOT:
            return neg(node.args[0])
        if op is Op.IMPLIES:
            return _or([neg(node.args[0]), pos(node.args[1])])
        return {}  # comparisons and the rest: no per-object information

    def neg(node: Node) -> _Cond:
        """Necessary conditions of ``node`` failing."""
        op = node.op
        if op is Op.TRUE:
            return None
        if op is Op.FALSE:
            return {}
        if op is Op.AT:
            return {obj_index[node.args[0].name]: universe - {site_index[node.name]}}
        if op is Op.AND:
            return _or([neg(a) for a in node.args])
        if op is Op.OR:
            return _and([neg(a) for a in node.args])
        if op is Op.NOT:
            return pos(node.args[0])
        if op is Op.IMPLIES:
            return _and([pos(node.args[0]), neg(node.args[1])])
        return {}

    cond = pos(grounded)
    if cond is None:
        return SiteRequirements(True, {})
    return SiteRequirements(False, {o: s for o, s in cond.items() if s != universe})


def goal_named_sites(inst: Instance) -> frozenset[int]:
    """The sites the grounded goal names (in ``at``, ``num`` and ``mass``)."""
    grounded = inst.grounded_goal
    out: set[int] = set()
    seen: set[int] = set()

    def walk(node: Node) -> None:
        if id(node) in seen:
            return
        seen.add(id(node))
        if node.op in (Op.AT, Op.NUM, Op.MASS):
            out.add(inst.site_index[node.name])
        for a in node.args:
            walk(a)

    walk(grounded)
    return frozenset(out)


def only_at_atoms(inst: Instance) -> bool:
    """Whether the grounded goal is ``at(o, X)`` or a conjunction of such atoms."""
    g = inst.grounded_goal
    atoms = g.args if g.op is Op.AND else (g,)
    return all(a.op is Op.AT for a in atoms)


def euclidean(inst: Instance) -> bool:
    """Whether hull perimeters and ``dist`` obey the triangle inequality together."""
    if inst.coords is None:
        return True  # no skim set has two sites
    c = inst.coords
    for a in range(inst.n_sites):
        check()
        row = inst.dist[a]
        if not all(math.isclose(row[b], math.dist(c[a], c[b]), rel_tol=1e-9, abs_tol=1e-9) for b in range(inst.n_sites)):
            return False
    return True
