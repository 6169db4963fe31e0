"""Shared vocabulary, states and random formulas for the goal tests."""

from __future__ import annotations

from hypothesis import strategies as st

from mocct_smt.goals import GoalVocabulary, Node, NodeFactory, Op, World

OBJECTS = ("o1", "o2", "o3", "o-4")
GOALS = ("G1", "G2", "G3")
SITES = OBJECTS + GOALS
# The compiled evaluator's site list also holds a robot start site.
ALL_SITES = ("r1", *SITES)
TAGS_OF = {
    "o1": frozenset({"pink", "cylinder"}),
    "o2": frozenset({"pink"}),
    "o3": frozenset({"cylinder", "red-ish"}),
    "o-4": frozenset({"pink", "cylinder"}),
}
# Dyadic masses add up exactly, so evaluators may sum them in any order.
MASS_OF = {"o1": 1.0, "o2": 0.5, "o3": 2.25, "o-4": 0.75}
VOCAB = GoalVocabulary(objects=OBJECTS, sites=SITES, tags={"pink", "cylinder", "red-ish", "cube"})
VARIABLES = ("x", "y", "z")


def world_of(site_of: dict[str, str]) -> World:
    """Return the world with objects at ``site_of`` and the test tags and masses."""
    return World(site_of=site_of, tags_of=TAGS_OF, mass_of=MASS_OF)


# Random states: each object on an object or goal site, as indices into ALL_SITES.
states = st.tuples(*(st.integers(1, len(ALL_SITES) - 1) for _ in OBJECTS))


def world_of_state(state: tuple[int, ...]) -> World:
    """Return the world of a state given as site indices into ALL_SITES."""
    return world_of({o: ALL_SITES[k] for o, k in zip(OBJECTS, state, strict=True)})


@st.composite
def formulas(draw: st.DrawFn, factory: NodeFactory, depth: int = 3) -> Node:
    """Draw a random closed formula built through ``factory``."""
    return _bool(draw, factory, depth, ())


def _ref(draw: st.DrawFn, f: NodeFactory, scope: tuple[str, ...]) -> Node:
    use_variable: bool = draw(st.booleans())
    if scope and use_variable:
        return f.Var(draw(st.sampled_from(scope)))
    return f.Obj(draw(st.sampled_from(OBJECTS)))


def _bool(draw: st.DrawFn, f: NodeFactory, depth: int, scope: tuple[str, ...]) -> Node:
    leaf = ["true", "false", "at", "tag", "cmp"]
    inner = ["not", "and", "or", "implies", "forall", "exists"]
    kind = draw(st.sampled_from(leaf + inner if depth > 0 else leaf))
    free = [v for v in VARIABLES if v not in scope]
    if kind == "true":
        return f.TRUE()
    if kind == "false":
        return f.FALSE()
    if kind == "at":
        return f.At(_ref(draw, f, scope), draw(st.sampled_from(SITES)))
    if kind == "tag":
        return f.Tag(draw(st.sampled_from(sorted(VOCAB.tags))), _ref(draw, f, scope))
    if kind == "cmp":
        op = draw(st.sampled_from([Op.EQ, Op.NE, Op.LT, Op.LE, Op.GT, Op.GE]))
        d = max(depth - 1, 0)
        return f.Compare(op, _num(draw, f, d, scope), _num(draw, f, d, scope))
    if kind == "not":
        return f.Not(_bool(draw, f, depth - 1, scope))
    if kind in ("and", "or"):
        n = draw(st.integers(0, 3))
        args = [_bool(draw, f, depth - 1, scope) for _ in range(n)]
        return f.And(*args) if kind == "and" else f.Or(*args)
    if kind == "implies":
        return f.Implies(_bool(draw, f, depth - 1, scope), _bool(draw, f, depth - 1, scope))
    if not free:
        return f.TRUE()
    var = draw(st.sampled_from(free))
    body = _bool(draw, f, depth - 1, (*scope, var))
    return f.ForAll(var, body) if kind == "forall" else f.Exists(var, body)


def _num(draw: st.DrawFn, f: NodeFactory, depth: int, scope: tuple[str, ...]) -> Node:
    leaf = ["int", "num", "mass"]
    inner = ["count", "add", "sub", "mul"]
    kind = draw(st.sampled_from(leaf + inner if depth > 0 else leaf))
    if kind == "int":
        return f.Int(draw(st.integers(-3, 5)))
    if kind == "num":
        return f.Num(draw(st.sampled_from(SITES)))
    if kind == "mass":
        return f.Mass(draw(st.sampled_from(SITES)))
    if kind == "count":
        free = [v for v in VARIABLES if v not in scope]
        if not free:
            return f.Int(1)
        var = draw(st.sampled_from(free))
        return f.Count(var, _bool(draw, f, depth - 1, (*scope, var)))
    if kind == "add":
        n = draw(st.integers(0, 3))
        return f.Add(*(_num(draw, f, depth - 1, scope) for _ in range(n)))
    if kind == "sub":
        return f.Sub(_num(draw, f, depth - 1, scope), _num(draw, f, depth - 1, scope))
    return f.Mul(draw(st.integers(-2, 3)), _num(draw, f, depth - 1, scope))
