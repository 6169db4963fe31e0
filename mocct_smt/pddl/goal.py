"""The goal, compiled to a unified-planning condition by a walker.

The walker runs over the *grounded* goal (:func:`mocct_smt.goals.ground`), so
quantifiers and tags are gone: ``at`` becomes the fluent ``(in o s)``,
connectives map to UP's, and every number (``num``, ``mass``, ``count``,
integers, sums) becomes a linear form

    Σ w_i · [φ_i]  +  Σ c_j · x_j  +  k

where each ``[φ_i]`` is a truth value used as 0/1 (one ``B2I`` term of a
``count``, or in the classical variant one ``(in o s)`` of a ``num``/``mass``)
and each ``x_j`` a numeric fluent (``num``/``mass`` in the numeric variant).
A comparison of two numbers is compiled by enumerating the truth assignments
of its distinct ``φ_i``: a disjunction, over the assignments that satisfy it,
of the literals of the assignment (and, in the numeric variant, of the
remaining numeric comparison). That is exponential in the number of distinct
``φ_i`` of one comparison — ``num(G1) == 4`` over 8 objects has 8 of them and
256 assignments — and capped at :data:`MAX_COMPARISON_ATOMS`; past the cap the
export fails with :class:`~mocct_smt.pddl.errors.GroundingCapError`, naming
the comparison. ``--numeric`` keeps ``num`` and ``mass`` as fluents, so only
``count`` terms are enumerated there.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..goals.ast import Node, format_goal
from ..goals.walker import Walker
from .errors import GroundingCapError

__all__ = ["Linear", "MAX_COMPARISON_ATOMS", "UPGoalWalker"]

#: Largest number of distinct truth-valued terms in one comparison.
MAX_COMPARISON_ATOMS = 12


@dataclass(frozen=True)
class Linear:
    """A number as ``Σ w·[atom] + Σ c·fluent + const`` (see the module docstring)."""

    # exact weights (masses as written, integers of the goal): a comparison of
    # sums of masses is decided exactly, as the validator and the engines decide it
    atoms: tuple[tuple[Any, Fraction], ...] = ()
    fluents: tuple[tuple[Any, Fraction], ...] = ()
    const: Fraction = Fraction(0)

    def scaled(self, k: Fraction) -> Linear:
        return Linear(
            tuple((a, w * k) for a, w in self.atoms),
            tuple((f, c * k) for f, c in self.fluents),
            self.const * k,
        )

    def plus(self, other: Linear) -> Linear:
        return Linear(self.atoms + other.atoms, self.fluents + other.fluents, self.const + other.const)


def _merge(pairs: Sequence[tuple[Any, Fraction]]) -> list[tuple[Any, Fraction]]:
    """Sum the weights of equal terms, keeping first-seen order (deterministic)."""
    acc: dict[Any, Fraction] = {}
    for t, w in pairs:
        acc[t] = acc.get(t, Fraction(0)) + w
    return [(t, w) for t, w in acc.items() if w != 0]


# exact comparisons: the weights are Fractions, never binary floats
_CMP: dict[str, Callable[[Fraction, Fraction], bool]] = {
    "EQ": lambda a, b: a == b,
    "NE": lambda a, b: a != b,
    "LT": lambda a, b: a < b,
    "LE": lambda a, b: a <= b,
    "GT": lambda a, b: a > b,
    "GE": lambda a, b: a >= b,
}


class UPGoalWalker(Walker[Any]):
    """Compile a grounded goal into a UP boolean expression.

    Parameters
    ----------
    em
        The UP expression manager (of the problem's environment).
    at
        ``at(object_id, site_id)``: the UP fluent expression "object at site".
    num, mass
        ``num(site_id)`` / ``mass(site_id)``: the site's count and mass as a
        :class:`Linear` form (over ``at`` atoms in the classical variant, a
        numeric fluent in the numeric one).
    variant
        ``"classical"`` or ``"numeric"``, for error messages.
    integral
        Write each numeric comparison with integer coefficients (both sides
        multiplied by the common denominator): unified-planning's PDDL writer
        prints a rational constant as a decimal, inexact for ``1/3``.
    """

    def __init__(
        self,
        em: Any,
        at: Callable[[str, str], Any],
        num: Callable[[str], Linear],
        mass: Callable[[str], Linear],
        variant: str,
        integral: bool = False,
    ) -> None:
        super().__init__()
        self.integral = integral
        self.em = em
        self.at = at
        self.num_of = num
        self.mass_of = mass
        self.variant = variant

    # truth values
    def walk_true(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.TRUE()

    def walk_false(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.FALSE()

    def walk_obj(self, node: Node, args: Sequence[Any]) -> Any:
        return node.name

    def walk_at(self, node: Node, args: Sequence[Any]) -> Any:
        return self.at(args[0], node.name)

    def walk_not(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.Not(args[0])

    def walk_and(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.And(*args)

    def walk_or(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.Or(*args)

    def walk_implies(self, node: Node, args: Sequence[Any]) -> Any:
        return self.em.Implies(args[0], args[1])

    # numbers
    def walk_int(self, node: Node, args: Sequence[Any]) -> Any:
        return Linear(const=Fraction(node.value))

    def walk_num(self, node: Node, args: Sequence[Any]) -> Any:
        return self.num_of(node.name)

    def walk_mass(self, node: Node, args: Sequence[Any]) -> Any:
        return self.mass_of(node.name)

    def walk_b2i(self, node: Node, args: Sequence[Any]) -> Any:
        return Linear(atoms=((args[0], Fraction(1)),))

    def walk_add(self, node: Node, args: Sequence[Any]) -> Any:
        out = Linear()
        for a in args:
            out = out.plus(a)
        return out

    def walk_sub(self, node: Node, args: Sequence[Any]) -> Any:
        return args[0].plus(args[1].scaled(Fraction(-1)))

    def walk_mul(self, node: Node, args: Sequence[Any]) -> Any:
        return args[1].scaled(args[0].const)

    # comparisons
    def _compare(self, node: Node, args: Sequence[Any]) -> Any:
        em = self.em
        diff: Linear = args[0].plus(args[1].scaled(Fraction(-1)))
        atoms = _merge(diff.atoms)
        fluents = _merge(diff.fluents)
        if len(atoms) > MAX_COMPARISON_ATOMS:
            raise GroundingCapError(
                f"the goal comparison '{format_goal(node)}' ({self.variant} variant) over "
                f"{len(atoms)} truth-valued terms",
                2 ** len(atoms),
                2**MAX_COMPARISON_ATOMS,
                "every truth assignment of its count/num/mass terms is enumerated"
                + ("; --numeric keeps num and mass as fluents" if self.variant == "classical" else ""),
            )
        holds = _CMP[node.op.name]
        num_expr = None
        factor = Fraction(1)
        if fluents and self.integral:
            factor = Fraction(math.lcm(*(w.denominator for _, w in (*atoms, *fluents)), diff.const.denominator))
        if fluents and self.integral:
            num_expr = em.Plus(*(f if c * factor == 1 else em.Times(em.Int(int(c * factor)), f) for f, c in fluents))
        elif fluents:
            num_expr = em.Plus(*(em.Times(em.Real(c), f) for f, c in fluents))
        cases = []
        for values in itertools.product((False, True), repeat=len(atoms)):
            rest = diff.const + sum(w for (_, w), v in zip(atoms, values, strict=True) if v)
            lits = [a if v else em.Not(a) for (a, _), v in zip(atoms, values, strict=True)]
            if num_expr is None:
                if holds(rest, Fraction(0)):
                    cases.append(em.And(*lits) if lits else em.TRUE())
                continue
            bound = em.Int(int(-rest * factor)) if self.integral else em.Real(-rest)
            cmp = _numeric_compare(em, node.op.name, num_expr, bound)
            cases.append(em.And(*lits, cmp) if lits else cmp)
        if not cases:
            return em.FALSE()
        if len(cases) == 2 ** len(atoms) and num_expr is None:
            return em.TRUE()
        return cases[0] if len(cases) == 1 else em.Or(*cases)

    walk_eq = walk_ne = walk_lt = walk_le = walk_gt = walk_ge = _compare


def _numeric_compare(em: Any, op: str, lhs: Any, rhs: Any) -> Any:
    if op == "EQ":
        return em.Equals(lhs, rhs)
    if op == "NE":
        return em.Not(em.Equals(lhs, rhs))
    return {"LT": em.LT, "LE": em.LE, "GT": em.GT, "GE": em.GE}[op](lhs, rhs)
