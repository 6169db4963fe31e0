"""Evaluating goals on a final state.

:func:`evaluate` is the reference semantics: a direct interpreter of any
formula, quantifiers included, over a :class:`World`. :func:`compile_goal`
is the fast path for search engines: it grounds the goal, then generates one
Python lambda over a tuple of site indices (with closures as a fallback for
formulas too large to compile).

Numbers are Python ints, except ``mass(SITE)`` and sums, differences and
products that involve it, which are exact fractions: each mass is taken as a
:class:`~fractions.Fraction` (an instance passes its masses exactly as
written), so ``mass(G1) == 1`` holds for masses 0.1, 0.2 and 0.7 and no
result depends on the order of the objects nor on how grounding regroups sums.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from math import lcm
from typing import Any

from mocct_smt.goals.ast import Node, NodeFactory
from mocct_smt.goals.errors import GoalError, GoalNameError
from mocct_smt.goals.ground import ground
from mocct_smt.goals.ops import Op
from mocct_smt.goals.walker import Walker

__all__ = ["World", "compile_goal", "evaluate"]

_COMPARE: dict[Op, Callable[[Any, Any], bool]] = {
    Op.EQ: operator.eq,
    Op.NE: operator.ne,
    Op.LT: operator.lt,
    Op.LE: operator.le,
    Op.GT: operator.gt,
    Op.GE: operator.ge,
}


@dataclass(frozen=True)
class World:
    """A final state, as far as goals can see it.

    Parameters
    ----------
    site_of
        The site id of every object id; its keys, in order, are the domain
        of the quantifiers.
    tags_of
        The tags of each object (an object missing here carries none).
    mass_of
        The mass of each object (needed only by ``mass(SITE)``).
    """

    site_of: Mapping[str, str]
    tags_of: Mapping[str, frozenset[str]]
    mass_of: Mapping[str, float | Fraction]


class _Interpreter:
    def __init__(self, world: World):
        self.world = world
        self.objects = tuple(world.site_of)

    def obj(self, ref: Node, env: Mapping[str, str]) -> str:
        name = ref.name
        if ref.op is Op.VAR:
            if name not in env:
                raise GoalNameError("unbound variable", name)
            return env[name]
        if name not in self.world.site_of:
            raise GoalNameError("unknown object", name)
        return name

    def mass(self, site: str) -> Fraction:
        # exact: a Fraction of each mass (floats are exact binary fractions), summed exactly
        w = self.world
        try:
            return sum((Fraction(w.mass_of[o]) for o, s in w.site_of.items() if s == site), Fraction(0))
        except KeyError as error:
            raise GoalError(f"no mass given for object {error}") from None

    def run(self, node: Node, env: Mapping[str, str]) -> bool | int | Fraction:
        op, args = node.op, node.args
        if op is Op.AND:
            return all(self.run(a, env) for a in args)
        if op is Op.OR:
            return any(self.run(a, env) for a in args)
        if op is Op.NOT:
            return not self.run(args[0], env)
        if op is Op.IMPLIES:
            return not self.run(args[0], env) or bool(self.run(args[1], env))
        if op in _COMPARE:
            return _COMPARE[op](self.run(args[0], env), self.run(args[1], env))
        if op is Op.AT:
            return self.world.site_of[self.obj(args[0], env)] == node.name
        if op is Op.TAG:
            return node.name in self.world.tags_of.get(self.obj(args[0], env), frozenset())
        if op is Op.TRUE:
            return True
        if op is Op.FALSE:
            return False
        if op is Op.INT:
            return node.value
        if op is Op.NUM:
            return sum(1 for s in self.world.site_of.values() if s == node.name)
        if op is Op.MASS:
            return self.mass(node.name)
        if op is Op.ADD:
            return sum(self.run(a, env) for a in args)
        if op is Op.SUB:
            return self.run(args[0], env) - self.run(args[1], env)
        if op is Op.MUL:
            return self.run(args[0], env) * self.run(args[1], env)
        if op is Op.B2I:
            return int(bool(self.run(args[0], env)))
        if op is Op.FORALL:
            return all(self.run(args[0], {**env, node.name: o}) for o in self.objects)
        if op is Op.EXISTS:
            return any(self.run(args[0], {**env, node.name: o}) for o in self.objects)
        if op is Op.COUNT:
            return sum(1 for o in self.objects if self.run(args[0], {**env, node.name: o}))
        raise GoalError(f"{op.name} is not a formula")


def evaluate(node: Node, world: World) -> bool | int | Fraction:
    """Evaluate a formula (or number) in a final state.

    Parameters
    ----------
    node
        A closed node, as returned by :func:`~mocct_smt.goals.parser.parse_goal`,
        or grounded.
    world
        The state; quantifiers range over the keys of ``world.site_of``.

    Returns
    -------
    bool | int | Fraction
        A bool for formulas; an int for numbers, an exact Fraction for numbers
        involving ``mass``.

    Raises
    ------
    GoalNameError
        If the node names an object the world does not have, or has a free
        variable.
    GoalError
        If ``mass`` needs the mass of an object missing from ``mass_of``.
    """
    return _Interpreter(world).run(node, {})


# Compilation ------------------------------------------------------------------

_PYTHON_OPS = {
    Op.EQ: "==",
    Op.NE: "!=",
    Op.LT: "<",
    Op.LE: "<=",
    Op.GT: ">",
    Op.GE: ">=",
}
# Longer sums go through sum(): a chain of ``+`` nests one level per term in
# Python's AST, and the compiler limits that depth.
_LONG_SUM = 16
# Generated source beyond this size is not worth compiling.
_MAX_SOURCE = 1_000_000


class _Indices:
    def __init__(self, objects: Sequence[str], sites: Sequence[str]):
        self.obj = {o: i for i, o in enumerate(objects)}
        self.site = {s: k for k, s in enumerate(sites)}

    def site_index(self, site: str) -> int:
        if site not in self.site:
            raise GoalNameError("unknown site", site)
        return self.site[site]

    def obj_index(self, name: str) -> int:
        if name not in self.obj:
            raise GoalNameError("unknown object", name)
        return self.obj[name]


class _CodeGenerator(Walker[str]):
    """Python source of an expression over ``s``, the tuple of site indices."""

    def __init__(self, indices: _Indices):
        super().__init__()
        self.ix = indices

    def walk_true(self, node: Node, args: Sequence[str]) -> str:
        return "True"

    def walk_false(self, node: Node, args: Sequence[str]) -> str:
        return "False"

    def walk_int(self, node: Node, args: Sequence[str]) -> str:
        return f"({node.value})"

    def walk_obj(self, node: Node, args: Sequence[str]) -> str:
        return str(self.ix.obj_index(node.name))

    def walk_at(self, node: Node, args: Sequence[str]) -> str:
        return f"(s[{args[0]}] == {self.ix.site_index(node.name)})"

    def walk_num(self, node: Node, args: Sequence[str]) -> str:
        return f"s.count({self.ix.site_index(node.name)})"

    def walk_mass(self, node: Node, args: Sequence[str]) -> str:
        return f"_mass(s, {self.ix.site_index(node.name)})"

    def walk_b2i(self, node: Node, args: Sequence[str]) -> str:
        # The condition is a bool, and bools add up as 0 and 1.
        return args[0]

    def walk_not(self, node: Node, args: Sequence[str]) -> str:
        return f"(not {args[0]})"

    def walk_and(self, node: Node, args: Sequence[str]) -> str:
        return "(" + " and ".join(args) + ")"

    def walk_or(self, node: Node, args: Sequence[str]) -> str:
        return "(" + " or ".join(args) + ")"

    def walk_implies(self, node: Node, args: Sequence[str]) -> str:
        return f"((not {args[0]}) or {args[1]})"

    def _compare(self, node: Node, args: Sequence[str]) -> str:
        return f"({args[0]} {_PYTHON_OPS[node.op]} {args[1]})"

    walk_eq = walk_ne = walk_lt = walk_le = walk_gt = walk_ge = _compare

    def walk_add(self, node: Node, args: Sequence[str]) -> str:
        if node.is_real:
            return "_sum((" + ", ".join(args) + ",))"
        if len(args) > _LONG_SUM:
            return "_sum((" + ", ".join(args) + ",))"
        return "(" + " + ".join(args) + ")"

    def walk_sub(self, node: Node, args: Sequence[str]) -> str:
        return f"({args[0]} - {args[1]})"

    def walk_mul(self, node: Node, args: Sequence[str]) -> str:
        return f"({args[0]} * {args[1]})"


_Fn = Callable[[Sequence[int]], Any]


class _ClosureBuilder(Walker[_Fn]):
    """The same evaluator as closures, for formulas too large to compile."""

    def __init__(self, indices: _Indices, mass: Callable[[Sequence[int], int], int | Fraction]):
        super().__init__()
        self.ix = indices
        self.mass = mass

    def walk_true(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        return lambda s: True

    def walk_false(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        return lambda s: False

    def walk_int(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        value = node.value
        return lambda s: value

    def walk_obj(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        index = self.ix.obj_index(node.name)
        return lambda s: index

    def walk_at(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        i, k = self.ix.obj_index(node.args[0].name), self.ix.site_index(node.name)
        return lambda s: s[i] == k

    def walk_num(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        k = self.ix.site_index(node.name)
        return lambda s: s.count(k)

    def walk_mass(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        k, mass = self.ix.site_index(node.name), self.mass
        return lambda s: mass(s, k)

    def walk_b2i(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        (a,) = args
        return lambda s: 1 if a(s) else 0

    def walk_not(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        (a,) = args
        return lambda s: not a(s)

    def walk_and(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        parts = tuple(args)
        return lambda s: all(p(s) for p in parts)

    def walk_or(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        parts = tuple(args)
        return lambda s: any(p(s) for p in parts)

    def walk_implies(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        a, b = args
        return lambda s: not a(s) or bool(b(s))

    def _compare(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        a, b = args
        compare = _COMPARE[node.op]
        return lambda s: compare(a(s), b(s))

    walk_eq = walk_ne = walk_lt = walk_le = walk_gt = walk_ge = _compare

    def walk_add(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        parts = tuple(args)
        return lambda s: sum(p(s) for p in parts)

    def walk_sub(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        a, b = args
        return lambda s: a(s) - b(s)

    def walk_mul(self, node: Node, args: Sequence[_Fn]) -> _Fn:
        a, b = args
        return lambda s: a(s) * b(s)


def _mass_function(
    objects: Sequence[str], mass_of: Mapping[str, float | Fraction]
) -> Callable[[Sequence[int], int], int | Fraction]:
    """``mass(s, k)``: the exact total mass at site ``k``, summed on one integer grid."""
    exact: list[Fraction] = []
    for o in objects:
        if o not in mass_of:
            raise GoalError(f"no mass given for object '{o}'")
        exact.append(Fraction(mass_of[o]))
    scale = lcm(1, *(m.denominator for m in exact))
    units = [m.numerator * (scale // m.denominator) for m in exact]

    if scale == 1:

        def mass(s: Sequence[int], k: int) -> int | Fraction:
            return sum([u for u, x in zip(units, s, strict=True) if x == k])

    else:

        def mass(s: Sequence[int], k: int) -> int | Fraction:
            return Fraction(sum([u for u, x in zip(units, s, strict=True) if x == k]), scale)

    return mass


def _uses(node: Node, op: Op) -> bool:
    seen: set[int] = set()
    stack = [node]
    while stack:
        n = stack.pop()
        if n.op is op:
            return True
        if id(n) not in seen:
            seen.add(id(n))
            stack.extend(n.args)
    return False


def compile_goal(
    node: Node,
    objects: Sequence[str],
    sites: Sequence[str],
    tags_of: Mapping[str, frozenset[str]],
    mass_of: Mapping[str, float | Fraction],
) -> Callable[[Sequence[int]], bool]:
    """Compile a goal into a fast test on site indices.

    Parameters
    ----------
    node
        A closed formula.
    objects
        The object ids; position ``i`` of the argument of the returned
        function is the site of ``objects[i]``.
    sites
        The caller's site list (it may include robot start sites); the
        argument holds indices into it. Every site the goal names must be in
        it.
    tags_of
        The tags of each object (an object missing here carries none).
    mass_of
        The mass of each object; needed only if the goal uses ``mass``.

    Returns
    -------
    Callable[[Sequence[int]], bool]
        ``test(obj_site)``: whether the goal holds when ``objects[i]`` is at
        ``sites[obj_site[i]]``. ``obj_site`` is a tuple (or list) of ints
        with one entry per object.

    Raises
    ------
    GoalNameError
        If the goal names a site not in ``sites`` or an object not in
        ``objects``.
    GoalError
        If the goal uses ``mass`` and ``mass_of`` lacks an object.
    """
    grounded = ground(node, objects, tags_of, NodeFactory())
    indices = _Indices(objects, sites)
    mass = _mass_function(objects, mass_of) if _uses(grounded, Op.MASS) else _no_mass
    source = "lambda s: " + _CodeGenerator(indices).walk(grounded)
    if len(source) <= _MAX_SOURCE:
        namespace: dict[str, Any] = {
            "__builtins__": {},
            "_mass": mass,
            "_sum": sum,
        }
        try:
            test: Callable[[Sequence[int]], bool] = eval(
                compile(source, "<goal>", "eval"), namespace
            )
            return test
        except (SyntaxError, RecursionError, MemoryError, ValueError):
            pass  # Too deep for Python's compiler: fall back to closures.
    return _ClosureBuilder(indices, mass).walk(grounded)


def _no_mass(s: Sequence[int], k: int) -> int:  # pragma: no cover - never called
    raise GoalError("goal uses no mass")
