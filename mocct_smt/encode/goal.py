"""The goal formula as solver terms over the final state of the encoding.

A :class:`~mocct_smt.goals.walker.Walker` over the grounded goal
(:func:`~mocct_smt.goals.ground.ground`): ``at(o, s)`` is the encoding's
Boolean "object o is at site s", ``num(s)`` and the sums that ``count``
grounds to are pseudo-Boolean sums of 0/1 terms, and ``mass(s)`` a weighted
sum of the exact masses as written (rationals), kept real so that comparisons stay exact.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..goals.ast import Node
from ..goals.walker import Walker
from .terms import Term, Terms

__all__ = ["GoalCompiler", "Value", "required_sites"]


class Value(NamedTuple):
    """A walked node: a truth value (``term``) or a number (``real`` says its sort)."""

    term: Term
    number: bool = False
    real: bool = False


class GoalCompiler(Walker[Value]):
    """Compile a grounded goal over one state of the encoding.

    Parameters
    ----------
    terms
        The term builder.
    at
        ``at(object_index, site_index)``: the encoding's Boolean for "object at
        site" in the state the goal is tested on (a Python bool when decided).
    object_index, site_index
        Name to index maps of the instance.
    masses
        Object masses.
    """

    def __init__(
        self,
        terms: Terms,
        at: Callable[[int, int], Term],
        object_index: dict[str, int],
        site_index: dict[str, int],
        masses: Sequence[float | Fraction],
    ) -> None:
        super().__init__()
        self.t = terms
        self.at = at
        self.objects = object_index
        self.sites = site_index
        self.masses = masses

    def formula(self, node: Node) -> Term:
        """The solver term (or Python bool) of a grounded truth-valued goal."""
        return self.walk(node).term

    # --------------------------------------------------------------- leaves
    def walk_true(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(True)

    def walk_false(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(False)

    def walk_int(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.num(node.value), number=True)

    def walk_obj(self, node: Node, args: Sequence[Value]) -> Value:
        # only read by walk_at, through the node itself
        return Value(None)

    def walk_at(self, node: Node, args: Sequence[Value]) -> Value:
        o = self.objects[node.args[0].name]
        return Value(self.at(o, self.sites[node.name]))

    def walk_num(self, node: Node, args: Sequence[Value]) -> Value:
        s = self.sites[node.name]
        return Value(self.t.add([self.t.b2i(self.at(o, s)) for o in range(len(self.masses))]), number=True)

    def walk_mass(self, node: Node, args: Sequence[Value]) -> Value:
        s = self.sites[node.name]
        t = self.t
        parts = []
        for o, m in enumerate(self.masses):
            x = self.at(o, s)
            if x is False:
                continue
            exact = Fraction(m)  # the instance passes masses exactly as written
            w = t.num(exact) if exact.denominator != 1 else t.to_real(t.num(exact.numerator))
            zero = t.to_real(t.num(0))
            parts.append(w if x is True else t._ite(x, w, zero))
        return Value(t.add(parts) if parts else t.to_real(t.num(0)), number=True, real=True)

    def walk_b2i(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.b2i(args[0].term), number=True)

    # ----------------------------------------------------------- connectives
    def walk_not(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.not_(args[0].term))

    def walk_and(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.and_(*(a.term for a in args)))

    def walk_or(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.or_(*(a.term for a in args)))

    def walk_implies(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.implies(args[0].term, args[1].term))

    # ----------------------------------------------------------- numbers
    def _same_sort(self, args: Sequence[Value]) -> tuple[list[Any], bool]:
        real = any(a.real for a in args)
        return [self.t.to_real(a.term) if real and not a.real else a.term for a in args], real

    def _compare(self, op: str, args: Sequence[Value]) -> Value:
        (a, b), _ = self._same_sort(args)
        return Value(self.t.cmp(op, a, b))

    def walk_eq(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("eq", args)

    def walk_ne(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("ne", args)

    def walk_lt(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("lt", args)

    def walk_le(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("le", args)

    def walk_gt(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("gt", args)

    def walk_ge(self, node: Node, args: Sequence[Value]) -> Value:
        return self._compare("ge", args)

    def walk_add(self, node: Node, args: Sequence[Value]) -> Value:
        xs, real = self._same_sort(args)
        return Value(self.t.add(xs), number=True, real=real)

    def walk_sub(self, node: Node, args: Sequence[Value]) -> Value:
        (a, b), real = self._same_sort(args)
        return Value(self.t.sub(a, b), number=True, real=real)

    def walk_mul(self, node: Node, args: Sequence[Value]) -> Value:
        return Value(self.t.mul(node.args[0].value, args[1].term), number=True, real=args[1].real)


def required_sites(
    node: Node, object_index: dict[str, int], site_index: dict[str, int], universe: frozenset[int]
) -> dict[int, frozenset[int]] | None:
    """Where the goal lets each object end: ``{o: allowed sites}``, or ``None`` if it is unsatisfiable.

    Necessary conditions only, read with polarity: ``at(o, X)`` allows
    ``{X}``, ``!at(o, X)`` every other bundle site, a conjunction intersects,
    a disjunction unites (an object one branch leaves free is free), ``->`` is
    ``!a | b``; counts, masses and comparisons say nothing. So in every state
    where the goal holds, each listed object stands on one of its sites.
    Objects free to end anywhere are left out. The encoding's static bounds
    (:meth:`~mocct_smt.encode.Encoding.remaining_bounds`) read the goal
    here, on their own, rather than through a search engine's reading.
    """
    from ..goals.ops import Op

    Cond = dict[int, frozenset[int]] | None

    def conj(cs: list[Cond]) -> Cond:
        out: dict[int, frozenset[int]] = {}
        for c in cs:
            if c is None:
                return None
            for o, sites in c.items():
                out[o] = out[o] & sites if o in out else sites
        return None if any(not s for s in out.values()) else out

    def disj(cs: list[Cond]) -> Cond:
        live = [c for c in cs if c is not None]
        if not live:
            return None
        out = dict(live[0])
        for c in live[1:]:
            out = {o: out[o] | c[o] for o in out if o in c}
        return out

    def holds(n: Node) -> Cond:
        op = n.op
        if op is Op.FALSE:
            return None
        if op is Op.AT:
            return {object_index[n.args[0].name]: frozenset({site_index[n.name]})}
        if op is Op.AND:
            return conj([holds(a) for a in n.args])
        if op is Op.OR:
            return disj([holds(a) for a in n.args])
        if op is Op.NOT:
            return fails(n.args[0])
        if op is Op.IMPLIES:
            return disj([fails(n.args[0]), holds(n.args[1])])
        return {}

    def fails(n: Node) -> Cond:
        op = n.op
        if op is Op.TRUE:
            return None
        if op is Op.AT:
            return {object_index[n.args[0].name]: universe - {site_index[n.name]}}
        if op is Op.AND:
            return disj([fails(a) for a in n.args])
        if op is Op.OR:
            return conj([fails(a) for a in n.args])
        if op is Op.NOT:
            return holds(n.args[0])
        if op is Op.IMPLIES:
            return conj([holds(n.args[0]), fails(n.args[1])])
        return {}

    cond = holds(node)
    if cond is None:
        return None
    return {o: s for o, s in cond.items() if s != universe}
