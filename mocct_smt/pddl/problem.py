"""The MOCCT instance as a sequential unified-planning problem.

One PDDL action is one piece of a unit operation of SPEC Section 3, and the
action costs add up to the path lengths of the unit's robots, so that under
``combine: sum`` a sequential plan costs what the step plan it groups into
costs. All actions are ground (no parameters): every robot, position, skim
set, destination and mass level is fixed in the action, so the costs are
plain integers that Fast Downward and SymK accept.

Fluents (PDDL predicates)
    ``(in ?o ?s)`` object ``o`` is at site ``s``; ``(rat ?r ?s)`` robot ``r``
    stands at ``s``; ``(docked ?r ?q)``, ``(solo ?r)`` pairing; ``(free ?r)``
    the robot is not in the middle of a unit; ``(committed ?r ?s)`` it drove to
    the anchor ``s`` of the unit it is about to do; ``(pending ?r ?q)`` ``r``
    left its partner ``q`` for a solo unit it has not finished. Classical
    variant: ``(lev ?s ?l)`` the bundle at ``s`` has mass level ``l`` (mass
    levels are the subset sums of the object masses up to the largest
    capacity, plus one level "heavy" above it; level 0 is "empty"), with the
    addition table compiled into the actions. Numeric variant: ``(mass ?s)``
    and ``(num ?s)`` numeric fluents instead of levels.

Actions (``r``, ``q`` robots, ``p`` a position, ``a`` an anchor, ``d`` a
destination, ``S`` a skim set, ``l`` mass levels)
    ``approach-r-p-a``  a solo robot drives to ``a`` (cost ``dist(p, a)``);
    ``approachpair-r-q-p-a``  a docked pair drives to ``a`` (``2 dist(p, a)``);
    ``leave-r-q-p-a``  ``r`` leaves its partner ``q`` and drives to ``a``
    (``dist(p, a) + split``; ``q`` waits until ``r``'s unit is done);
    ``solo-r-a-d-l`` / ``solosplit-r-q-a-d-l``  the committed robot tows the
    bundle at ``a`` to ``d`` (``dist(a, d) + hook``);
    ``pair-r-q-S-d-l`` / ``dock-r-q-S-d-l``  the committed (docked, or
    docking) pair skims ``S`` to ``d`` (``2 (g(S) + dist(a, d))``, plus
    ``2 dock`` when it docks).

Splitting a unit into "drive to the anchor" and "transfer" keeps the number
of ground actions linear in the positions instead of quadratic for the
docking pairs. The drive is only a commitment: in the step model the unit
happens at the transfer, with the robots at the positions they left (they
cannot act in between), which is what :mod:`mocct_smt.pddl.plans` replays.

Costs are the path lengths multiplied by ``scale`` (a power of ten chosen so
that action costs stay below 2·10⁸, safe for the planners' 32-bit integer
costs) and rounded: "optimal" is optimal for the rounded costs.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..model import Instance, Mode
from .errors import GoalFalseError, GroundingCapError
from .goal import Linear, UPGoalWalker
from .names import NameMap, pddl_name

__all__ = ["ActionInfo", "PddlTask", "MAX_ACTIONS", "MAX_LEVELS", "MAX_STEPS", "build_task", "check_horizon"]

#: Cap on the number of ground actions.
MAX_ACTIONS = 60_000
#: Cap on the number of mass levels of the classical variant.
MAX_LEVELS = 64
#: Cap on the horizon (one PDDL object per step).
MAX_STEPS = 10_000
#: Action costs (scaled) stay below this.
MAX_SCALED_COST = 2e8


@dataclass(frozen=True)
class ActionInfo:
    """What a ground action means in the step model.

    Attributes
    ----------
    kind
        ``approach``, ``approachleft``, ``approachpair``, ``leave`` (drives),
        ``solo``, ``solosplit``, ``pair``, ``dock`` (transfers) or ``next``
        (the step boundary).
    robots
        The robots acting (ascending).
    pos
        The position the robots drive from (drives only).
    anchor
        The unit's anchor (its source, for a solo unit).
    sources
        The skim set (transfers only; ascending).
    dest
        The destination (transfers only).
    length
        The sum of the path lengths this action adds (unscaled).
    """

    kind: str
    robots: tuple[int, ...]
    pos: int | None
    anchor: int
    sources: tuple[int, ...] = ()
    dest: int | None = None
    length: float = 0.0
    #: where the second robot drives from, when it differs from ``pos`` (a
    #: pair docked at the start on two start sites at the same point)
    pos2: int | None = None
    #: the step (1-based) a ``next`` action closes
    step: int | None = None

    def pos_of(self, r: int) -> int | None:
        """Where robot ``r`` of this drive drives from."""
        if self.pos2 is not None and len(self.robots) == 2 and r == self.robots[1]:
            return self.pos2
        return self.pos

    @property
    def is_transfer(self) -> bool:
        return self.kind in ("solo", "solosplit", "pair", "dock")

    @property
    def is_drive(self) -> bool:
        return self.kind in ("approach", "approachleft", "approachpair", "leave")


@dataclass
class PddlTask:
    """A UP problem built from an instance, with everything to map plans back.

    Attributes
    ----------
    inst
        The instance.
    problem
        The unified-planning problem.
    env
        Its UP environment (one per task: no global state).
    names
        PDDL names of robots, sites, objects and levels.
    actions
        Ground action name to its meaning.
    numeric
        Whether this is the numeric variant.
    scale
        Integer action cost = round(length × scale).
    """

    inst: Instance
    problem: Any
    env: Any
    names: NameMap
    actions: dict[str, ActionInfo]
    numeric: bool
    scale: int
    warnings: list[str] = field(default_factory=list)

    @property
    def n_actions(self) -> int:
        """The number of ground actions."""
        return len(self.actions)


def _levels(inst: Instance, top: int) -> list[int]:
    """Subset sums of the object masses up to ``top``, ascending (0 first).

    In the instance's exact integer mass units (SPEC Section 1: masses are
    compared exactly as written), so no tolerance decides a level.
    """
    sums = {0}
    for m in inst.mass_units:
        sums |= {s + m for s in sums if s + m <= top}
        if len(sums) > MAX_LEVELS:
            raise GroundingCapError(
                "mass levels (distinct sums of object masses up to the largest capacity)",
                len(sums),
                MAX_LEVELS,
                "use --numeric (mass as a numeric fluent)",
            )
    return sorted(sums)


def build_task(inst: Instance, *, numeric: bool = False, scale: int | None = None) -> PddlTask:
    """Build the sequential UP problem of an instance.

    Parameters
    ----------
    inst
        The instance.
    numeric
        Numeric-fluent variant (for ENHSP) instead of the classical one.
    scale
        Action cost = round(length × scale); by default the largest power of
        ten up to 10⁶ that keeps every action cost below 2·10⁸.

    Returns
    -------
    PddlTask

    Raises
    ------
    GroundingCapError
        When the ground actions, mass levels or a goal comparison exceed
        their caps.
    PddlExportError
        When the goal cannot be written in the variant.
    """
    check_horizon(inst)
    return _Builder(inst, numeric, scale).build()


def check_horizon(inst: Instance) -> None:
    """Refuse a horizon above :data:`MAX_STEPS`: the export has one object per step.

    Raises
    ------
    GroundingCapError
        Naming the limit.
    """
    if inst.horizon > MAX_STEPS:
        raise GroundingCapError(
            "step objects (one per step of the horizon)", inst.horizon, MAX_STEPS,
            "give a smaller horizon (--horizon N)",
        )


class _Builder:
    def __init__(self, inst: Instance, numeric: bool, scale: int | None = None) -> None:
        from unified_planning.environment import Environment

        self.scale = scale
        self.inst = inst
        self.numeric = numeric
        self.env = Environment()
        self.env.credits_stream = None
        self.em = self.env.expression_manager
        self.tm = self.env.type_manager
        self.names = NameMap()
        self.infos: dict[str, ActionInfo] = {}
        self.pending_actions: list[tuple[Any, float]] = []

    # ------------------------------------------------------------------ objects, fluents

    def build(self) -> PddlTask:
        from unified_planning.model import Fluent, Object, Problem

        inst, tm, env = self.inst, self.tm, self.env
        self.problem = Problem(_problem_name(inst.name), environment=env)
        t_robot = tm.UserType("robot")
        t_site = tm.UserType("site")
        t_item = tm.UserType("item")
        B = tm.BoolType()
        self.robots = [
            Object(self.names.add("robot", i, pddl_name("r", i, r.id)), t_robot, env)
            for i, r in enumerate(inst.robots)
        ]
        self.sites = [
            Object(self.names.add("site", i, pddl_name("s", i, s)), t_site, env)
            for i, s in enumerate(inst.site_ids)
        ]
        self.items = [
            Object(self.names.add("object", i, pddl_name("o", i, o.id)), t_item, env)
            for i, o in enumerate(inst.objects)
        ]
        f_in = Fluent("in", B, o=t_item, s=t_site, environment=env)
        f_rat = Fluent("rat", B, r=t_robot, s=t_site, environment=env)
        f_docked = Fluent("docked", B, r=t_robot, q=t_robot, environment=env)
        f_solo = Fluent("solo", B, r=t_robot, environment=env)
        f_free = Fluent("free", B, r=t_robot, environment=env)
        f_comm = Fluent("committed", B, r=t_robot, s=t_site, environment=env)
        f_pend = Fluent("pending", B, r=t_robot, q=t_robot, environment=env)
        self.f_in, self.f_rat, self.f_docked, self.f_solo = f_in, f_rat, f_docked, f_solo
        self.f_free, self.f_comm, self.f_pend = f_free, f_comm, f_pend
        # the step structure: which robots and sites the current step used
        t_step = tm.UserType("stepno")
        self.f_step = Fluent("step", B, k=t_step, environment=env)
        self.f_acted = Fluent("acted", B, r=t_robot, environment=env)
        self.f_left = Fluent("leftalone", B, r=t_robot, environment=env)
        self.f_src = Fluent("srcused", B, s=t_site, environment=env)
        self.f_dst = Fluent("dstused", B, s=t_site, environment=env)
        self.stepnos = [
            Object(self.names.add("step", k, f"k{k}"), t_step, env) for k in range(1, inst.horizon + 1)
        ]
        p = self.problem
        for f in (f_in, f_rat, f_docked, f_solo, f_free, f_comm, f_pend,
                  self.f_step, self.f_acted, self.f_left, self.f_src, self.f_dst):
            p.add_fluent(f, default_initial_value=False)
        max_cap = max(inst.solo_capacity_units, default=0) if inst.mode.allows_solo else 0
        if inst.mode.allows_pairs:
            max_cap = max(max_cap, inst.pair_capacity_units)
        if self.numeric:
            R = tm.RealType()
            self.f_mass = Fluent("mass", R, s=t_site, environment=env)
            self.f_num = Fluent("num", tm.IntType(), s=t_site, environment=env)
            p.add_fluent(self.f_mass, default_initial_value=self.em.Real(_frac(0)))
            p.add_fluent(self.f_num, default_initial_value=self.em.Int(0))
            self.level_values: list[int] = []
        else:
            t_level = tm.UserType("level")
            self.level_values = _levels(inst, max_cap)
            self.heavy = len(self.level_values)
            self.levels = [
                Object(self.names.add("level", k, pddl_name("l", k, _fmt(inst.format_mass(v)))), t_level, env)
                for k, v in enumerate(self.level_values)
            ]
            self.levels.append(
                Object(self.names.add("level", self.heavy, pddl_name("l", self.heavy, "heavy")), t_level, env)
            )
            self.f_lev = Fluent("lev", B, s=t_site, l=t_level, environment=env)
            p.add_fluent(self.f_lev, default_initial_value=False)
        p.add_objects(
            self.robots + self.sites + self.items + ([] if self.numeric else self.levels) + self.stepnos
        )
        self._initial_state()
        self._goal()  # first: a goal past its cap fails before any grounding
        self._actions()
        return self._finish()

    def _initial_state(self) -> None:
        inst, p, em = self.inst, self.problem, self.em
        for i, o in enumerate(inst.objects):
            p.set_initial_value(self.f_in(self.items[i], self.sites[o.site]), True)
        for r, spec in enumerate(inst.robots):
            p.set_initial_value(self.f_rat(self.robots[r], self.sites[spec.start]), True)
            p.set_initial_value(self.f_free(self.robots[r]), True)
            q = inst.initial_partner[r]
            if q == r:
                p.set_initial_value(self.f_solo(self.robots[r]), True)
            else:
                p.set_initial_value(self.f_docked(self.robots[r], self.robots[q]), True)
        p.set_initial_value(self.f_step(self.stepnos[0]), True)
        mass_at = {s: 0 for s in inst.bundle_sites}
        for o, units in zip(inst.objects, inst.mass_units, strict=True):
            mass_at[o.site] += units
        for s in inst.bundle_sites:
            if self.numeric:
                p.set_initial_value(self.f_mass(self.sites[s]), em.Real(self._exact(mass_at[s])))
                count = sum(1 for o in inst.objects if o.site == s)
                p.set_initial_value(self.f_num(self.sites[s]), em.Int(count))
            else:
                p.set_initial_value(self.f_lev(self.sites[s], self.levels[self._level_of(mass_at[s])]), True)

    def _level_of(self, mass: int) -> int:
        """The level of a bundle of ``mass`` units ("heavy" above every capacity)."""
        for k, v in enumerate(self.level_values):
            if v == mass:
                return k
        return self.heavy

    def _exact(self, units: int) -> Fraction:
        """A mass or capacity in grid units as the exact number it is."""
        return Fraction(units, self.inst.mass_scale)

    # ------------------------------------------------------------------ actions

    def _action(self, name: str, info: ActionInfo) -> Any:
        from unified_planning.model import InstantaneousAction

        if len(self.infos) >= MAX_ACTIONS:
            raise GroundingCapError(
                "ground actions", len(self.infos) + 1, MAX_ACTIONS, "use fewer objects or robots"
            )
        act = InstantaneousAction(name, _env=self.env)
        self.infos[name] = info
        self.pending_actions.append((act, info.length))
        return act

    def _move_robot(self, act: Any, r: int, frm: int, to: int) -> None:
        if frm != to:
            act.add_effect(self.f_rat(self.robots[r], self.sites[frm]), False)
            act.add_effect(self.f_rat(self.robots[r], self.sites[to]), True)

    def _positions(self, r: int) -> list[int]:
        inst = self.inst
        return sorted({inst.robots[r].start, *inst.bundle_sites})

    def _colocated(self, r: int, q: int) -> list[int]:
        """Positions where ``r`` can stand docked to ``q``: the bundle sites
        (where units end), and ``r``'s start when they start docked (the
        pair's two start sites are then at the same point, on two sites)."""
        inst = self.inst
        out = set(inst.bundle_sites)
        if inst.initial_partner[r] == q:
            out.add(inst.robots[r].start)
        return sorted(out)

    def _actions(self) -> None:
        inst = self.inst
        dist = inst.dist
        n = inst.n_robots
        bundle = inst.bundle_sites
        costs = inst.costs
        R, S = self.robots, self.sites
        if inst.mode.allows_solo:
            for r in range(n):
                may_be_left = any(q != r and self._may_dock(r, q) for q in range(n))
                for pos in self._positions(r):
                    for a in bundle:
                        if math.isinf(dist[pos][a]):
                            continue
                        # 'approachleft': the partner left r in this step, so in
                        # the step model r was docked at the step's start and
                        # splits too (it pays the split overhead)
                        for left in (False, True) if may_be_left else (False,):
                            kind = "approachleft" if left else "approach"
                            length = dist[pos][a] + (costs.split if left else 0.0)
                            name = f"{kind}-{r}-{pos}-{a}"
                            act = self._action(name, ActionInfo(kind, (r,), pos, a, length=length))
                            act.add_precondition(self.f_solo(R[r]))
                            act.add_precondition(self.f_free(R[r]))
                            act.add_precondition(self.f_rat(R[r], S[pos]))
                            lit = self.f_left(R[r])
                            act.add_precondition(lit if left else self.em.Not(lit))
                            act.add_effect(self.f_free(R[r]), False)
                            act.add_effect(self.f_comm(R[r], S[a]), True)
                            self._move_robot(act, r, pos, a)
                # 'leave': r splits from q; only pairs that can ever be docked
                if inst.mode.allows_pairs or inst.initial_partner[r] != r:
                    for q in range(n):
                        if q == r or not self._may_dock(r, q):
                            continue
                        for pos in self._colocated(r, q):
                            for a in bundle:
                                if math.isinf(dist[pos][a]):
                                    continue
                                name = f"leave-{r}-{q}-{pos}-{a}"
                                info = ActionInfo("leave", (r,), pos, a, length=dist[pos][a] + costs.split)
                                act = self._action(name, info)
                                act.add_precondition(self.f_docked(R[r], R[q]))
                                act.add_precondition(self.f_free(R[r]))
                                act.add_precondition(self.f_free(R[q]))
                                act.add_precondition(self.f_rat(R[r], S[pos]))
                                act.add_effect(self.f_docked(R[r], R[q]), False)
                                act.add_effect(self.f_docked(R[q], R[r]), False)
                                act.add_effect(self.f_pend(R[r], R[q]), True)
                                act.add_effect(self.f_free(R[r]), False)
                                act.add_effect(self.f_free(R[q]), False)
                                act.add_effect(self.f_comm(R[r], S[a]), True)
                                self._move_robot(act, r, pos, a)
                cap = inst.solo_capacity_units[r]
                for a in bundle:
                    for lev in self._source_levels(cap):
                        for d in bundle:
                            if d == a or math.isinf(dist[a][d]):
                                continue
                            length = dist[a][d] + costs.hook
                            name = f"solo-{r}-{a}-{d}-{lev}"
                            act = self._action(name, ActionInfo("solo", (r,), None, a, (a,), d, length))
                            act.add_precondition(self.f_solo(R[r]))
                            act.add_precondition(self.f_comm(R[r], S[a]))
                            self._finish_unit(act, (r,), a, d)
                            self._transfer(act, (a,), (lev,), d, cap)
                            for q in range(n):
                                if q == r or not self._may_dock(r, q):
                                    continue
                                name = f"solosplit-{r}-{q}-{a}-{d}-{lev}"
                                act = self._action(name, ActionInfo("solosplit", (r,), None, a, (a,), d, length))
                                act.add_precondition(self.f_pend(R[r], R[q]))
                                act.add_precondition(self.f_comm(R[r], S[a]))
                                act.add_effect(self.f_pend(R[r], R[q]), False)
                                act.add_effect(self.f_solo(R[r]), True)
                                act.add_effect(self.f_solo(R[q]), True)
                                act.add_effect(self.f_free(R[q]), True)
                                act.add_effect(self.f_left(R[q]), True)
                                self._finish_unit(act, (r,), a, d)
                                self._transfer(act, (a,), (lev,), d, cap)
        if inst.mode.allows_pairs:
            for r in range(n):
                for q in range(r + 1, n):
                    if not self._may_dock(r, q):
                        continue
                    self._pair_actions(r, q)
        self._step_actions()

    def _step_actions(self) -> None:
        """``next-k``: close step k and open step k+1 (at most ``horizon`` steps)."""
        inst = self.inst
        for k in range(1, inst.horizon):
            act = self._action(f"next-{k}", ActionInfo("next", (), None, -1, step=k))
            act.add_precondition(self.f_step(self.stepnos[k - 1]))
            act.add_effect(self.f_step(self.stepnos[k - 1]), False)
            act.add_effect(self.f_step(self.stepnos[k]), True)
            for x in self.robots:
                act.add_effect(self.f_acted(x), False)
                act.add_effect(self.f_left(x), False)
            for s in inst.bundle_sites:
                act.add_effect(self.f_src(self.sites[s]), False)
                act.add_effect(self.f_dst(self.sites[s]), False)

    def _may_dock(self, r: int, q: int) -> bool:
        inst = self.inst
        if inst.initial_partner[r] == q:
            return True
        if not inst.mode.allows_pairs:
            return False
        # in pair-only mode robots never become solo, so they keep their partners
        return inst.mode is not Mode.PAIR_ONLY

    def _source_levels(self, cap: int) -> list[int]:
        if self.numeric:
            return [0]  # one action; the capacity is a numeric precondition
        return [k for k, v in enumerate(self.level_values) if 0 < v <= cap]

    def _finish_unit(self, act: Any, robots: Sequence[int], a: int, d: int) -> None:
        for r in robots:
            act.add_precondition(self.em.Not(self.f_acted(self.robots[r])))
            act.add_effect(self.f_acted(self.robots[r]), True)
            act.add_effect(self.f_comm(self.robots[r], self.sites[a]), False)
            act.add_effect(self.f_free(self.robots[r]), True)
            self._move_robot(act, r, a, d)

    def _transfer(
        self, act: Any, sources: Sequence[int], levels: Sequence[int], d: int, cap: int
    ) -> None:
        """Preconditions and effects of moving the bundles of ``sources`` to ``d``."""
        em, S = self.em, self.sites
        inst = self.inst
        # the step rules, against what the current step used already
        for s in sources:
            act.add_precondition(em.Not(self.f_src(S[s])))
            act.add_precondition(em.Not(self.f_dst(S[s])))
            act.add_effect(self.f_src(S[s]), True)
        act.add_precondition(em.Not(self.f_src(S[d])))
        act.add_effect(self.f_dst(S[d]), True)
        for s in sources:
            for i in range(inst.n_objects):
                cond = self.f_in(self.items[i], S[s])
                act.add_effect(self.f_in(self.items[i], S[s]), False, cond)
                act.add_effect(self.f_in(self.items[i], S[d]), True, cond)
        if self.numeric:
            total = em.Plus(*(self.f_mass(S[s]) for s in sources)) if len(sources) > 1 else self.f_mass(S[sources[0]])
            count = em.Plus(*(self.f_num(S[s]) for s in sources)) if len(sources) > 1 else self.f_num(S[sources[0]])
            act.add_precondition(em.LE(total, em.Real(self._exact(cap))))
            for s in sources:
                act.add_precondition(em.GT(self.f_num(S[s]), em.Int(0)))
            act.add_increase_effect(self.f_mass(S[d]), total)
            act.add_increase_effect(self.f_num(S[d]), count)
            for s in sources:
                act.add_effect(self.f_mass(S[s]), em.Real(_frac(0)))
                act.add_effect(self.f_num(S[s]), em.Int(0))
            return
        L = self.levels
        total_mass = 0
        for s, k in zip(sources, levels, strict=True):
            act.add_precondition(self.f_lev(S[s], L[k]))
            act.add_effect(self.f_lev(S[s], L[k]), False)
            act.add_effect(self.f_lev(S[s], L[0]), True)
            total_mass += self.level_values[k]
        for k, v in enumerate(self.level_values):
            new = self._level_of(v + total_mass)
            cond = self.f_lev(S[d], L[k])
            act.add_effect(self.f_lev(S[d], L[k]), False, cond)
            act.add_effect(self.f_lev(S[d], L[new]), True, cond)
        # a heavy bundle stays heavy: nothing to do for it

    def _skim_sets(self, r: int, q: int) -> list[tuple[int, tuple[int, ...]]]:
        inst = self.inst
        bundle = inst.bundle_sites
        out: list[tuple[int, tuple[int, ...]]] = []
        reach = inst.reach(r, q)
        min_mass = min(inst.mass_units, default=1)  # masses are > 0
        max_size = max(1, inst.pair_capacity_units // min_mass)
        for a in bundle:
            if not inst.can_skim:
                out.append((a, (a,)))
                continue
            near = [s for s in bundle if s != a and inst.dist[a][s] <= reach]
            for k in range(min(len(near), max_size - 1) + 1):
                for combo in itertools.combinations(near, k):
                    out.append((a, tuple(sorted((a, *combo)))))
        return out

    def _pair_actions(self, r: int, q: int) -> None:
        inst = self.inst
        dist = inst.dist
        R, S = self.robots, self.sites
        costs = inst.costs
        common = [(p, p) for p in self._positions(r) if p in self._positions(q)]
        start_r, start_q = inst.robots[r].start, inst.robots[q].start
        if inst.initial_partner[r] == q and start_r != start_q:
            # docked at the start on two start sites (at the same point)
            common.append((start_r, start_q))
        for pos, pos_q in common:
            for a in inst.bundle_sites:
                if math.isinf(dist[pos][a]) or math.isinf(dist[pos_q][a]):
                    continue
                name = f"approachpair-{r}-{q}-{pos}-{a}" + (f"-{pos_q}" if pos_q != pos else "")
                info = ActionInfo(
                    "approachpair", (r, q), pos, a, length=dist[pos][a] + dist[pos_q][a],
                    pos2=pos_q if pos_q != pos else None,
                )
                act = self._action(name, info)
                act.add_precondition(self.f_docked(R[r], R[q]))
                for x, px in ((r, pos), (q, pos_q)):
                    act.add_precondition(self.f_free(R[x]))
                    act.add_precondition(self.f_rat(R[x], S[px]))
                    act.add_effect(self.f_free(R[x]), False)
                    act.add_effect(self.f_comm(R[x], S[a]), True)
                    self._move_robot(act, x, px, a)
        docking = inst.mode is not Mode.PAIR_ONLY
        for a, skim in self._skim_sets(r, q):
            g = inst.perimeter(skim) if len(skim) > 1 else 0.0
            for levs in self._pair_levels(len(skim)):
                for d in inst.bundle_sites:
                    if d in skim or math.isinf(dist[a][d]):
                        continue
                    base = 2 * (g + dist[a][d])
                    tag = "_".join(str(s) for s in skim) + "-" + str(d) + "-" + "_".join(map(str, levs))
                    for kind in ("pair", "dock") if docking else ("pair",):
                        length = base + (2 * costs.dock if kind == "dock" else 0.0)
                        name = f"{kind}-{r}-{q}-{a}-{tag}"
                        act = self._action(name, ActionInfo(kind, (r, q), None, a, skim, d, length))
                        if kind == "pair":
                            act.add_precondition(self.f_docked(R[r], R[q]))
                        else:
                            for x in (r, q):
                                act.add_precondition(self.f_solo(R[x]))
                                # docked at the step's start: cannot dock in this step
                                act.add_precondition(self.em.Not(self.f_left(R[x])))
                                act.add_effect(self.f_solo(R[x]), False)
                            act.add_effect(self.f_docked(R[r], R[q]), True)
                            act.add_effect(self.f_docked(R[q], R[r]), True)
                        for x in (r, q):
                            act.add_precondition(self.f_comm(R[x], S[a]))
                        self._finish_unit(act, (r, q), a, d)
                        self._transfer(act, skim, levs, d, inst.pair_capacity_units)

    def _pair_levels(self, size: int) -> list[tuple[int, ...]]:
        if self.numeric:
            return [(0,) * size]
        cap = self.inst.pair_capacity_units
        ok = [k for k, v in enumerate(self.level_values) if 0 < v <= cap]
        return [
            combo
            for combo in itertools.product(ok, repeat=size)
            if sum(self.level_values[k] for k in combo) <= cap
        ]

    # ------------------------------------------------------------------ goal, metric

    def _goal(self) -> None:
        inst, em = self.inst, self.em
        grounded = inst.grounded_goal
        oi, si = inst.object_index, inst.site_index

        def at(obj: str, site: str) -> Any:
            return self.f_in(self.items[oi[obj]], self.sites[si[site]])

        def num(site: str) -> Linear:
            if self.numeric:
                return Linear(fluents=((self.f_num(self.sites[si[site]]), Fraction(1)),))
            return Linear(atoms=tuple((at(o.id, site), Fraction(1)) for o in inst.objects))

        def mass(site: str) -> Linear:
            if self.numeric:
                return Linear(fluents=((self.f_mass(self.sites[si[site]]), Fraction(1)),))
            return Linear(atoms=tuple((at(o.id, site), o.exact_mass) for o in inst.objects))

        walker = UPGoalWalker(em, at, num, mass, "numeric" if self.numeric else "classical")
        goal = self.env.simplifier.simplify(walker.walk(grounded))
        if goal.is_false():
            raise GoalFalseError(
                "PDDL export: the goal is false in every state (it simplifies to false)"
            )
        if not goal.is_true():  # an empty goal: the start state reaches it
            self.problem.add_goal(goal)

    def _finish(self) -> PddlTask:
        from unified_planning.model.metrics import MinimizeActionCosts

        inst = self.inst
        longest = max((x for _, x in self.pending_actions), default=1.0)
        scale = 1
        while scale < 10**6 and longest * scale * 10 <= MAX_SCALED_COST:
            scale *= 10
        if self.scale is not None:
            scale = self.scale
        costs = {}
        for act, length in self.pending_actions:
            self.problem.add_action(act)
            costs[act] = self.em.Int(int(round(length * scale)))
        self.problem.add_quality_metric(MinimizeActionCosts(costs, environment=self.env))
        warnings = []
        if inst.combine.value == "max":
            warnings.append(
                f"{inst.name}: combine is max, but sequential PDDL optimises the sum of the "
                "path lengths (combine: sum); plans are valid but not max-optimal"
            )
        return PddlTask(inst, self.problem, self.env, self.names, self.infos, self.numeric, scale, warnings)


def _problem_name(name: str) -> str:
    return "mocct-" + "".join(c if c.isalnum() or c == "-" else "-" for c in name.lower())


def _fmt(x: float | str) -> str:
    return (x if isinstance(x, str) else f"{x:g}").replace(".", "p").replace("/", "_")


def _frac(x: float) -> Any:
    from fractions import Fraction

    return Fraction(x).limit_denominator(10**9)

