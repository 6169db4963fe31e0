"""The step model of SPEC Section 3 as a bounded-horizon SMT encoding.

See ``encodings/README.md`` for the variables and constraints in prose. In
short, for every step ``t`` (from state ``t`` to state ``t + 1``):

* state ``t``: ``x[t][o, s]`` (object ``o`` at bundle site ``s``, one-hot per
  object), ``pos[t][r, p]`` (robot ``r`` at site ``p``, one-hot) and
  ``dock[t][r, q]`` (robots ``r < q`` docked);
* one Boolean per *action* of every unit — a solo robot, or a pair — where an
  action is a skim set ``S``, an anchor ``a`` and a destination ``d``,
  enumerated once from the instance (reach, capacity with the lightest
  object, finite distances) so that most options never reach the solver;
* the rules: a robot in at most one action; sources of a step pairwise
  disjoint (at most one action per source site); no destination is a source;
  every source non-empty; the moved mass within C1 (solo) or C2 (pair); a pair
  acts only when docked or both partners are solo; the mode;
* the next state, as Boolean definitions (bundles move whole and merge);
* the cost: each robot's path is ``app + rest`` where ``app >= dist(p, a)``
  whenever the robot stands at ``p`` and its action anchors at ``a``, and
  ``rest >= g(S) + dist(a, d) + overheads`` of its action; the step cost
  ``c[t]`` bounds every robot's path from above (``combine: max``) or their
  sum (``combine: sum``). Costs are *lower-bounded* implications; a minimum
  makes them tight.

Distances are integers: every term is scaled by :attr:`Encoding.scale` and
rounded *down*, so the scaled cost of any plan is at most its true cost times
the scale. Hence the scaled optimum divided by the scale is a proven lower
bound on the true optimum, and the plan found is within ``terms / scale`` of
it (reported in the engine's statistics).

Steps may be idle (no unit acts); idle steps come last (``active[t]`` implies
``active[t - 1]``), so the encoding with horizon ``T`` holds every plan of at
most ``T`` steps exactly once, and the optimum is monotone in ``T``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from itertools import combinations
from math import ceil, floor, inf

from ..deadline import check
from ..model import Combine, Instance
from ..steps import Operation, State, Step, apply_step, initial_state
from .goal import GoalCompiler, required_sites
from .groups import group_prices, load_potentials
from .terms import Term, Terms

__all__ = ["Action", "Encoding", "DEFAULT_SCALE", "rounding_units", "scaled_plan_cost"]

#: Scaled integer units per distance unit. With ``floor`` rounding, a plan's
#: scaled cost undershoots its true cost by less than one unit per rounded term.
DEFAULT_SCALE = 10**6


def scaled_plan_cost(inst: Instance, plan: Sequence[Step], scale: int = DEFAULT_SCALE) -> int:
    """A plan's cost in the encoding's scaled units (each term rounded down): the least total the encoding allows it.

    Needs no encoding (no action enumeration): the export asked with this
    bound (``--bound-scaled``) has this plan as a model, if it fits the horizon.
    """
    state: State = initial_state(inst)
    total = 0
    for step in plan:
        total += _scaled_step_cost(inst, state, step, scale)
        state = apply_step(state, step)
    return total


def _scaled_step_cost(inst: Instance, state: State, step: Step, scale: int) -> int:
    def scaled(length: float) -> int:
        return floor(length * scale)

    lens: list[int] = []
    for op in step:
        base = inst.dist[op.anchor][op.dest]
        if len(op.robots) == 1:
            b = scaled(base + inst.costs.hook)
            (r,) = op.robots
            over = scaled(inst.costs.split) if state.partner[r] != r and inst.costs.split > 0 else 0
        else:
            b = scaled(inst.perimeter(op.sources) + base)
            r, q = op.robots
            over = scaled(inst.costs.dock) if state.partner[r] != q and inst.costs.dock > 0 else 0
        for rr in op.robots:
            lens.append(scaled(inst.dist[state.robot_pos[rr]][op.anchor]) + b + over)
    if not lens:
        return 0
    return max(lens) if inst.combine is Combine.MAX else sum(lens)


def rounding_units(inst: Instance, horizon: int) -> int:
    """An upper bound on (true cost × scale − scaled cost) of any plan of ``horizon`` steps.

    A robot's scaled path is the sum of at most three terms each rounded
    down (approach, base, overhead), so it undershoots by less than one
    unit per term; a step's cost is the maximum or the sum of those paths.
    """
    per_robot = 2 + (1 if (inst.costs.dock > 0 or inst.costs.split > 0) else 0)
    robots = inst.n_robots if inst.combine is Combine.SUM else 1
    return horizon * robots * per_robot


@dataclass(frozen=True)
class Action:
    """One static option of a unit: skim set, anchor, destination.

    ``base`` is the scaled ``g(S) + dist(a, d) (+ hook for solo)``, without
    the approach to the anchor and without dock/split overheads.
    """

    unit: tuple[int, ...]
    sources: tuple[int, ...]
    anchor: int
    dest: int
    base: int


@dataclass(frozen=True)
class _OrderInfo:
    """What the earliest-step order of step ``t + 1`` reads of step ``t``: literals by robot and site."""

    busy: dict[int, Term]  # robot r acts in the step
    src: dict[int, Term]  # site s is a source
    dst: dict[int, Term]  # site s is a destination
    unsettled: dict[int, Term]  # robot r is docked to a robot that acts solo (a split r does not make)


@dataclass
class StepVars:
    """The variables of one step (from state t to t + 1)."""

    acts: dict[int, Term]  # action index -> Boolean (absent: impossible)
    active: Term
    cost: Term  # integer step cost c[t]
    app: dict[int, Term] = field(default_factory=dict)
    rest: dict[int, Term] = field(default_factory=dict)


class Encoding:
    """The encoding of ``inst`` grown one step at a time.

    Parameters
    ----------
    inst
        The instance.
    terms
        The term builder (z3 or pysmt).
    scale
        Scaled units per distance unit.
    symmetry
        Break the symmetry of interchangeable robots in the first step.
    cost_to_go
        Add admissible bounds on the remaining cost (see :meth:`cost_to_go`).
    static_bounds
        State admissible lower bounds on step costs and on the remaining
        cost in the formula itself, over the encoding's own variables
        (:meth:`_step_bounds`, :meth:`remaining_bounds`; implied constraints:
        the plans and their scaled costs are unchanged).
    earliest
        Keep only plans whose actions happen as early as they can
        (:meth:`_earliest_order`): removes plans, but never the scaled optimum.
    group_bound
        With ``static_bounds``: also the delivery groups' bound (:meth:`_group_bound`).

    Attributes
    ----------
    assertions
        Every constraint made so far, in order; :meth:`take_new` hands out the
        ones not taken yet (for incremental solving).
    """

    def __init__(
        self,
        inst: Instance,
        terms: Terms,
        scale: int = DEFAULT_SCALE,
        *,
        symmetry: bool = True,
        cost_to_go: bool = True,
        static_bounds: bool = False,
        earliest: bool = False,
        group_bound: bool = True,
    ) -> None:
        self.inst = inst
        self.t = terms
        self.scale = scale
        self.assertions: list[Term] = []
        self._taken = 0
        self.bsites: tuple[int, ...] = inst.bundle_sites
        self.actions: list[Action] = self._enumerate_actions()
        self.min_step = min((a.base for a in self.actions), default=0)
        self.by_robot: dict[int, list[int]] = {r: [] for r in range(inst.n_robots)}
        for i, a in enumerate(self.actions):
            for r in a.unit:
                self.by_robot[r].append(i)
        self.pairs = [(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots)]
        # exact integer mass units (Instance.mass_units): capacities are PB constraints over ints
        self._masses = [Fraction(u) for u in inst.mass_units]
        self._goal_node = inst.grounded_goal
        self.forced = self._forced_atoms() if cost_to_go else []
        self.static_bounds = static_bounds
        self.earliest = earliest
        #: per encoded step, what the next step's order constraints read of it
        self._order_info: list[_OrderInfo] = []
        #: where the goal lets each object end (static bounds), read from the goal alone
        self.allowed: dict[int, frozenset[int]] = {}
        if static_bounds:
            req = required_sites(inst.grounded_goal, inst.object_index, inst.site_index, frozenset(self.bsites))
            self.allowed = req or {}
        self._approach: dict[tuple[int, int], Term] = {}
        self.group_bound = group_bound
        self._potentials: list[dict[tuple[int, int], float]] | None = None  # None: not made yet
        self.symmetric = self._interchangeable_robots() if symmetry else []
        s0 = initial_state(inst)
        # state 0 is decided: Python booleans
        self.x: list[dict[tuple[int, int], Term]] = [
            {(o, s): s0.obj_site[o] == s for o in range(inst.n_objects) for s in self.bsites}
        ]
        self.pos: list[dict[tuple[int, int], Term]] = [
            {(r, p): s0.robot_pos[r] == p for r in range(inst.n_robots) for p in self._robot_sites(r)}
        ]
        self.dock: list[dict[tuple[int, int], Term]] = [
            {(r, q): s0.partner[r] == q for r, q in self.pairs}
        ]
        self.steps: list[StepVars] = []
        self.goal_lits: list[Term] = []

    # ------------------------------------------------------------ static data
    def scaled(self, length: float) -> int:
        """A distance in scaled units, rounded down."""
        return floor(length * self.scale)

    def _forced_atoms(self) -> list[tuple[int, int]]:
        """``(object, site)`` of every ``at`` atom the goal requires outright (a top-level conjunct)."""
        from ..goals.ops import Op

        inst = self.inst
        if not self._hulls_metric():
            return []
        node = self._goal_node
        parts = node.args if node.op is Op.AND else (node,)
        out = []
        for p in parts:
            if p.op is Op.AT:
                out.append((inst.object_index[p.args[0].name], inst.site_index[p.name]))
        return out

    def _hulls_metric(self) -> bool:
        """Whether ``dist(s, d) <= g(S) + dist(a, d)`` for every skimmed ``s`` (so a tow moves no bundle farther than its path).

        True for Euclidean distances, and when no skim set has two sites;
        not for a road matrix with coordinates.
        """
        inst = self.inst
        if inst.can_skim and inst.coords is not None:
            for a in self.bsites:
                for b in self.bsites:
                    (xa, ya), (xb, yb) = inst.coords[a], inst.coords[b]
                    if abs(inst.dist[a][b] - ((xa - xb) ** 2 + (ya - yb) ** 2) ** 0.5) > 1e-9:
                        return False
        return True

    def _interchangeable_robots(self) -> list[tuple[int, int]]:
        """Robot pairs ``r < q`` that a plan may swap: same start, tail, capacity, both solo."""
        inst = self.inst
        out = []
        for r in range(inst.n_robots):
            for q in range(r + 1, inst.n_robots):
                a, b = inst.robots[r], inst.robots[q]
                if (
                    a.start == b.start
                    and a.tail_length == b.tail_length
                    and inst.solo_capacity_units[r] == inst.solo_capacity_units[q]
                    and inst.initial_partner[r] == r
                    and inst.initial_partner[q] == q
                ):
                    out.append((r, q))
        return out

    def _robot_sites(self, r: int) -> list[int]:
        start = self.inst.robots[r].start
        return sorted({start, *self.bsites})

    def _enumerate_actions(self) -> list[Action]:
        """Every action of the step model; asks the active deadline (:mod:`mocct_smt.deadline`) as it goes.

        With 100 objects and 10 robots the actions number tens of millions
        (minutes, gigabytes), so the time limit, the memory limit and Ctrl-C
        must reach inside this enumeration.
        """
        inst = self.inst
        d = inst.dist
        # masses and capacities in exact integer units
        lightest = min(inst.mass_units) if inst.mass_units else None
        out: list[Action] = []
        if inst.mode.allows_solo:
            for r in range(inst.n_robots):
                if lightest is None or lightest > inst.solo_capacity_units[r]:
                    continue
                for a in self.bsites:
                    check()
                    for t in self.bsites:
                        if t != a and d[a][t] != inf:
                            out.append(Action((r,), (a,), a, t, self.scaled(d[a][t] + inst.costs.hook)))
        if inst.mode.allows_pairs and lightest is not None and lightest <= inst.pair_capacity_units:
            # every non-empty site holds at least the lightest object (masses are > 0)
            kmax = inst.pair_capacity_units // lightest
            for r in range(inst.n_robots):
                for q in range(r + 1, inst.n_robots):
                    reach = inst.reach(r, q)
                    for a in self.bsites:
                        near = (
                            [s for s in self.bsites if s != a and d[a][s] <= reach]
                            if inst.can_skim
                            else []
                        )
                        for k in range(min(len(near), kmax - 1) + 1):
                            for combo in combinations(near, k):
                                check()
                                S = tuple(sorted((a, *combo)))
                                g = inst.perimeter(S)
                                for t in self.bsites:
                                    if t not in S and d[a][t] != inf:
                                        out.append(Action((r, q), S, a, t, self.scaled(g + d[a][t])))
        return out

    # ------------------------------------------------------------ growth
    @property
    def horizon(self) -> int:
        """Steps encoded so far."""
        return len(self.steps)

    def take_new(self) -> list[Term]:
        """Constraints added since the last call."""
        out = self.assertions[self._taken :]
        self._taken = len(self.assertions)
        return out

    def _assert(self, f: Term) -> None:
        if f is True:
            return
        self.assertions.append(self.t.lit(f))

    def _define(self, name: str, expr: Term) -> Term:
        """A fresh Boolean equal to ``expr`` (decided expressions stay Python bools)."""
        if isinstance(expr, bool):
            return expr
        v = self.t.bool_var(name)
        self._assert(self.t.iff(v, expr))
        return v

    _ticks = 0

    def _tick(self) -> None:
        # one step of a large instance takes seconds to encode, so a time limit must reach inside it
        self._ticks += 1
        if not self._ticks & 63:
            check()  # the active deadline: its time, memory, stop request and Ctrl-C

    def add_step(self) -> None:
        """Encode one more step and the state after it.

        Raises
        ------
        DeadlineReached
            When the active deadline says stop; the encoding is then incomplete and must not be used.
        """
        inst, T = self.inst, self.t
        t = len(self.steps)
        x, pos, dock = self.x[t], self.pos[t], self.dock[t]
        nonempty = {s: T.or_(*(x[o, s] for o in range(inst.n_objects))) for s in self.bsites}
        solo = {
            r: T.and_(*(T.not_(dock[min(r, q), max(r, q)]) for q in range(inst.n_robots) if q != r))
            for r in range(inst.n_robots)
        }
        acts = self._possible_actions(t, pos, dock, nonempty, solo)
        src, src_lit = self._step_rules(t, acts, x, dock, nonempty, solo)

        if t == 0 and self.symmetric:
            self._break_symmetry(acts)
        active = self._define(f"active_{t}", T.or_(*acts.values()))
        if self.steps:
            # idle steps come last: a plan is found once, not once per idle padding
            self._assert(T.implies(active, self.steps[-1].active))

        acts_of = {r: [i for i in self.by_robot[r] if i in acts] for r in range(inst.n_robots)}
        x2, pos2, dock2 = self._next_state(t, acts, acts_of, x, pos, dock, src_lit)
        sv = self._step_cost(t, acts, acts_of, active, pos, dock, solo)
        if self.earliest:
            info = self._order_of(acts, acts_of, src_lit, dock)
            if self._order_info:
                self._earliest_order(acts, active, self._order_info[-1])
            self._order_info.append(info)
        if self.static_bounds:
            self._step_bounds(src, src_lit, sv.cost)
        self.steps.append(sv)
        self.x.append(x2)
        self.pos.append(pos2)
        self.dock.append(dock2)

    def _possible_actions(
        self,
        t: int,
        pos: dict[tuple[int, int], Term],
        dock: dict[tuple[int, int], Term],
        nonempty: dict[int, Term],
        solo: dict[int, Term],
    ) -> dict[int, Term]:
        """The actions that can happen at all in step ``t``, each with its Boolean ``act_t_i``."""
        inst, T = self.inst, self.t
        acts: dict[int, Term] = {}
        for i, a in enumerate(self.actions):
            self._tick()
            if any(nonempty[s] is False for s in a.sources):
                continue
            if len(a.unit) == 2:
                r, q = a.unit
                if T.or_(dock[r, q], T.and_(solo[r], solo[q])) is False:
                    continue
            if any(
                all(pos[rr, p] is False for p in self._robot_sites(rr) if inst.dist[p][a.anchor] != inf)
                for rr in a.unit
            ):
                continue
            acts[i] = T.bool_var(f"act_{t}_{i}")
        return acts

    def _step_rules(
        self,
        t: int,
        acts: dict[int, Term],
        x: dict[tuple[int, int], Term],
        dock: dict[tuple[int, int], Term],
        nonempty: dict[int, Term],
        solo: dict[int, Term],
    ) -> tuple[dict[int, list[int]], dict[int, Term]]:
        """The step's rules: robot use, disjoint and non-empty sources, no chaining, capacity, docking.

        Returns each site's actions with it as a source, and the literal
        ``src_t_s`` (some action takes site ``s`` as a source).
        """
        inst, T = self.inst, self.t
        # each robot in at most one unit
        for r in range(inst.n_robots):
            self._assert(T.at_most_one(acts[i] for i in self.by_robot[r] if i in acts))
        # disjoint sources; no chaining; non-empty sources; capacity; pairs' docking rule
        src: dict[int, list[int]] = {s: [] for s in self.bsites}
        dst: dict[int, list[int]] = {s: [] for s in self.bsites}
        for i in acts:
            self._tick()
            a = self.actions[i]
            for s in a.sources:
                src[s].append(i)
            dst[a.dest].append(i)
        src_lit = {s: self._define(f"src_{t}_{s}", T.or_(*(acts[i] for i in src[s]))) for s in self.bsites}
        for s in self.bsites:
            self._assert(T.at_most_one(acts[i] for i in src[s]))
            self._assert(T.implies(T.or_(*(acts[i] for i in dst[s])), T.not_(src_lit[s])))
        for i, v in acts.items():
            self._tick()
            a = self.actions[i]
            for s in a.sources:
                self._assert(T.implies(v, nonempty[s]))
            cap = Fraction(
                inst.solo_capacity_units[a.unit[0]] if len(a.unit) == 1 else inst.pair_capacity_units
            )
            lits = [x[o, s] for s in a.sources for o in range(inst.n_objects)]
            ws = [self._masses[o] for s in a.sources for o in range(inst.n_objects)]
            self._assert(T.implies(v, T.weighted_le(lits, ws, cap)))
            if len(a.unit) == 2:
                r, q = a.unit
                self._assert(T.implies(v, T.or_(dock[r, q], T.and_(solo[r], solo[q]))))
        return src, src_lit

    def _next_state(
        self,
        t: int,
        acts: dict[int, Term],
        acts_of: dict[int, list[int]],
        x: dict[tuple[int, int], Term],
        pos: dict[tuple[int, int], Term],
        dock: dict[tuple[int, int], Term],
        src_lit: dict[int, Term],
    ) -> tuple[dict[tuple[int, int], Term], dict[tuple[int, int], Term], dict[tuple[int, int], Term]]:
        """The state after step ``t``: where each object is, where each robot is, which pairs are docked."""
        inst, T = self.inst, self.t
        mv: dict[tuple[int, int], list[int]] = {}
        for i in acts:
            self._tick()
            a = self.actions[i]
            for s in a.sources:
                mv.setdefault((s, a.dest), []).append(i)
        x2: dict[tuple[int, int], Term] = {}
        for o in range(inst.n_objects):
            for d in self.bsites:
                stay = T.and_(x[o, d], T.not_(src_lit[d]))
                arrive = [
                    T.and_(x[o, s], T.or_(*(acts[i] for i in mv.get((s, d), ()))))
                    for s in self.bsites
                    if (s, d) in mv
                ]
                x2[o, d] = self._define(f"x_{t + 1}_{o}_{d}", T.or_(stay, *arrive))
        pos2: dict[tuple[int, int], Term] = {}
        for r in range(inst.n_robots):
            idle = T.not_(T.or_(*(acts[i] for i in acts_of[r])))
            for p in self._robot_sites(r):
                arrive_r = T.or_(*(acts[i] for i in acts_of[r] if self.actions[i].dest == p))
                pos2[r, p] = self._define(f"pos_{t + 1}_{r}_{p}", T.or_(T.and_(pos[r, p], idle), arrive_r))
        solo_act = {
            r: T.or_(*(acts[i] for i in acts_of[r] if len(self.actions[i].unit) == 1))
            for r in range(inst.n_robots)
        }
        dock2: dict[tuple[int, int], Term] = {}
        for r, q in self.pairs:
            pair_act = T.or_(*(acts[i] for i in acts_of[r] if self.actions[i].unit == (r, q)))
            keep = T.and_(dock[r, q], T.not_(solo_act[r]), T.not_(solo_act[q]))
            dock2[r, q] = self._define(f"dock_{t + 1}_{r}_{q}", T.or_(pair_act, keep))
        return x2, pos2, dock2

    def _step_cost(
        self,
        t: int,
        acts: dict[int, Term],
        acts_of: dict[int, list[int]],
        active: Term,
        pos: dict[tuple[int, int], Term],
        dock: dict[tuple[int, int], Term],
        solo: dict[int, Term],
    ) -> StepVars:
        """The step's variables with its cost ``c_t``: each robot's approach and rest, combined by max or sum."""
        inst, T = self.inst, self.t
        sv = StepVars(acts, active, T.int_var(f"c_{t}"))
        lengths: list[Term] = []
        for r in range(inst.n_robots):
            if not acts_of[r]:
                continue
            app = T.int_var(f"app_{t}_{r}")
            rest = T.int_var(f"rest_{t}_{r}")
            sv.app[r], sv.rest[r] = app, rest
            self._robot_length(r, app, rest, acts, acts_of[r], pos, dock, solo)
            lengths.append(T.add([app, rest]))
        if inst.combine is Combine.MAX:
            for ln in lengths:
                self._assert(T.cmp("ge", sv.cost, ln))
        else:
            self._assert(T.cmp("ge", sv.cost, T.add(lengths)))
        self._assert(T.ge_const(sv.cost, 0))
        # a step that acts costs at least the cheapest action
        if self.min_step > 0:
            self._assert(T.implies(active, T.ge_const(sv.cost, self.min_step)))
        return sv

    def _robot_length(
        self,
        r: int,
        app: Term,
        rest: Term,
        acts: dict[int, Term],
        mine: list[int],
        pos: dict[tuple[int, int], Term],
        dock: dict[tuple[int, int], Term],
        solo: dict[int, Term],
    ) -> None:
        """Robot ``r``'s path in the step: ``rest`` at least its action's base (and overheads), ``app`` its approach."""
        inst, T = self.inst, self.t
        costs = inst.costs
        self._assert(T.ge_const(app, 0))
        self._assert(T.ge_const(rest, 0))
        anchors: dict[int, list[int]] = {}
        for i in mine:
            a = self.actions[i]
            anchors.setdefault(a.anchor, []).append(i)
            v = acts[i]
            self._assert(T.implies(v, T.ge_const(rest, a.base)))
            if len(a.unit) == 1 and costs.split > 0:
                self._assert(
                    T.implies(T.and_(v, T.not_(solo[r])), T.ge_const(rest, a.base + self.scaled(costs.split)))
                )
            if len(a.unit) == 2 and costs.dock > 0:
                rr, qq = a.unit
                self._assert(
                    T.implies(T.and_(v, T.not_(dock[rr, qq])), T.ge_const(rest, a.base + self.scaled(costs.dock)))
                )
        for anchor, ids in anchors.items():
            anc = T.or_(*(acts[i] for i in ids))
            lows = []
            for p in self._robot_sites(r):
                if pos[r, p] is False:
                    continue
                dpa = inst.dist[p][anchor]
                if dpa == inf:
                    self._assert(T.not_(T.and_(pos[r, p], anc)))
                    continue
                lows.append(self.scaled(dpa))
                if dpa > 0:
                    self._assert(T.implies(T.and_(pos[r, p], anc), T.ge_const(app, self.scaled(dpa))))
            # cheap propagation: the approach is at least the nearest possible start
            if lows and min(lows) > 0:
                self._assert(T.implies(anc, T.ge_const(app, min(lows))))

    def _break_symmetry(self, acts: dict[int, Term]) -> None:
        """In the first step, the lower of two interchangeable robots acts "first".

        Swapping two interchangeable robots throughout a plan gives a plan of
        the same cost, so one of each mirrored pair suffices: if the lower
        robot idles, so does the higher; if both act solo, the lower takes
        the action that comes first in a fixed order (they differ: sources
        are disjoint).
        """
        T = self.t
        options: set[tuple[tuple[int, ...], int, int]] = set()
        for a in self.actions:  # millions of actions at scale: asked as it goes
            self._tick()
            options.add((a.sources, a.anchor, a.dest))
        key = {opt: k for k, opt in enumerate(sorted(options))}
        for r, q in self.symmetric:
            of_r = [i for i in self.by_robot[r] if i in acts]
            of_q = [i for i in self.by_robot[q] if i in acts]
            self._assert(T.implies(T.not_(T.or_(*(acts[i] for i in of_r))), T.not_(T.or_(*(acts[i] for i in of_q)))))
            solo_r = [i for i in of_r if len(self.actions[i].unit) == 1]
            solo_q = [i for i in of_q if len(self.actions[i].unit) == 1]
            if not solo_r or not solo_q:
                continue

            def rank(ids: list[int]) -> Term:
                terms = []
                for i in ids:  # thousands of solo actions per robot at 75 customers: seconds, so under the deadline
                    self._tick()
                    a = self.actions[i]
                    terms.append(T.b2i(acts[i], key[a.sources, a.anchor, a.dest] + 1))
                return T.add(terms)

            both = T.and_(T.or_(*(acts[i] for i in solo_r)), T.or_(*(acts[i] for i in solo_q)))
            self._assert(T.implies(both, T.cmp("lt", rank(solo_r), rank(solo_q))))

    # ------------------------------------------------------------ earliest order
    def _order_of(
        self,
        acts: dict[int, Term],
        acts_of: dict[int, list[int]],
        src_lit: dict[int, Term],
        dock: dict[tuple[int, int], Term],
    ) -> _OrderInfo:
        """The literals of one step that the next step's order constraints read."""
        inst, T = self.inst, self.t
        busy = {r: T.or_(*(acts[i] for i in acts_of[r])) for r in range(inst.n_robots)}
        into: dict[int, list[Term]] = {s: [] for s in self.bsites}
        for i, v in acts.items():  # one pass: steps of large instances hold millions of actions
            into[self.actions[i].dest].append(v)
        dst = {s: T.or_(*vs) for s, vs in into.items()}
        solo_act = {
            r: T.or_(*(acts[i] for i in acts_of[r] if len(self.actions[i].unit) == 1)) for r in range(inst.n_robots)
        }
        unsettled = {
            r: T.or_(*(T.and_(dock[min(r, q), max(r, q)], solo_act[q]) for q in range(inst.n_robots) if q != r))
            for r in range(inst.n_robots)
        }
        return _OrderInfo(busy, dict(src_lit), dst, unsettled)

    def _earliest_order(self, acts: dict[int, Term], active: Term, before: _OrderInfo) -> None:
        """No action waits for a step it does not depend on (``earliest``).

        An action ``i`` of step ``t`` (unit ``u``, sources ``S``, destination
        ``d``) is *free* of step ``t − 1`` when no robot of ``u`` acts in it,
        none is docked to a robot that splits off in it, no site of ``S`` is
        a source or a destination of it, and ``d`` is none of its sources.
        Then ``i`` can be taken in step ``t − 1`` instead, next to that
        step's actions: its sources hold the same bundles (nothing touches
        them), its robots stand where they stand and are docked as they are
        (they and their partners did not act), step ``t − 1`` keeps its
        rules (disjoint sources, no chaining, ``d`` may be a shared
        destination), and so does what is left of step ``t`` (its sources
        and destinations were apart from ``S`` and ``d`` already, and the
        state after step ``t`` is the same). Each robot's path, with its
        encoded terms, is unchanged, except that a partner left behind by a
        split may pay no split later.

        * Under ``sum`` a step costs the sum of its robots' paths, so the
          moved plan costs no more: ``act_t_i -> ¬free(i)``.
        * Under ``max`` moving the whole step ``t`` (every action free) makes
          the two steps cost ``max(c_{t−1}, c_t) <= c_{t−1} + c_t``:
          ``active_t -> some action of step t is not free``.

        Moving shortens no plan's horizon, and an emptied step ``t`` lets
        the later steps move down one (idle steps last). Each move lowers
        the sum of the actions' step indices, so repeating ends at a plan
        that satisfies every constraint here and costs no more; swapping two
        interchangeable robots throughout keeps that (their actions mirror
        each other), so the symmetry breaking of step 0 still finds it. The
        scaled optimum is unchanged; the plans removed are reorderings.
        """
        T = self.t
        terms: dict[int, Term] = {}
        for i, v in acts.items():
            self._tick()
            a = self.actions[i]
            tied = [before.busy[r] for r in a.unit] + [before.unsettled[r] for r in a.unit]
            tied += [before.src[s] for s in a.sources] + [before.dst[s] for s in a.sources]
            tied.append(before.src[a.dest])
            bound = T.or_(*tied)
            if self.inst.combine is Combine.SUM:
                self._assert(T.implies(v, bound))
            else:
                terms[i] = T.and_(v, bound)
        if terms:
            self._assert(T.implies(active, T.or_(*terms.values())))

    # ------------------------------------------------------------ static bounds
    def _step_bounds(self, src: dict[int, list[int]], src_lit: dict[int, Term], cost: Term) -> None:
        """Lower bounds on one step's cost from the sites it moves (``static_bounds``).

        Every chosen action ``i`` makes each robot of its unit pay
        ``app + rest >= base_i`` (``rest >= base_i``, ``app >= 0``, encoded),
        and ``c`` is at least each robot's path (``max``) or their sum (``sum``).

        * *Per source* (``max``): a source ``s`` of the step is a source of
          one chosen action, so ``src_s -> c >= leave(s)``, the least ``base``
          of the step's actions that move ``s``.
        * *Shares* (both combines): give each source ``s`` the share
          ``share(s) = min_i floor(|unit_i| · base_i / |S_i|)`` over the
          actions moving it. The sources of a step are partitioned among the
          chosen actions (each site is a source of at most one), so
          ``Σ_s share(s)·src_s <= Σ_i |unit_i|·base_i <= Σ_r (app_r + rest_r)``,
          which is at most ``c`` under ``sum`` and at most ``m·c`` under
          ``max`` (``m`` robots, each acting robot's path at most ``c``).

        Every term is an integer the encoding itself bounds (no rounding
        argument needed): both are implied by the constraints of the step.
        """
        T = self.t
        lits: list[Term] = []
        shares: list[int] = []
        for s in self.bsites:
            ids = src[s]
            if not ids or src_lit[s] is False:
                continue
            low = min(self.actions[i].base for i in ids)
            if low > 0 and self.inst.combine is Combine.MAX:
                self._assert(T.implies(src_lit[s], T.ge_const(cost, low)))
            share = min(len(a.unit) * a.base // len(a.sources) for i in ids for a in (self.actions[i],))
            if share > 0:
                lits.append(src_lit[s])
                shares.append(share)
        if len(lits) < 2 and self.inst.combine is Combine.MAX:
            return  # one source: the per-source bound says as much
        moved = T.add([T.b2i(v, w) for v, w in zip(lits, shares, strict=True)])
        if not lits:
            return
        if self.inst.combine is Combine.MAX:
            self._assert(T.cmp("ge", T.mul(self.inst.n_robots, cost), moved))
        else:
            self._assert(T.cmp("ge", cost, moved))

    def _slack(self, steps: int) -> int:
        """Scaled units a bound on ``steps`` steps gives up: every robot's rounding, and float error.

        The encoded cost of a robot's path undershoots its true length by
        less than one unit per rounded term (``rounding_units``), so the
        encoded sum of all robots' paths over ``steps`` steps is at least the
        true sum × scale less ``steps · robots · terms``; under ``max`` the
        encoded step cost is at least each path, so this also covers one
        robot's rounding. Two more units cover the float evaluation of
        ``dist`` (its triangle inequality holds to within far less).
        """
        per_robot = 2 + (1 if (self.inst.costs.dock > 0 or self.inst.costs.split > 0) else 0)
        return steps * self.inst.n_robots * per_robot + 2

    def _approach_var(self, t: int, s: int) -> Term:
        """``ap_t_s``: a lower bound on the distance from the nearest robot to site ``s`` in state ``t``.

        Order encoding over the robots' one-hot positions: for each distance
        ``v`` from a robot site to ``s``, if no robot stands at a site closer
        than ``v``, then ``ap >= floor(v · scale)``. ``ap`` is bounded from
        below only, so every model of the rest extends (``ap`` at the scaled
        distance of the nearest robot, rounded down, satisfies every
        constraint), and any value a model gives it is at least that.
        """
        key = (t, s)
        if key in self._approach:
            return self._approach[key]
        T, inst = self.t, self.inst
        pos = self.pos[t]
        sites = {p for r in range(inst.n_robots) for p in self._robot_sites(r)}
        levels = sorted({inst.dist[p][s] for p in sites if 0 < inst.dist[p][s] < inf})
        ap = T.int_var(f"ap_{t}_{s}")
        self._assert(T.ge_const(ap, 0))
        for v in levels:
            near = T.or_(
                *(pos[r, p] for r in range(inst.n_robots) for p in self._robot_sites(r) if inst.dist[p][s] < v)
            )
            if near is True:
                break
            self._assert(T.implies(T.not_(near), T.ge_const(ap, self.scaled(v))))
        self._approach[key] = ap
        return ap

    def remaining_bounds(self, lit: Term) -> None:
        """Admissible bounds on the cost of the steps left, under the goal literal ``lit`` of the last step.

        ``rem_H_t`` (``H`` the horizon) is the scaled cost of steps
        ``t .. H-1``, defined by ``rem_t = c_t + rem_{t+1}`` (``rem_0`` is the
        plan's total). Let ``A_o`` be the sites the goal lets object ``o`` end
        at (:func:`~mocct_smt.encode.goal.required_sites`), ``w_o(s)`` the
        distance from ``s`` to the nearest of them. With the hulls metric
        (:meth:`_hulls_metric`), a tow moves each bundle of its skim set no
        farther than each robot's path (``dist(s, d) <= g(S)/2 + dist(a, d)``
        for ``s ∈ S``, as ``g(S) >= 2·dist(a, s)``). Two bounds:

        * *Delivery* (both combines): an object ``o`` at ``s ∉ A_o`` in state
          ``t`` still travels, in hops of distinct later steps (no chaining
          within a step), at least ``w_o(s)``; the robot of its first hop
          first gets from where it stands to ``s``, in the steps where it
          acts up to that hop. Every step costs at least each acting robot's
          path, and the legs chain by the triangle inequality, so
          ``rem_t >= ap_t_s + w_o(s)`` (:meth:`_approach_var`: the nearest
          robot's distance). An object with ``w_o(s) = inf`` is never at ``s``.
        * *Transport work*: a unit ``u`` that moves bundles of mass at most
          ``cap_u`` (exact mass units) pays ``|u|·(g(S) + dist(a, d))`` in
          all its robots' paths, and moves each of its bundles at most
          ``g(S) + dist(a, d)``: so ``Σ_o m_o·(distance o moves) <=
          (cap_u / |u|)·(its robots' paths)``. Over the steps left every
          ``o`` moves at least ``w_o(x_t(o))``, hence the sum of all robots'
          paths is at least ``ρ·Σ_o m_o·w_o(x_t(o))``, ``ρ = min_u |u|/cap_u``
          over the unit kinds that can move something. That sum is the
          remaining cost under ``sum``, and at most ``m`` times it under
          ``max`` (``m`` robots).

        Each bound is a true lower bound in distance units, scaled and
        rounded down term by term, less :meth:`_slack` (the encoding's own
        rounding over the steps left): so it stays below the encoded cost of
        every plan, and the bounds are implied: a plan of the horizon
        satisfies them, the question's answer does not change.
        """
        T, inst = self.t, self.inst
        H = self.horizon
        if H == 0:
            return
        rem = [T.int_var(f"rem_{H}_{t}") for t in range(H)]
        for t in range(H):
            rest = [self.steps[t].cost] + ([rem[t + 1]] if t + 1 < H else [])
            self._assert(T.cmp("eq", rem[t], T.add(rest)))
        if not self.allowed:
            return
        d = inst.dist
        to_allowed = {o: {s: min(d[s][a] for a in A) for s in self.bsites if s not in A} for o, A in self.allowed.items()}
        metric = self._hulls_metric()
        rho = self._transport_rate() if metric else None
        phi = self._distance_to_ends() if metric else None
        for t in range(H):
            self._tick()
            slack = self._slack(H - t)
            x = self.x[t]
            work: list[Term] = []
            for s in self.bsites:
                needs: dict[int, list[Term]] = {}
                for o, ws in to_allowed.items():
                    if s not in ws or x[o, s] is False:
                        continue
                    w = ws[s]
                    if w == inf:
                        self._assert(T.implies(lit, T.not_(x[o, s])))
                        continue
                    if not metric:
                        continue
                    needs.setdefault(self.scaled(w), []).append(x[o, s])
                    if rho is not None:
                        k = floor(float(rho * inst.mass_units[o]) * w * self.scale) - 1
                        if k > 0:
                            work.append(T.b2i(x[o, s], k))
                if not needs:
                    continue
                ap = self._approach_var(t, s)
                for need, xs in needs.items():
                    cond = T.and_(lit, T.or_(*xs))
                    if cond is False:
                        continue
                    self._assert(T.implies(cond, T.cmp("ge", T.sub(rem[t], ap), T.num(need - slack))))
            lhs = rem[t] if inst.combine is Combine.SUM else T.mul(inst.n_robots, rem[t])
            if work:
                self._assert(T.implies(lit, T.cmp("ge", T.add([lhs, T.num(slack)]), T.add(work))))
            if rho is not None and phi is not None:
                self._return_trips(t, lit, lhs, slack, rho, phi, to_allowed)
            if phi is not None:
                self._group_bound(t, lit, rem[t], slack, phi)

    def _distance_to_ends(self) -> dict[int, float] | None:
        """``φ(p) = dist(p, E)``, ``E`` the union of the allowed sites, for every robot site; None if ``dist`` is not symmetric."""
        inst = self.inst
        ends = set().union(*self.allowed.values())
        sites = sorted({p for r in range(inst.n_robots) for p in self._robot_sites(r)} | set(self.bsites))
        d = inst.dist
        if any(d[a][b] != d[b][a] for a in sites for b in sites):
            return None
        return {p: min(d[p][e] for e in ends) for p in sites}

    def _return_trips(
        self, t: int, lit: Term, lhs: Term, slack: int, rho: Fraction, phi: dict[int, float],
        to_allowed: dict[int, dict[int, float]],
    ) -> None:
        """Transport work with the way back: ``lhs + slack + Σ_r ⌈φ(pos_r)⌉ ≥ Σ_o ⌊ρ·m_o·(w_o + φ)(x_t(o))⌋``.

        ``lhs`` is ``rem_t`` (``sum``) or ``m·rem_t`` (``max``), at least the
        robots' paths over the steps left. Reduced lengths (the telescoping
        argument of the delivery-group bound, re-made here for a linear
        form): with ``φ = dist(·, E)`` and ``dist`` symmetric, a robot of a
        unit with anchor ``a``, skim set ``S`` and destination ``d`` pays
        ``ℓ ≥ dist(pos, a) + κ_u - φ(a) + φ(d)`` hence ``ℓ ≥ κ_u + φ(d) - φ(pos)``,
        where ``κ_u = g(S) + dist(a, d) + φ(a) - φ(d)``. Over the steps left
        each robot's ``φ`` terms telescope to at least ``-φ(pos_t)``, so
        the robots' paths are at least ``Σ_u |u|·κ_u - Σ_r φ(pos_t(r))``.
        Each bundle ``x ∈ S`` moves by a reduced length ``dist(x, d) + φ(x)
        - φ(d) <= κ_u`` (``dist(x, a) <= g(S)/2``, so ``dist(x, d) <= g/2 +
        dist(a, d)`` and ``φ(x) <= φ(a) + g/2``), so ``|u|·κ_u >= ρ·Σ (mass ×
        reduced length moved)`` as in the transport bound, and the reduced
        lengths along an object's hops add up (they telescope) to at least
        ``dist(x_t(o), e) + φ(x_t(o)) >= w_o + φ`` at its end ``e ∈ A_o ⊆ E``.
        Idle robots and unconstrained objects add terms ``>= 0``.
        """
        T, inst = self.t, self.inst
        x, pos = self.x[t], self.pos[t]
        work: list[Term] = []
        for o, ws in to_allowed.items():
            for s, w in ws.items():
                if x[o, s] is False or w == inf:
                    continue
                k = floor(float(rho * inst.mass_units[o]) * (w + phi[s]) * self.scale) - 1
                if k > 0:
                    work.append(T.b2i(x[o, s], k))
        if not work:
            return
        stands = self._standing(t, phi)
        if stands is None:
            return
        back = [T.b2i(pos[r, p], self.scaled(phi[p]) + 1) for r, p in stands if phi[p] > 0]
        self._assert(T.implies(lit, T.cmp("ge", T.add([lhs, T.num(slack), *back]), T.add(work))))

    def _standing(self, t: int, phi: dict[int, float]) -> list[tuple[int, int]] | None:
        """Where each robot may stand in state ``t`` (robot, site); None if one may stand where ``E`` is out of reach.

        The bounds with the way back telescope ``φ`` over each robot's path:
        from a site with ``φ = inf`` that gives nothing.
        """
        inst, pos = self.inst, self.pos[t]
        stands = [(r, p) for r in range(inst.n_robots) for p in self._robot_sites(r) if pos[r, p] is not False]
        return None if any(phi[p] == inf for _, p in stands) else stands

    def _load_potentials(self, phi: dict[int, float]) -> list[dict[tuple[int, int], float]]:
        """The delivery groups' load potentials (:mod:`mocct_smt.encode.groups`), computed once; [] where they do not apply.

        Two families, each a valid bound on its own: one best at the initial
        state, one best on every load alike (the bundles merged later).
        """
        if self._potentials is not None:
            return self._potentials
        self._potentials = []
        ends = frozenset().union(*self.allowed.values())
        prices = group_prices(self.inst, ends, phi) if self.group_bound else None
        if prices is None:
            return self._potentials
        s0 = initial_state(self.inst)
        start: dict[int, int] = {}
        for o in self.allowed:
            start[s0.obj_site[o]] = start.get(s0.obj_site[o], 0) + self.inst.mass_units[o]
        for weights in ({(x, m): 1.0 for x, m in start.items()}, None):
            pot = load_potentials(prices, sorted(self.allowed), weights)
            if pot:
                self._potentials.append(pot)
        return self._potentials

    def _group_bound(self, t: int, lit: Term, rem: Term, slack: int, phi: dict[int, float]) -> None:
        """Delivery groups: ``rem_t + slack + Σ_r ⌈a_s φ(pos_r)⌉ ≥ Σ_x ⌊P(x, load_t(x))⌋``, for each family of ``P``.

        ``P`` are the load potentials of :mod:`mocct_smt.encode.groups`
        (argued there): over any state, the sum of ``P`` over the hubs'
        loads of constrained mass, less ``a_s Σ_r φ(pos_r)``, is at most the
        cost of every plan from it. ``pot_t_x`` is bounded from below only,
        by ``load ≥ λ -> pot ≥ ⌊P(x, λ)·scale⌋`` (``P`` non-decreasing in the
        load), so every model of the rest extends, and the encoded ``rem_t``
        is at least the true remaining cost × scale less ``slack``.
        """
        families = self._load_potentials(phi)
        if not families:
            return
        T, inst = self.t, self.inst
        pos = self.pos[t]
        stands = self._standing(t, phi)
        if stands is None:
            return
        a_s = 1.0 / inst.n_robots if inst.combine is Combine.MAX else 1.0
        back = [T.b2i(pos[r, p], ceil(a_s * phi[p] * self.scale)) for r, p in stands if phi[p] > 0]
        for k, pot in enumerate(families):
            parts = self._potential_terms(t, pot, f"pot{k}")
            if parts:
                self._assert(T.implies(lit, T.cmp("ge", T.add([rem, T.num(slack), *back]), T.add(parts))))

    def _potential_terms(self, t: int, pot: dict[tuple[int, int], float], name: str) -> list[Term]:
        """One ``pot_t_x`` per hub: at least ``⌊P(x, λ)·scale⌋`` when the constrained mass at ``x`` is at least ``λ``."""
        T, inst, x = self.t, self.inst, self.x[t]
        levels: dict[int, list[tuple[int, int]]] = {}
        for (h, load), v in pot.items():
            if self.scaled(v) > 0:
                levels.setdefault(h, []).append((load, self.scaled(v)))
        parts: list[Term] = []
        for h, steps in sorted(levels.items()):
            here = [(x[o, h], inst.mass_units[o]) for o in sorted(self.allowed) if x[o, h] is not False]
            if not here:
                continue
            v = T.int_var(f"{name}_{self.horizon}_{t}_{h}")
            self._assert(T.ge_const(v, 0))
            load = T.add([T.b2i(b, m) for b, m in here])
            for need, low in sorted(steps):
                self._assert(T.implies(T.cmp("ge", load, T.num(need)), T.ge_const(v, low)))
            parts.append(v)
        return parts

    def _transport_rate(self) -> Fraction | None:
        """``ρ = min_u |u| / cap_u`` over the unit kinds that can move an object (per exact mass unit), or None."""
        inst = self.inst
        lightest = min(inst.mass_units) if inst.mass_units else None
        if lightest is None:
            return None
        rates: list[Fraction] = []
        if inst.mode.allows_solo:
            rates += [Fraction(1, c) for c in inst.solo_capacity_units if c >= lightest]
        if inst.mode.allows_pairs and inst.n_robots >= 2 and inst.pair_capacity_units >= lightest:
            rates.append(Fraction(2, inst.pair_capacity_units))
        return min(rates) if rates else None

    def cost_to_go(self, lit: Term) -> None:
        """Admissible bounds on the remaining cost, under the goal literal of the last step.

        An object the goal requires at site ``g`` that stands at ``s`` after
        step ``t`` must still travel to ``g``: through a chain of transfers,
        each paid in full by the step that makes it, whose lengths add up to
        at least ``dist(s, g)`` (distances are metric). So the steps after
        ``t`` cost at least ``dist(s, g)``, whatever the combine.
        """
        T, inst = self.t, self.inst
        H = self.horizon
        for t in range(H):
            suffix = T.add([sv.cost for sv in self.steps[t:]])
            for o, g in self.forced:
                lows: dict[int, list[Term]] = {}
                for s in self.bsites:
                    xs = self.x[t][o, s]
                    if xs is False or s == g:
                        continue
                    # each later step rounds its own terms down: allow one unit per step
                    need = self.scaled(inst.dist[s][g]) - (H - t) if inst.dist[s][g] != inf else None
                    if need is None:
                        self._assert(T.implies(lit, T.not_(xs)))
                        continue
                    if need > 0:
                        lows.setdefault(need, []).append(xs)
                for need, xs_list in lows.items():
                    self._assert(T.implies(T.and_(lit, T.or_(*xs_list)), T.ge_const(suffix, need)))

    # ------------------------------------------------------------ goal, objective
    def goal(self, t: int) -> Term:
        """The goal formula over state ``t`` (a Python bool when decided)."""
        x = self.x[t]
        bs = set(self.bsites)

        def at(o: int, s: int) -> Term:
            return x[o, s] if s in bs else False

        comp = GoalCompiler(self.t, at, self.inst.object_index, self.inst.site_index, self.inst.exact_masses)
        return comp.formula(self._goal_node)

    def goal_literal(self) -> Term:
        """A literal that, assumed, makes the goal hold after the last step."""
        t = self.horizon
        lit = self.t.bool_var(f"goal_{t}")
        self._assert(self.t.implies(lit, self.goal(t)))
        self.goal_lits.append(lit)
        if self.forced:
            self.cost_to_go(lit)
        if self.static_bounds:
            self.remaining_bounds(lit)
        return lit

    def total(self) -> Term:
        """The scaled plan cost over the steps encoded so far."""
        return self.t.add([s.cost for s in self.steps])

    # ------------------------------------------------------------ decoding
    def operation(self, i: int) -> Operation:
        """Action ``i`` as the step model's :class:`~mocct_smt.steps.Operation`."""
        a = self.actions[i]
        return Operation(a.unit, a.sources, a.anchor, a.dest)

    def decode(self, is_true: Callable[[Term], bool]) -> tuple[Step, ...]:
        """The plan (idle steps dropped) of a model, given its truth test."""
        plan: list[Step] = []
        for sv in self.steps:
            ops = [self.operation(i) for i, v in sv.acts.items() if is_true(v)]
            if ops:
                plan.append(tuple(sorted(ops)))
        return tuple(plan)

    def scaled_cost(self, plan: Sequence[Step]) -> int:
        """The encoding's (scaled, rounded-down) cost of a plan: its tight minimum."""
        return scaled_plan_cost(self.inst, plan, self.scale)

    def scaled_step_cost(self, state: State, step: Step) -> int:
        """The least value the encoding allows ``c[t]`` for ``step`` taken from ``state``."""
        return _scaled_step_cost(self.inst, state, step, self.scale)

    def rounding_units(self, horizon: int) -> int:
        """An upper bound on (true cost × scale − scaled cost) of any plan of ``horizon`` steps (:func:`rounding_units`)."""
        return rounding_units(self.inst, horizon)

    def rounding_slack(self, horizon: int) -> float:
        """An upper bound on (true cost − scaled cost / scale) of any plan, in distance units."""
        return self.rounding_units(horizon) / self.scale
