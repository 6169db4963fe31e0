"""A lower bound on the steps a plan still needs, to drop nodes that cannot finish within the horizon.

*Steps still needed* (:func:`steps_lower_bound`, used to drop nodes that
cannot finish within the horizon). Take sites holding objects that must
still move, pairwise farther apart than twice the largest pair reach (any two
distinct sites when no pair can skim). A unit moves the bundles of one skim
set, whose sites all lie within reach of its anchor, so the first moves of
these objects are distinct operations; a step has at most ``m`` units (``m``
robots; ``m // 2`` in ``pair-only`` mode). Hence at least
``ceil(|F| / units)`` steps remain, ``F`` any such set (found greedily).
"""

from __future__ import annotations

import math

from ..model import Instance
from ..steps import State
from .catalog import applies
from .premises import HULLS_METRIC, Premise
from .requirements import site_requirements

__all__ = ["PREMISES", "StepsNeeded", "steps_lower_bound"]

#: What the arguments assume (checked by :func:`~.catalog.applies`): only the
#: separation by twice the reach needs reach and hulls in one metric.
PREMISES: dict[str, tuple[Premise, ...]] = {"steps": (), "steps_separation": (HULLS_METRIC,)}

INF = math.inf


class StepsNeeded:
    """``need(state)``: at least this many steps remain before a goal state (module docstring).

    Attributes
    ----------
    reads_objects_only
        True: the value depends on the objects' sites alone, so the compiled
        search memoises it on them.
    need_form
        What the compiled search needs to compute the same value itself, with
        the same operations: (the allowed sites per object, sorted; the
        separation; the units per step; the horizon).
    """

    reads_objects_only = True

    def __init__(self, inst: Instance, allowed: dict[int, frozenset[int]], sep: float, units: int) -> None:
        self._goal_test = inst.goal_test
        self._dist = inst.dist
        self._allowed = allowed
        self._sep = sep
        self._units = units
        self._horizon = inst.horizon
        self.need_form = (sorted(allowed.items()), sep, units, inst.horizon)

    def __call__(self, s: State) -> int:
        if self._goal_test(s.obj_site):
            return 0
        d, sep = self._dist, self._sep
        sites = sorted({s.obj_site[o] for o, ok in self._allowed.items() if s.obj_site[o] not in ok})
        picked: list[int] = []
        for x in sites:
            if all(d[x][y] > sep and d[y][x] > sep for y in picked):
                picked.append(x)
        if self._units == 0:
            return 0 if not picked else self._horizon + 1
        return max(1, -(-len(picked) // self._units))


def steps_lower_bound(inst: Instance) -> StepsNeeded:
    """A lower bound on the steps any plan from a state takes (module docstring).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    StepsNeeded
        ``need(state)``: at least this many steps remain before a goal state.
    """
    req = site_requirements(inst)
    units = inst.n_robots if inst.mode.allows_solo else inst.n_robots // 2
    sep = 0.0
    if inst.mode.allows_pairs and inst.can_skim and inst.n_robots >= 2:
        sep = 2.0 * max(
            inst.reach(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots)
        )
        if not applies(inst, "steps_separation"):
            sep = INF  # reach and dist need not obey one triangle inequality
    return StepsNeeded(inst, req.allowed, sep, units)
