"""What plans of trips need of an instance: the loose sites, their masses and goal sites, the units' limits."""

from __future__ import annotations

from dataclasses import dataclass

from ..bounds.requirements import site_requirements
from ..model import Instance, SiteKind

__all__ = ["TripContext"]


@dataclass(frozen=True)
class TripContext:
    """The instance as plans of trips see it (built by :meth:`build`).

    Attributes
    ----------
    inst
        The instance.
    loose
        The sites of the objects the goal sends to a goal site, ascending;
        each holds one object at the start.
    mass
        Each loose site's mass, in the instance's exact integer units.
    goals
        Each loose site's allowed goal sites.
    reach
        The smallest reach of any two robots (so that every pair may tow any pair trip).
    cap1
        The largest solo capacity (``-1`` when solo units are not allowed).
    cap2
        The pair capacity (``-1`` when pair units are not allowed).
    skim
        Whether pairs may gather several sites (the instance has coordinates).
    """

    inst: Instance
    loose: tuple[int, ...]
    mass: dict[int, int]
    goals: dict[int, frozenset[int]]
    reach: float
    cap1: int
    cap2: int
    skim: bool

    @property
    def solo(self) -> bool:
        """Whether solo units are allowed."""
        return self.cap1 >= 0

    @property
    def pairs(self) -> bool:
        """Whether pair units are allowed (and there are two robots)."""
        return self.cap2 >= 0

    @property
    def max_unit(self) -> int:
        """The largest mass any unit tows."""
        return max(self.cap1, self.cap2)

    @staticmethod
    def build(inst: Instance) -> TripContext | None:
        """The context, or ``None`` where no plan of trips reaches the goal.

        That is: a goal that is not met by sending every object it constrains
        (and that is not already where it may end) to one of its goal sites,
        two such objects on one site, no robot, or an object no unit can tow.

        Parameters
        ----------
        inst
            The instance.

        Returns
        -------
        TripContext or None
        """
        req = site_requirements(inst)
        if req.impossible or inst.n_robots == 0:
            return None
        goal_sites = frozenset(g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL)
        start = [o.site for o in inst.objects]
        final = list(start)
        mass: dict[int, int] = {}
        goals: dict[int, frozenset[int]] = {}
        for o, allowed in sorted(req.allowed.items()):
            x = start[o]
            if x in allowed:
                continue
            ok = allowed & goal_sites
            if not ok or x in mass:
                return None
            mass[x], goals[x] = inst.mass_units[o], ok
            final[o] = min(ok, key=lambda g: (inst.dist[x][g], g))
        if not mass or not inst.goal_test(tuple(final)):
            return None
        pairs = inst.mode.allows_pairs and inst.n_robots >= 2
        m = inst.n_robots
        reach = min((inst.reach(r, q) for r in range(m) for q in range(r + 1, m)), default=0.0) if pairs else 0.0
        cap1 = max(inst.solo_capacity_units) if inst.mode.allows_solo else -1
        cap2 = inst.pair_capacity_units if pairs else -1
        if max(mass.values()) > max(cap1, cap2):
            return None
        return TripContext(inst, tuple(sorted(mass)), mass, goals, reach, cap1, cap2, pairs and inst.can_skim)
