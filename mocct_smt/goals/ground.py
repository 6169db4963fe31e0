"""Grounding: goals without quantifiers, variables or tags.

:func:`ground` expands every quantifier over the finite object domain and
decides every tag (tags are static), through the simplifying factory. The
result is what the z3, pysmt and PDDL walkers consume. A grounded node holds
only these kinds (see :mod:`mocct_smt.goals.ast` for children and payloads):

========================  ===============================================
Kind                      Meaning in a grounded formula
========================  ===============================================
TRUE, FALSE               constants
INT                       integer constant (may be negative)
OBJ                       object id; only as the child of AT
AT(OBJ; site)             the object is at the site
NUM(; site)               number of objects at the site (integer)
MASS(; site)              total mass at the site (real)
B2I(phi)                  1 if phi holds, else 0; ``count(o. phi)`` is
                          the sum over the objects ``o`` of ``B2I(phi[o])``
NOT, AND, OR, IMPLIES     connectives (AND/OR have two or more children)
EQ, NE, LT, LE, GT, GE    comparisons of two numbers
ADD, SUB, MUL             sum (n-ary), difference, ``INT k * t``
========================  ===============================================

No VAR, TAG, FORALL, EXISTS or COUNT is left. ``forall o. phi`` becomes the
conjunction of ``phi[o]`` over the objects (TRUE for none), ``exists`` the
disjunction (FALSE for none), and ``count`` a sum (0 for none); the factory
then drops what is decided, so a count over objects whose tag test is false
loses those terms, and a formula decided by tags alone becomes TRUE or FALSE.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from mocct_smt.goals.ast import BINDERS, Node, NodeFactory
from mocct_smt.goals.errors import GoalNameError
from mocct_smt.goals.ops import Op
from mocct_smt.goals.walker import Walker

__all__ = ["free_variables", "ground"]


class _FreeVariables(Walker[tuple[str, ...]]):
    """The free variables of each node, sorted."""

    def _none(self, node: Node, args: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
        return ()

    walk_true = walk_false = walk_int = walk_obj = walk_num = walk_mass = _none

    def walk_var(self, node: Node, args: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
        return (node.name,)

    def _union(self, node: Node, args: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
        if len(args) == 1:
            return args[0]
        return tuple(sorted({v for a in args for v in a}))

    walk_at = walk_tag = walk_b2i = walk_not = walk_and = walk_or = walk_implies = _union
    walk_eq = walk_ne = walk_lt = walk_le = walk_gt = walk_ge = _union
    walk_add = walk_sub = walk_mul = _union

    def _bind(self, node: Node, args: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
        return tuple(v for v in args[0] if v != node.name)

    walk_forall = walk_exists = walk_count = _bind


def free_variables(node: Node) -> tuple[str, ...]:
    """Return the names of the free variables of ``node``, sorted."""
    return _FreeVariables().walk(node)


class _Grounder:
    def __init__(
        self, objects: Sequence[str], tags_of: Mapping[str, frozenset[str]], factory: NodeFactory
    ):
        self.objects = tuple(objects)
        self.known = frozenset(self.objects)
        self.tags_of = tags_of
        self.f = factory
        self.free = _FreeVariables()
        # Keyed by the node and the objects bound to its free variables, so
        # that a closed subformula is grounded once however often it is met.
        self.memo: dict[tuple[Node, tuple[str, ...]], Node] = {}

    def object_of(self, ref: Node, env: Mapping[str, str]) -> str:
        if ref.op is Op.VAR:
            if ref.name not in env:
                raise GoalNameError("unbound variable", ref.name)
            return env[ref.name]
        if ref.name not in self.known:
            raise GoalNameError("unknown object", ref.name)
        return ref.name

    def ground(self, node: Node, env: Mapping[str, str]) -> Node:
        free = self.free.walk(node)
        key = (node, tuple(env.get(v, "") for v in free))
        done = self.memo.get(key)
        if done is not None:
            return done
        f = self.f
        op = node.op
        result: Node
        if op is Op.TAG:
            obj = self.object_of(node.args[0], env)
            result = f.Bool(node.name in self.tags_of.get(obj, frozenset()))
        elif op is Op.AT:
            result = f.At(f.Obj(self.object_of(node.args[0], env)), node.name)
        elif op is Op.OBJ or op is Op.VAR:
            result = f.Obj(self.object_of(node, env))
        elif op in BINDERS:
            body, var = node.args[0], node.name
            parts = [self.ground(body, {**env, var: o}) for o in self.objects]
            if op is Op.FORALL:
                result = f.And(*parts)
            elif op is Op.EXISTS:
                result = f.Or(*parts)
            else:
                result = f.Add(*(f.B2I(p) for p in parts))
        elif not node.args:
            result = f.apply(op, (), node.payload)
        else:
            args = tuple(self.ground(a, env) for a in node.args)
            result = f.apply(op, args, node.payload)
        self.memo[key] = result
        return result


def ground(
    node: Node,
    objects: Sequence[str],
    tags_of: Mapping[str, frozenset[str]],
    factory: NodeFactory | None = None,
) -> Node:
    """Expand quantifiers and decide tags over a finite set of objects.

    Parameters
    ----------
    node
        A closed formula (or number).
    objects
        The object ids, the domain of ``forall``, ``exists`` and ``count``.
        Expansions follow this order.
    tags_of
        The tags of each object; an object missing here carries no tag.
    factory
        Builds the result; a new factory if omitted. Every node of the result
        comes from this factory.

    Returns
    -------
    Node
        An equivalent node made of the kinds listed in the module docstring.

    Raises
    ------
    GoalNameError
        If ``node`` has a free variable, or names an object not in
        ``objects``.
    """
    grounder = _Grounder(objects, tags_of, factory if factory is not None else NodeFactory())
    return grounder.ground(node, {})
