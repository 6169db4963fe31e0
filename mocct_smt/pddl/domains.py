"""The lifted MOCCT domains: one ``domain.pddl`` (classical) and one
``domain-numeric.pddl`` (numeric), the same for every instance.

The domains are a unified-planning model (:func:`add_domain`: user types,
fluents, lifted actions with parameters); unified-planning's ``PDDLWriter``
writes them (:mod:`mocct_smt.pddl.lifted`, :func:`~mocct_smt.pddl.lifted.shared_domain_text`).

Both keep the step structure of the ground export (:mod:`.problem`): the
units of a step are committed one after the other — a robot *drives* to the
unit's anchor (``approach``, ``approach-left``, ``approach-docked``,
``leave``), which only commits it; then the unit's *transfer* happens
(``solo``/``solosplit``, or ``pair-begin``/``dock-begin``, one ``gather`` per
further member of the skim set, ``pair-finish``) — and ``next`` closes the
step. A robot has no position while it is committed (``rat`` is deleted by the
drive and set at the destination by the transfer), so nothing can move it in
between; in the step model the unit happens with the robot where it was.

Inequalities (``:equality``) between parameters of one type, and every
deleted atom also in the precondition, let the planners' invariant synthesis
find the mutex groups (a robot is at one site
or committed to one anchor, a site has one level, an object is at one site).

Instance data is static: ``road p a`` (a robot at ``p`` may drive to the
bundle site ``a``), ``link a d`` (a bundle may move from ``a`` to ``d``), skim
sets as objects (``anchor``, ``nextmember`` chain, ``lastmember``; ``canskim``
says which pair may skim which), and the costs as static functions (``dist``,
``splitdist`` = dist + split, ``solocost`` = dist + hook, ``paircost`` =
2 (g(S) + dist(a, d)), ``dockcost`` = 2 dock) — each action has one cost
term, as Fast Downward needs.

Classical variant: a site's bundle has a mass *level* (``lev``); levels are
the integer subset sums of the object masses up to the largest capacity, plus
one level "heavy" above; ``plus a b c`` is the addition table (saturating at
heavy), ``solofits``/``pairfits`` the capacities. A pair carries the level it
has gathered so far (``carry``). At most one pair gathers at a time
(``idle``), and no step ends, and no plan ends, while one gathers.

Numeric variant: ``mass``/``num`` of a site are numeric fluents (masses in
integer units of the instance's mass grid), ``carried`` the pair's load, the
capacities ``solocap``/``paircap``. It also tracks, for ``combine: max``,
each robot's path length in the step (``plen``) and the step's largest
(``stepmax``), raised by conditional effects when a unit finishes; ``next``
and ``finish`` add the weighted step maximum to the total:
``total-cost`` grows by ``wsum`` × every path length and ``wmax`` × every
step's maximum, with ``wsum, wmax`` = 1, 0 under ``sum`` and 0, 1 under
``max`` (static functions in the problem). A plan ends with ``finish``.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

__all__ = ["DOMAIN_NAMES", "LiftedDomain", "add_domain"]

#: The PDDL domain name of each variant (``numeric`` → name).
DOMAIN_NAMES = {False: "mocct", True: "mocct-numeric"}

# The two variants' fluents, in the order the domain file lists them:
# (name, parameters as "name:type ...", value type "bool" or "int").
# First the state both variants declare (where robots and objects are, the
# step bookkeeping), then each variant's own, then which units, skim sets and
# members exist (static), then the numbers.
_STATE = [
    ("in", "o:item s:site"), ("rat", "r:robot s:site"), ("docked", "r:robot q:robot"), ("solo", "r:robot"),
    ("free", "r:robot"), ("committed", "r:robot a:site"), ("pending", "r:robot q:robot"), ("waiting", "q:robot"),
    ("acted", "r:robot"), ("leftalone", "r:robot"), ("srcused", "s:site"), ("dstused", "s:site"),
]
_UNITS = [
    ("maysolo", "r:robot"), ("pairunit", "r:robot q:robot"), ("maydock", "r:robot q:robot"),
    ("canskim", "r:robot q:robot m:skimset"), ("anchor", "m:skimset a:site"),
    ("nextmember", "m:skimset s:site t:site"), ("lastmember", "m:skimset s:site"),
]
_STEPS = [("step", "k:stepno"), ("succ", "k:stepno k2:stepno"), ("road", "p:site a:site"), ("link", "a:site d:site")]
_CLASSICAL = [
    ("lev", "s:site l:level"), ("carry", "l:level"), ("skimming", "r:robot"), ("gset", "m:skimset"),
    ("gat", "s:site"), ("gdest", "d:site"), ("idle", ""), *_STEPS,
    ("zero", "l:level"), ("nonzero", "l:level"), ("plus", "a:level b:level c:level"),
    ("solofits", "r:robot l:level"), ("pairfits", "l:level"),
]
_NUMERIC = [("gathering", "r:robot q:robot m:skimset s:site d:site"), ("idle", ""), ("running", ""), *_STEPS]
_CLASSICAL_FUNCTIONS = [
    ("dist", "p:site a:site"), ("splitdist", "p:site a:site"), ("solocost", "a:site d:site"),
    ("paircost", "m:skimset d:site"), ("dockcost", ""),
]
_NUMERIC_FUNCTIONS = [
    ("total-cost", ""), ("mass", "s:site"), ("num", "s:site"), ("carried", "r:robot"), ("solocap", "r:robot"),
    ("paircap", ""), ("plen", "r:robot"), ("stepmax", ""), ("wsum", ""), ("wmax", ""),
    ("dist", "p:site a:site"), ("splitdist", "p:site a:site"), ("solocost", "a:site d:site"),
    ("unitcost", "m:skimset d:site"), ("dock", ""),
]


def _signature(spec: str) -> list[tuple[str, str]]:
    return [tuple(x.split(":")) for x in spec.split()]  # type: ignore[misc]


class LiftedDomain:
    """The lifted domain's types, fluents and actions, added to a UP problem.

    Attributes
    ----------
    numeric
        Which variant.
    types
        Type name → UP user type.
    fluents
        Fluent name → UP fluent (predicates are Boolean, functions integer).
    costs
        Action → its cost expression (classical variant: the action costs of
        the metric; empty in the numeric variant, which increases the
        ``total-cost`` fluent in the effects).
    """

    def __init__(self, problem: Any, numeric: bool) -> None:
        from unified_planning.model import Fluent

        env = problem.environment
        self.problem, self.numeric, self.env = problem, numeric, env
        self.em, tm = env.expression_manager, env.type_manager
        names = ["robot", "site", "item"] + ([] if numeric else ["level"]) + ["stepno", "skimset"]
        self.types: dict[str, Any] = {t: tm.UserType(t) for t in names}
        self.fluents: dict[str, Any] = {}
        preds = _STATE + (_NUMERIC if numeric else _CLASSICAL) + _UNITS
        funcs = _NUMERIC_FUNCTIONS if numeric else _CLASSICAL_FUNCTIONS
        for kind, specs in ((tm.BoolType(), preds), (tm.IntType(), funcs)):
            for name, spec in specs:
                sig = {p: self.types[t] for p, t in _signature(spec)}
                f = Fluent(name, kind, environment=env, **sig)
                problem.add_fluent(f, default_initial_value=False if kind.is_bool_type() else 0)
                self.fluents[name] = f
        self.costs: dict[Any, Any] = {}
        for name, build in (_NUMERIC_ACTIONS if numeric else _CLASSICAL_ACTIONS):
            act = _Act(self, name, build[0])
            build[1](act, self.f)
            problem.add_action(act.action)
            if not numeric:
                self.costs[act.action] = act.cost if act.cost is not None else self.em.Int(0)

    def f(self, name: str, *args: Any) -> Any:
        """The fluent ``name`` applied to ``args`` (parameters, variables or objects)."""
        return self.fluents[name](*args)


class _Act:
    """One lifted action being built: its parameters by name, and short ways
    to add preconditions and effects."""

    def __init__(self, dom: LiftedDomain, name: str, spec: str) -> None:
        from unified_planning.model import InstantaneousAction

        self.dom = dom
        params = {p: dom.types[t] for p, t in _signature(spec)}
        self.action = InstantaneousAction(name, _env=dom.env, **params)
        self._params = {p: self.action.parameter(p) for p in params}
        self.cost: Any = None

    def __getattr__(self, name: str) -> Any:  # the parameters: act.r, act.a, ...
        p = self.__dict__.get("_params", {})
        if name in p:
            return p[name]
        raise AttributeError(name)

    def pre(self, *conds: Any) -> None:
        for c in conds:
            self.action.add_precondition(c)

    def distinct(self, *pairs: str) -> None:
        """``(not (= ?x ?y))`` for each ``"x y"``."""
        em = self.dom.em
        for pair in pairs:
            x, y = pair.split()
            self.action.add_precondition(em.Not(em.Equals(self._params[x], self._params[y])))

    def add(self, *atoms: Any) -> None:
        for a in atoms:
            self.action.add_effect(a, True)

    def delete(self, *atoms: Any) -> None:
        for a in atoms:
            self.action.add_effect(a, False)

    def when(self, cond: Any, fluent: Any, value: Any, forall: Iterable[Any] = ()) -> None:
        self.action.add_effect(fluent, value, cond, forall=tuple(forall))

    def assign(self, fluent: Any, value: Any) -> None:
        self.action.add_effect(fluent, value)

    def increase(self, fluent: Any, value: Any) -> None:
        self.action.add_increase_effect(fluent, value)

    def move(self, src: Any, dst: Any) -> None:
        """Every object at ``src`` goes to ``dst``: ``(forall (?o - item) (when (in ?o src) ...))``."""
        from unified_planning.model import Variable

        o = Variable("o", self.dom.types["item"], self.dom.env)
        f = self.dom.f
        self.when(f("in", o, src), f("in", o, src), False, (o,))
        self.when(f("in", o, src), f("in", o, dst), True, (o,))

    def drive_ok(self) -> None:
        """Drives that cannot lead to a transfer in the step are dropped (classical
        variant): to an anchor already used in the step (its unit could not act
        there), and by a robot that acted in the step (it could act only in a
        later step, where the same drive costs the same). Every step still
        serialises (each unit's drives right before its transfer), so no
        optimum is lost; the planner sees fewer interleavings."""
        em, f = self.dom.em, self.dom.f
        self.pre(em.Not(f("acted", self.r)), em.Not(f("srcused", self.a)), em.Not(f("dstused", self.a)))

    def step_rules(self, src: Any, dst: Any) -> None:
        """The source is unused in the step, and neither source nor destination of
        another unit's; the destination no other unit's source."""
        em, f = self.dom.em, self.dom.f
        self.pre(em.Not(f("srcused", src)), em.Not(f("dstused", src)), em.Not(f("srcused", dst)))


# --------------------------------------------------------------------- classical

Build = tuple[str, Any]


def _c_approach(left: bool) -> Build:
    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        lft = f("leftalone", a.r)
        a.pre(f("solo", a.r), f("free", a.r), f("rat", a.r, a.p), f("road", a.p, a.a), lft if left else em.Not(lft))
        a.drive_ok()
        a.delete(f("free", a.r), f("rat", a.r, a.p))
        a.add(f("committed", a.r, a.a))
        a.cost = f("splitdist" if left else "dist", a.p, a.a)

    return "r:robot p:site a:site", build


def _c_leave(a: _Act, f: Any) -> None:
    a.distinct("r q")
    a.pre(f("docked", a.r, a.q), f("docked", a.q, a.r), f("maysolo", a.r), f("free", a.r), f("free", a.q),
          f("rat", a.r, a.p), f("road", a.p, a.a))
    a.drive_ok()
    a.delete(f("docked", a.r, a.q), f("docked", a.q, a.r))
    a.add(f("pending", a.r, a.q), f("waiting", a.q))
    a.delete(f("free", a.r), f("free", a.q), f("rat", a.r, a.p))
    a.add(f("committed", a.r, a.a))
    a.cost = f("splitdist", a.p, a.a)


def _c_approach_docked(a: _Act, f: Any) -> None:
    a.distinct("r q")
    a.pre(f("docked", a.r, a.q), f("free", a.r), f("rat", a.r, a.p), f("road", a.p, a.a))
    a.drive_ok()
    a.delete(f("free", a.r), f("rat", a.r, a.p))
    a.add(f("committed", a.r, a.a))
    a.cost = f("dist", a.p, a.a)


def _c_tow(split: bool) -> Build:
    """A solo robot tows the bundle at a to d; ``tow-split``: the robot left its
    partner q in this step (q becomes solo)."""

    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        if split:
            a.distinct("r q", "a d")
            a.pre(f("pending", a.r, a.q), f("waiting", a.q))
        else:
            a.distinct("a d")
            a.pre(f("solo", a.r))
        a.pre(f("committed", a.r, a.a), em.Not(f("acted", a.r)), f("link", a.a, a.d),
              f("lev", a.a, a.la), f("nonzero", a.la), f("solofits", a.r, a.la), f("zero", a.lz),
              f("lev", a.d, a.ld), f("plus", a.la, a.ld, a.ln))
        a.step_rules(a.a, a.d)
        if split:
            a.delete(f("pending", a.r, a.q), f("waiting", a.q))
            a.add(f("solo", a.r), f("solo", a.q), f("free", a.q), f("leftalone", a.q))
        a.delete(f("committed", a.r, a.a))
        a.add(f("rat", a.r, a.d), f("free", a.r), f("acted", a.r), f("srcused", a.a), f("dstused", a.d))
        a.delete(f("lev", a.a, a.la))
        a.add(f("lev", a.a, a.lz))
        a.delete(f("lev", a.d, a.ld))
        a.add(f("lev", a.d, a.ln))
        a.move(a.a, a.d)
        a.cost = f("solocost", a.a, a.d)

    robots = "r:robot q:robot" if split else "r:robot"
    return f"{robots} a:site d:site la:level ld:level ln:level lz:level", build


# The pair unit being gathered, as one atom per role (the robots, the skim
# set, the member reached, the destination, the carried level) rather than one
# atom over all five: at most one pair gathers at a time (``idle``), and with one
# role per atom the translator finds the invariants {idle, gset(m)},
# {idle, gat(s)}, {idle, gdest(d)}, {idle, carry(l)} and encodes each as one
# finite-domain variable; a five-place atom is not an invariant it can
# express, and each of its groundings became a binary variable of its own
# (188 of 210 variables on a four-object instance, which made SymK's BDDs slow).
# ``gather`` and ``pair-finish`` also need ``canskim ?r ?q ?m`` (held for r < q
# only): the robots in the order ``pair-begin``/``dock-begin`` used, so the
# plan names the unit the same way throughout (and no mirrored groundings).
def _gathering(a: _Act, f: Any, at: Any) -> list[Any]:
    return [f("skimming", a.r), f("skimming", a.q), f("gset", a.m), f("gat", at), f("gdest", a.d)]


def _c_begin(dock: bool) -> Build:
    """A docked pair (``pair-begin``), or two solo robots that dock
    (``dock-begin``; not if a partner left them this step), start skimming
    the skim set m (anchor a) towards d."""

    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        a.distinct("r q", "a d")
        a.pre(f("idle"))
        if dock:
            a.pre(f("solo", a.r), f("solo", a.q), f("maydock", a.r, a.q))
        else:
            a.pre(f("docked", a.r, a.q), f("pairunit", a.r, a.q))
        a.pre(f("canskim", a.r, a.q, a.m), f("anchor", a.m, a.a))
        if dock:
            a.pre(em.Not(f("leftalone", a.r)), em.Not(f("leftalone", a.q)))
        a.pre(f("committed", a.r, a.a), f("committed", a.q, a.a), em.Not(f("acted", a.r)), em.Not(f("acted", a.q)),
              f("link", a.a, a.d), f("lev", a.a, a.la), f("nonzero", a.la), f("pairfits", a.la), f("zero", a.lz))
        a.step_rules(a.a, a.d)
        a.delete(f("idle"))
        a.add(f("acted", a.r), f("acted", a.q), f("srcused", a.a), f("dstused", a.d))
        if dock:
            a.delete(f("solo", a.r), f("solo", a.q))
            a.add(f("docked", a.r, a.q), f("docked", a.q, a.r))
        a.delete(f("lev", a.a, a.la))
        a.add(f("lev", a.a, a.lz), f("carry", a.la), *_gathering(a, f, a.a))
        a.move(a.a, a.d)
        if dock:
            a.cost = f("dockcost")

    return "r:robot q:robot m:skimset a:site d:site la:level lz:level", build


def _c_gather(a: _Act, f: Any) -> None:
    """The skimming pair gathers the next member t of its skim set."""
    em = a.dom.em
    a.distinct("r q", "t d", "s t")
    a.pre(*_gathering(a, f, a.s), f("canskim", a.r, a.q, a.m), f("nextmember", a.m, a.s, a.t), f("carry", a.lc),
          f("lev", a.t, a.lt), f("nonzero", a.lt), f("plus", a.lc, a.lt, a.ln), f("pairfits", a.ln), f("zero", a.lz),
          em.Not(f("srcused", a.t)), em.Not(f("dstused", a.t)))
    a.delete(f("gat", a.s))
    a.add(f("gat", a.t))
    a.delete(f("carry", a.lc))
    a.add(f("carry", a.ln), f("srcused", a.t))
    a.delete(f("lev", a.t, a.lt))
    a.add(f("lev", a.t, a.lz))
    a.move(a.t, a.d)


def _c_finish(a: _Act, f: Any) -> None:
    """The pair has gathered its last member: it arrives at d with the bundle."""
    a.distinct("r q", "a d")
    a.pre(*_gathering(a, f, a.s), f("canskim", a.r, a.q, a.m), f("lastmember", a.m, a.s), f("anchor", a.m, a.a),
          f("committed", a.r, a.a), f("committed", a.q, a.a), f("carry", a.lc), f("lev", a.d, a.ld),
          f("plus", a.lc, a.ld, a.ln))
    a.add(f("idle"))
    a.delete(*_gathering(a, f, a.s), f("carry", a.lc), f("lev", a.d, a.ld))
    a.add(f("lev", a.d, a.ln))
    a.delete(f("committed", a.r, a.a), f("committed", a.q, a.a))
    a.add(f("rat", a.r, a.d), f("rat", a.q, a.d), f("free", a.r), f("free", a.q))
    a.cost = f("paircost", a.m, a.d)


def _next(numeric: bool) -> Build:
    """Close step k, open step k2 (at most the horizon's steps). The numeric
    variant writes the resets as conditional effects (ENHSP ignores
    unconditional forall effects) and adds the step's weighted maximum."""

    def build(a: _Act, f: Any) -> None:
        from unified_planning.model import Variable

        em = a.dom.em
        a.distinct("k k2")
        a.pre(*([f("running")] if numeric else []), f("idle"), f("step", a.k), f("succ", a.k, a.k2))
        a.delete(f("step", a.k))
        a.add(f("step", a.k2))
        r = Variable("r", a.dom.types["robot"], a.dom.env)
        s = Variable("s", a.dom.types["site"], a.dom.env)
        for var, names in ((r, ("acted", "leftalone")), (s, ("srcused", "dstused"))):
            for name in names:
                a.when(f(name, var) if numeric else em.TRUE(), f(name, var), False, (var,))
        if numeric:
            _add_step_max(a, f)

    return "k:stepno k2:stepno", build


_CLASSICAL_ACTIONS: list[tuple[str, Build]] = [
    ("approach", _c_approach(False)), ("approach-left", _c_approach(True)),
    ("leave", ("r:robot q:robot p:site a:site", _c_leave)),
    ("approach-docked", ("r:robot q:robot p:site a:site", _c_approach_docked)),
    ("tow", _c_tow(False)), ("tow-split", _c_tow(True)),
    ("pair-begin", _c_begin(False)), ("dock-begin", _c_begin(True)),
    ("gather", ("r:robot q:robot m:skimset s:site t:site d:site lc:level lt:level ln:level lz:level", _c_gather)),
    ("pair-finish", ("r:robot q:robot m:skimset s:site a:site d:site lc:level ld:level ln:level", _c_finish)),
    ("next", _next(False)),
]

# ----------------------------------------------------------------------- numeric


def _cost(a: _Act, f: Any, em: Any, weight: str, x: Any) -> None:
    """``(increase (total-cost) (* (weight) x))``."""
    a.increase(f("total-cost"), em.Times(f(weight), x))


def _add_step_max(a: _Act, f: Any) -> None:
    """``next`` and ``finish``: the step's largest path length, weighted by ``wmax``, joins the total."""
    em = a.dom.em
    _cost(a, f, em, "wmax", f("stepmax"))
    a.assign(f("stepmax"), 0)


def _n_drive(kind: str) -> Build:
    """``approach``, ``approach-left``, ``leave``, ``approach-docked``: the
    robot's path length in the step starts with the drive."""

    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        if kind in ("leave", "approach-docked"):
            a.distinct("r q")
        a.pre(f("running"))
        if kind == "leave":
            a.pre(f("docked", a.r, a.q), f("docked", a.q, a.r), f("maysolo", a.r), f("free", a.r), f("free", a.q))
        elif kind == "approach-docked":
            a.pre(f("docked", a.r, a.q), f("free", a.r))
        else:
            lft = f("leftalone", a.r)
            a.pre(f("solo", a.r), f("free", a.r))
        a.pre(f("rat", a.r, a.p), f("road", a.p, a.a))
        if kind in ("approach", "approach-left"):
            a.pre(lft if kind == "approach-left" else em.Not(lft))
        if kind == "leave":
            a.delete(f("docked", a.r, a.q), f("docked", a.q, a.r))
            a.add(f("pending", a.r, a.q), f("waiting", a.q))
            a.delete(f("free", a.q))
        a.delete(f("free", a.r), f("rat", a.r, a.p))
        a.add(f("committed", a.r, a.a))
        length = f("splitdist" if kind in ("leave", "approach-left") else "dist", a.p, a.a)
        a.assign(f("plen", a.r), length)
        _cost(a, f, em, "wsum", length)

    robots = "r:robot q:robot" if kind in ("leave", "approach-docked") else "r:robot"
    return f"{robots} p:site a:site", build


def _n_take(a: _Act, f: Any, src: Any) -> None:
    """The bundle at ``src`` joins the one at ``d``."""
    a.increase(f("mass", a.d), f("mass", src))
    a.increase(f("num", a.d), f("num", src))
    a.assign(f("mass", src), 0)
    a.assign(f("num", src), 0)


def _raise_max(a: _Act, f: Any, em: Any, robot: Any, extra: Any, cond: Any = None) -> None:
    """Raise ``stepmax`` to the robot's path length (a conditional effect)."""
    total = em.Plus(f("plen", robot), extra)
    test = em.GT(total, f("stepmax"))
    a.when(test if cond is None else em.And(cond, test), f("stepmax"), total)


def _n_tow(split: bool) -> Build:
    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        if split:
            a.distinct("r q", "a d")
            a.pre(f("running"), f("pending", a.r, a.q), f("waiting", a.q))
        else:
            a.distinct("a d")
            a.pre(f("running"), f("solo", a.r))
        a.pre(f("committed", a.r, a.a), em.Not(f("acted", a.r)), f("link", a.a, a.d),
              em.GT(f("num", a.a), 0), em.LE(f("mass", a.a), f("solocap", a.r)))
        a.step_rules(a.a, a.d)
        if split:
            a.delete(f("pending", a.r, a.q), f("waiting", a.q))
            a.add(f("solo", a.r), f("solo", a.q), f("free", a.q), f("leftalone", a.q))
        a.delete(f("committed", a.r, a.a))
        a.add(f("rat", a.r, a.d), f("free", a.r), f("acted", a.r), f("srcused", a.a), f("dstused", a.d))
        _n_take(a, f, a.a)
        a.move(a.a, a.d)
        _raise_max(a, f, em, a.r, f("solocost", a.a, a.d))
        _cost(a, f, em, "wsum", f("solocost", a.a, a.d))

    return ("r:robot q:robot" if split else "r:robot") + " a:site d:site", build


def _n_begin(dock: bool) -> Build:
    def build(a: _Act, f: Any) -> None:
        em = a.dom.em
        a.distinct("r q", "a d")
        a.pre(f("running"), f("idle"))
        if dock:
            a.pre(f("solo", a.r), f("solo", a.q), f("maydock", a.r, a.q))
        else:
            a.pre(f("docked", a.r, a.q), f("pairunit", a.r, a.q))
        a.pre(f("canskim", a.r, a.q, a.m), f("anchor", a.m, a.a))
        if dock:
            a.pre(em.Not(f("leftalone", a.r)), em.Not(f("leftalone", a.q)))
        a.pre(f("committed", a.r, a.a), f("committed", a.q, a.a), em.Not(f("acted", a.r)), em.Not(f("acted", a.q)),
              f("link", a.a, a.d), em.GT(f("num", a.a), 0), em.LE(f("mass", a.a), f("paircap")))
        a.step_rules(a.a, a.d)
        a.delete(f("idle"))
        a.add(f("acted", a.r), f("acted", a.q), f("srcused", a.a), f("dstused", a.d))
        if dock:
            a.delete(f("solo", a.r), f("solo", a.q))
            a.add(f("docked", a.r, a.q), f("docked", a.q, a.r))
        a.assign(f("carried", a.r), f("mass", a.a))
        _n_take(a, f, a.a)
        a.add(f("gathering", a.r, a.q, a.m, a.a, a.d))
        if dock:
            a.increase(f("plen", a.r), f("dock"))
            a.increase(f("plen", a.q), f("dock"))
        a.move(a.a, a.d)
        if dock:
            _cost(a, f, em, "wsum", em.Times(2, f("dock")))

    return "r:robot q:robot m:skimset a:site d:site", build


def _n_gather(a: _Act, f: Any) -> None:
    em = a.dom.em
    a.distinct("r q", "t d", "s t")
    a.pre(f("gathering", a.r, a.q, a.m, a.s, a.d), f("nextmember", a.m, a.s, a.t), em.GT(f("num", a.t), 0),
          em.LE(em.Plus(f("carried", a.r), f("mass", a.t)), f("paircap")),
          em.Not(f("srcused", a.t)), em.Not(f("dstused", a.t)))
    a.delete(f("gathering", a.r, a.q, a.m, a.s, a.d))
    a.add(f("gathering", a.r, a.q, a.m, a.t, a.d), f("srcused", a.t))
    a.increase(f("carried", a.r), f("mass", a.t))
    _n_take(a, f, a.t)
    a.move(a.t, a.d)


def _n_finish(a: _Act, f: Any) -> None:
    em = a.dom.em
    a.distinct("r q", "a d")
    a.pre(f("gathering", a.r, a.q, a.m, a.s, a.d), f("lastmember", a.m, a.s), f("anchor", a.m, a.a),
          f("committed", a.r, a.a), f("committed", a.q, a.a))
    a.add(f("idle"))
    a.delete(f("gathering", a.r, a.q, a.m, a.s, a.d), f("committed", a.r, a.a), f("committed", a.q, a.a))
    a.add(f("rat", a.r, a.d), f("rat", a.q, a.d), f("free", a.r), f("free", a.q))
    unit = f("unitcost", a.m, a.d)
    _raise_max(a, f, em, a.r, unit, em.GE(f("plen", a.r), f("plen", a.q)))
    _raise_max(a, f, em, a.q, unit, em.LT(f("plen", a.r), f("plen", a.q)))
    _cost(a, f, em, "wsum", em.Times(2, unit))


def _n_end(a: _Act, f: Any) -> None:
    """The plan's last action: adds the last step's maximum."""
    a.pre(f("running"), f("idle"))
    a.delete(f("running"))
    _add_step_max(a, f)


_NUMERIC_ACTIONS: list[tuple[str, Build]] = [
    ("approach", _n_drive("approach")), ("approach-left", _n_drive("approach-left")),
    ("leave", _n_drive("leave")), ("approach-docked", _n_drive("approach-docked")),
    ("tow", _n_tow(False)), ("tow-split", _n_tow(True)),
    ("pair-begin", _n_begin(False)), ("dock-begin", _n_begin(True)),
    ("gather", ("r:robot q:robot m:skimset s:site t:site d:site", _n_gather)),
    ("pair-finish", ("r:robot q:robot m:skimset s:site a:site d:site", _n_finish)),
    ("next", _next(True)), ("finish", ("", _n_end)),
]


def add_domain(problem: Any, numeric: bool) -> LiftedDomain:
    """Add the lifted domain (types, fluents, actions) to a UP problem.

    Parameters
    ----------
    problem
        A :class:`unified_planning.model.Problem` without fluents or actions yet.
    numeric
        The numeric variant (ENHSP) instead of the classical one.

    Returns
    -------
    LiftedDomain
        Its types and fluents (to state the instance with) and, in the
        classical variant, the action costs for the metric.
    """
    return LiftedDomain(problem, numeric)

