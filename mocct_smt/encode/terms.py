"""Term builders: the one vocabulary the encoding is written in, for z3 and pysmt.

The encoding (:mod:`mocct_smt.encode.encoding`) and the goal compiler
(:mod:`mocct_smt.encode.goal`) build every formula through a :class:`Terms`
object, so the same code yields z3 expressions (for the engine) and pysmt
formulas (for the SMT-LIB export that other solvers re-check). Python
``True``/``False`` stand for decided formulas and are folded away here: the
first steps of a plan are largely decided by the initial state, and folding
keeps them out of the solver.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterable, Sequence
from fractions import Fraction
from functools import lru_cache
from math import gcd, lcm
from typing import Any

__all__ = ["PysmtTerms", "Terms", "Z3Terms"]

Term = Any  # a solver term, or a Python bool for a decided formula


#: Largest coefficient or bound z3's ``PbLe`` takes (it refuses larger ones: "k is too large").
PB_MAX = 2**31 - 1


@lru_cache(maxsize=4096)
def _integral(weights: tuple[Fraction, ...], bound: Fraction) -> tuple[tuple[int, ...], int]:
    """Rational weights ``w ≥ 0`` and bound ``b ≥ 0`` as the smallest equivalent integers.

    Scaled by the common denominator, then divided by the weights' gcd ``g``
    with the bound rounded down: for 0/1 terms ``Σ w·x ≤ b`` iff
    ``Σ (w/g)·x ≤ ⌊b/g⌋``, since the left side is a multiple of ``g``.
    Cached: every step repeats each action's capacity constraint.
    """
    den = 1
    for w in (*weights, bound):
        den = lcm(den, w.denominator)
    iw = tuple(int(w * den) for w in weights)
    ib = int(bound * den)
    g = gcd(*iw)
    if g > 1:
        iw = tuple(w // g for w in iw)
        ib //= g
    return iw, ib


class Terms(ABC):
    """Builder base class: folds Python booleans; subclasses make solver terms.

    Subclasses implement the ``_``-prefixed primitives on solver terms only.
    """

    def __init__(self) -> None:
        self.n_vars = 0
        self.declared: list[tuple[str, str]] = []  # (name, "Bool"|"Int") in creation order

    # ------------------------------------------------------------ variables
    def bool_var(self, name: str) -> Term:
        """A fresh Boolean variable."""
        self.n_vars += 1
        self.declared.append((name, "Bool"))
        return self._bool_var(name)

    def int_var(self, name: str) -> Term:
        """A fresh integer variable."""
        self.n_vars += 1
        self.declared.append((name, "Int"))
        return self._int_var(name)

    # ------------------------------------------------------------ Boolean
    def lit(self, x: Term) -> Term:
        """``x`` as a solver term (Python booleans become constants)."""
        if x is True:
            return self._true()
        if x is False:
            return self._false()
        return x

    def and_(self, *xs: Term) -> Term:
        """Conjunction, folded."""
        rest = []
        for x in xs:
            if x is False:
                return False
            if x is not True:
                rest.append(x)
        if not rest:
            return True
        return rest[0] if len(rest) == 1 else self._and(rest)

    def or_(self, *xs: Term) -> Term:
        """Disjunction, folded."""
        rest = []
        for x in xs:
            if x is True:
                return True
            if x is not False:
                rest.append(x)
        if not rest:
            return False
        return rest[0] if len(rest) == 1 else self._or(rest)

    def not_(self, x: Term) -> Term:
        """Negation, folded."""
        if isinstance(x, bool):
            return not x
        return self._not(x)

    def implies(self, a: Term, b: Term) -> Term:
        """Implication, folded."""
        return self.or_(self.not_(a), b)

    def iff(self, a: Term, b: Term) -> Term:
        """Equivalence, folded."""
        if isinstance(a, bool):
            return b if a else self.not_(b)
        if isinstance(b, bool):
            return a if b else self.not_(a)
        return self._iff(a, b)

    def at_most_one(self, xs: Iterable[Term]) -> Term:
        """At most one of ``xs`` holds."""
        rest = [x for x in xs if x is not False]
        n_true = sum(1 for x in rest if x is True)
        if n_true > 1:
            return False
        if n_true == 1:
            return self.and_(*(self.not_(x) for x in rest if x is not True))
        if len(rest) <= 1:
            return True
        return self._at_most_one(rest)

    def weighted_le(self, xs: Sequence[Term], weights: Sequence[Fraction], bound: Fraction) -> Term:
        """``sum(w for x, w in zip(xs, weights) if x) <= bound``, weights ≥ 0."""
        fixed = Fraction(0)
        lits: list[Term] = []
        ws: list[Fraction] = []
        for x, w in zip(xs, weights, strict=True):
            if x is True:
                fixed += w
            elif x is not False and w != 0:
                lits.append(x)
                ws.append(w)
        bound -= fixed
        if bound < 0:
            return False
        if sum(ws) <= bound:
            return True
        iw, ib = _integral(tuple(ws), bound)
        return self._pb_le(lits, iw, ib)

    # ------------------------------------------------------------ arithmetic
    def num(self, k: int | Fraction) -> Term:
        """A numeric constant (integer, or rational as a real)."""
        if isinstance(k, Fraction) and k.denominator != 1:
            return self._real(k)
        return self._int(int(k))

    def b2i(self, x: Term, k: int = 1) -> Term:
        """``k`` if ``x`` else 0, as an integer term."""
        if x is True:
            return self._int(k)
        if x is False:
            return self._int(0)
        return self._ite(x, self._int(k), self._int(0))

    def ge_const(self, x: Term, k: int) -> Term:
        """``x >= k`` for an integer term and constant."""
        return self._cmp("ge", x, self._int(k))

    # what each back end provides
    @abstractmethod
    def _bool_var(self, name: str) -> Term:
        ...

    @abstractmethod
    def _int_var(self, name: str) -> Term:
        ...

    @abstractmethod
    def _true(self) -> Term:
        ...

    @abstractmethod
    def _false(self) -> Term:
        ...

    @abstractmethod
    def _and(self, xs: list[Term]) -> Term:
        ...

    @abstractmethod
    def _or(self, xs: list[Term]) -> Term:
        ...

    @abstractmethod
    def _not(self, x: Term) -> Term:
        ...

    @abstractmethod
    def _iff(self, a: Term, b: Term) -> Term:
        ...

    @abstractmethod
    def _at_most_one(self, xs: list[Term]) -> Term:
        ...

    @abstractmethod
    def _pb_le(self, xs: list[Term], weights: Sequence[int], bound: int) -> Term:
        ...

    @abstractmethod
    def _int(self, k: int) -> Term:
        ...

    @abstractmethod
    def _real(self, k: Fraction) -> Term:
        ...

    @abstractmethod
    def _ite(self, c: Term, a: Term, b: Term) -> Term:
        ...

    @abstractmethod
    def _cmp(self, op: str, a: Term, b: Term) -> Term:
        ...

    def cmp(self, op: str, a: Term, b: Term) -> Term:
        """Comparison ``op`` in eq ne lt le gt ge of two numeric terms."""
        return self._cmp(op, a, b)

    @abstractmethod
    def add(self, xs: Sequence[Term]) -> Term:
        """Sum of numeric terms (0 for none)."""
        ...

    @abstractmethod
    def sub(self, a: Term, b: Term) -> Term:
        """Difference of numeric terms."""
        ...

    @abstractmethod
    def mul(self, k: int, a: Term) -> Term:
        """``k * a`` for an integer constant."""
        ...

    @abstractmethod
    def to_real(self, a: Term) -> Term:
        """An integer term as a real term."""
        ...


class Z3Terms(Terms):
    """Terms as z3 expressions (pseudo-Boolean constraints stay native).

    The Boolean connectives, which are most of the encoding, go through z3's
    C API directly: the Python API's coercions and sort checks took more
    time than z3 itself on the Figure 5 instances (the arguments here are
    Boolean terms by construction, and z3 still checks every call).
    """

    def __init__(self, ctx: Any = None) -> None:
        super().__init__()
        import z3

        self.z3 = z3
        self.ctx = ctx if ctx is not None else z3.main_ctx()
        self._ref = self.ctx.ref()
        self._core = z3.z3core
        self._Ast = z3.Ast

    def _bool(self, ast: Any) -> Term:
        return self.z3.BoolRef(ast, self.ctx)

    def _array(self, xs: Sequence[Term]) -> Any:
        return (self._Ast * len(xs))(*[x.ast for x in xs])

    def _bool_var(self, name: str) -> Term:
        return self.z3.Bool(name, self.ctx)

    def _int_var(self, name: str) -> Term:
        return self.z3.Int(name, self.ctx)

    def _true(self) -> Term:
        return self.z3.BoolVal(True, self.ctx)

    def _false(self) -> Term:
        return self.z3.BoolVal(False, self.ctx)

    def _and(self, xs: list[Term]) -> Term:
        return self._bool(self._core.Z3_mk_and(self._ref, len(xs), self._array(xs)))

    def _or(self, xs: list[Term]) -> Term:
        return self._bool(self._core.Z3_mk_or(self._ref, len(xs), self._array(xs)))

    def _not(self, x: Term) -> Term:
        return self._bool(self._core.Z3_mk_not(self._ref, x.ast))

    def _iff(self, a: Term, b: Term) -> Term:
        return self._bool(self._core.Z3_mk_eq(self._ref, a.ast, b.ast))

    def _at_most_one(self, xs: list[Term]) -> Term:
        return self._bool(self._core.Z3_mk_atmost(self._ref, len(xs), self._array(xs), 1))

    def _pb_le(self, xs: list[Term], weights: Sequence[int], bound: int) -> Term:
        if bound > PB_MAX or any(w > PB_MAX for w in weights):
            # beyond PbLe's range: the same constraint as an integer sum
            z3 = self.z3
            terms = [z3.If(x, z3.IntVal(w, self.ctx), z3.IntVal(0, self.ctx)) for x, w in zip(xs, weights, strict=True)]
            return z3.Sum(terms) <= z3.IntVal(bound, self.ctx)
        import ctypes

        coeffs = (ctypes.c_int * len(weights))(*weights)
        return self._bool(self._core.Z3_mk_pble(self._ref, len(xs), self._array(xs), coeffs, bound))

    def assert_into(self, solver: Any, f: Term) -> None:
        """Assert ``f`` (a Boolean term or a Python bool) into a z3 solver."""
        if isinstance(f, bool):
            solver.add(f)
        else:
            self._core.Z3_solver_assert(self._ref, solver.solver, f.ast)

    def _int(self, k: int) -> Term:
        return self.z3.IntVal(k, self.ctx)

    def _real(self, k: Fraction) -> Term:
        return self.z3.RealVal(k, self.ctx)

    def _ite(self, c: Term, a: Term, b: Term) -> Term:
        return self.z3.If(c, a, b)

    def _cmp(self, op: str, a: Term, b: Term) -> Term:
        return {
            "eq": lambda: a == b,
            "ne": lambda: a != b,
            "lt": lambda: a < b,
            "le": lambda: a <= b,
            "gt": lambda: a > b,
            "ge": lambda: a >= b,
        }[op]()

    def add(self, xs: Sequence[Term]) -> Term:
        if not xs:
            return self._int(0)
        return xs[0] if len(xs) == 1 else self.z3.Sum(list(xs))

    def sub(self, a: Term, b: Term) -> Term:
        return a - b

    def mul(self, k: int, a: Term) -> Term:
        return self._int(k) * a

    def to_real(self, a: Term) -> Term:
        return self.z3.ToReal(a)


class PysmtTerms(Terms):
    """Terms as pysmt formulas in a private environment (for SMT-LIB 2 output)."""

    def __init__(self) -> None:
        super().__init__()
        from pysmt.environment import Environment

        self.env = Environment()
        self.mgr = self.env.formula_manager
        from pysmt.typing import BOOL, INT

        self.BOOL, self.INT = BOOL, INT

    def _bool_var(self, name: str) -> Term:
        return self.mgr.Symbol(name, self.BOOL)

    def _int_var(self, name: str) -> Term:
        return self.mgr.Symbol(name, self.INT)

    def _true(self) -> Term:
        return self.mgr.TRUE()

    def _false(self) -> Term:
        return self.mgr.FALSE()

    def _and(self, xs: list[Term]) -> Term:
        return self.mgr.And(xs)

    def _or(self, xs: list[Term]) -> Term:
        return self.mgr.Or(xs)

    def _not(self, x: Term) -> Term:
        return self.mgr.Not(x)

    def _iff(self, a: Term, b: Term) -> Term:
        return self.mgr.Iff(a, b)

    def _at_most_one(self, xs: list[Term]) -> Term:
        # a cardinality sum: the pairwise expansion is quadratic in the options
        return self._pb_le(xs, [1] * len(xs), 1)

    def _pb_le(self, xs: list[Term], weights: Sequence[int], bound: int) -> Term:
        m = self.mgr
        terms = [m.Ite(x, m.Int(w), m.Int(0)) for x, w in zip(xs, weights, strict=True)]
        return m.LE(m.Plus(terms), m.Int(bound))

    def _int(self, k: int) -> Term:
        return self.mgr.Int(k)

    def _real(self, k: Fraction) -> Term:
        return self.mgr.Real(k)

    def _ite(self, c: Term, a: Term, b: Term) -> Term:
        return self.mgr.Ite(c, a, b)

    def _cmp(self, op: str, a: Term, b: Term) -> Term:
        m = self.mgr
        if op == "eq":
            return m.Equals(a, b)
        if op == "ne":
            return m.Not(m.Equals(a, b))
        return {"lt": m.LT, "le": m.LE, "gt": m.GT, "ge": m.GE}[op](a, b)

    def add(self, xs: Sequence[Term]) -> Term:
        if not xs:
            return self._int(0)
        return xs[0] if len(xs) == 1 else self.mgr.Plus(list(xs))

    def sub(self, a: Term, b: Term) -> Term:
        return self.mgr.Minus(a, b)

    def mul(self, k: int, a: Term) -> Term:
        ty = self.env.stc.get_type(a)
        c = self.mgr.Int(k) if ty.is_int_type() else self.mgr.Real(k)
        return self.mgr.Times(c, a)

    def to_real(self, a: Term) -> Term:
        return self.mgr.ToReal(a)
