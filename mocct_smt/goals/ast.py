"""Immutable, shared formula nodes of the goal language, and their factory.

A :class:`Node` has a kind (:class:`Op`), a tuple of child nodes and a
payload; the table below gives, for every kind, its children, its payload and
its type (:class:`Type`).

============  =======================  ===================  ======
Op            args                     payload              type
============  =======================  ===================  ======
TRUE, FALSE   ()                       None                 BOOL
INT           ()                       the value (int)      INT
OBJ           ()                       object id            OBJ
VAR           ()                       variable name        OBJ
AT            (ref,)                   site id              BOOL
TAG           (ref,)                   tag                  BOOL
NUM           ()                       site id              INT
MASS          ()                       site id              REAL
COUNT         (body,)                  variable name        INT
B2I           (cond,)                  None                 INT
NOT           (x,)                     None                 BOOL
AND, OR       (x1, ..., xn), n >= 2    None                 BOOL
IMPLIES       (premise, conclusion)    None                 BOOL
FORALL        (body,)                  variable name        BOOL
EXISTS        (body,)                  variable name        BOOL
EQ ... GE     (left, right)            None                 BOOL
ADD           (x1, ..., xn), n >= 2    None                 INT or REAL
SUB           (left, right)            None                 INT or REAL
MUL           (INT k, t)               None                 type of t
============  =======================  ===================  ======

``ref`` is an OBJ leaf (an object id) or a VAR leaf (a bound variable).
``B2I`` (truth value to 0/1) has no surface syntax; grounding writes
``count(o. phi)`` as a sum of ``B2I(phi[o])``. A number is REAL when it
involves ``mass`` (masses are floats), INT otherwise.

Nodes are built only by a :class:`NodeFactory`, which shares equal nodes (so
that structural equality is identity, ``is``) and simplifies trivial cases in
the manner of pysmt's ``FormulaManager``. Nodes compare and hash by identity;
``==`` never builds a formula.

A node's text form (:func:`format_goal`, ``str(node)``) is defined here with
the nodes, so that this module is the bottom of the goal language: the type
errors of the factory quote the node, and the walkers, the parser and every
target build on it. :func:`fold` is the one bottom-up, memoised, iterative
traversal (deep formulas do not hit Python's recursion limit), which both the
text form and :class:`~mocct_smt.goals.walker.Walker` use.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Any, TypeVar

from mocct_smt.goals.errors import GoalTypeError
from mocct_smt.goals.ops import Op

__all__ = ["Node", "NodeFactory", "Type", "fold", "format_goal"]

T = TypeVar("T")


#: The comparison kinds, in the order of the grammar's CMP.
COMPARISONS: frozenset[Op] = frozenset({Op.EQ, Op.NE, Op.LT, Op.LE, Op.GT, Op.GE})
#: Kinds that bind a variable (the payload) in their single child.
BINDERS: frozenset[Op] = frozenset({Op.FORALL, Op.EXISTS, Op.COUNT})

_FOLD = {
    Op.EQ: lambda a, b: a == b,
    Op.NE: lambda a, b: a != b,
    Op.LT: lambda a, b: a < b,
    Op.LE: lambda a, b: a <= b,
    Op.GT: lambda a, b: a > b,
    Op.GE: lambda a, b: a >= b,
}


class Type(Enum):
    """The type of a node."""

    BOOL = "truth value"
    INT = "integer"
    REAL = "real"
    OBJ = "object"


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class Node:
    """One formula node; build nodes with a :class:`NodeFactory` only.

    Attributes
    ----------
    op
        The kind of node.
    args
        The children, see the table in the module docstring.
    payload
        The integer value, name, site, tag or bound variable (see the table),
        or ``None``.
    type
        The node's type.
    """

    op: Op
    args: tuple[Node, ...]
    payload: int | str | None
    type: Type

    @property
    def is_bool(self) -> bool:
        """Whether the node is a truth value."""
        return self.type is Type.BOOL

    @property
    def is_int(self) -> bool:
        """Whether the node is an integer-valued number (not ``mass``)."""
        return self.type is Type.INT

    @property
    def is_real(self) -> bool:
        """Whether the node is a real-valued number (it involves ``mass``)."""
        return self.type is Type.REAL

    @property
    def is_number(self) -> bool:
        """Whether the node is a number, integer or real."""
        return self.type is Type.INT or self.type is Type.REAL

    @property
    def value(self) -> int:
        """The value of an INT node."""
        if self.op is not Op.INT or not isinstance(self.payload, int):
            raise ValueError(f"{self.op.name} node has no integer value")
        return self.payload

    @property
    def name(self) -> str:
        """The string payload (name, site, tag or variable) of the node."""
        if not isinstance(self.payload, str):
            raise ValueError(f"{self.op.name} node has no name")
        return self.payload

    def __str__(self) -> str:
        return format_goal(self)

    def __repr__(self) -> str:
        return f"Node({self})"


def fold(node: Node, visit: Callable[[Node, list[T]], T], memo: dict[Node, T] | None = None) -> T:
    """``visit`` applied bottom-up to every node of the DAG under ``node``, once each.

    Parameters
    ----------
    node
        The root.
    visit
        Called as ``visit(n, results of n's children, in order)``.
    memo
        Results by node, kept across calls (a shared node is visited once
        per memo); a fresh one by default.

    Returns
    -------
    object
        ``visit``'s result at ``node``.
    """
    memo = {} if memo is None else memo
    if node in memo:
        return memo[node]
    stack: list[tuple[Node, bool]] = [(node, False)]
    while stack:
        current, expanded = stack.pop()
        if current in memo:
            continue
        if expanded:
            memo[current] = visit(current, [memo[c] for c in current.args])
        else:
            stack.append((current, True))
            stack.extend((c, False) for c in reversed(current.args) if c not in memo)
    return memo[node]


# ---------------------------------------------------------------- text form
#
# Printed so that it parses back: for every node built by a NodeFactory from
# the surface language, ``parse_goal(format_goal(n), vocab, factory) is n``.
# Parentheses are written only where the grammar needs them, with one
# exception for readability: a comparison under ``!`` is parenthesised
# (``!(num(G1) == 4)``). A comparison chain prints expanded
# (``0 < num(G2) & num(G2) < num(G1)``); a negative constant prints as
# ``(0 - 3)``, since the grammar has no negative literals. B2I nodes, which
# appear only in grounded formulas, print as ``[phi]`` (Iverson's bracket);
# that notation is for reading only and does not parse.

# Grammar levels, loosest first. A child is wrapped in parentheses when its
# level is below what its position needs.
_IMPLIES, _OR, _AND, _UNARY, _COMPARE, _SUM, _TERM = range(1, 8)

# (text, level, open): ``open`` means the text ends in a quantifier body that
# would swallow whatever followed it, so it must be wrapped unless it is last.
_Printed = tuple[str, int, bool]


def _wrap(child: _Printed, level: int, last: bool = False) -> str:
    text, child_level, open_ = child
    if child_level < level or (open_ and not last):
        return f"({text})"
    return text


def _print_int(node: Node, args: Sequence[_Printed]) -> _Printed:
    if node.value < 0:
        return f"0 - {-node.value}", _SUM, False
    return str(node.value), _TERM, False


def _print_not(node: Node, args: Sequence[_Printed]) -> _Printed:
    text, level, open_ = args[0]
    if level < _UNARY or level == _COMPARE:
        return f"!({text})", _UNARY, False
    return f"!{text}", _UNARY, open_


def _print_junction(node: Node, args: Sequence[_Printed]) -> _Printed:
    level = _AND if node.op is Op.AND else _OR
    last = len(args) - 1
    parts = [_wrap(a, level + 1, i == last) for i, a in enumerate(args)]
    open_ = args[last][2] and args[last][1] >= level + 1
    return f" {node.op.value} ".join(parts), level, open_


def _print_implies(node: Node, args: Sequence[_Printed]) -> _Printed:
    return f"{_wrap(args[0], _OR)} -> {_wrap(args[1], _IMPLIES, last=True)}", _IMPLIES, args[1][2]


def _print_compare(node: Node, args: Sequence[_Printed]) -> _Printed:
    left, right = (_wrap(a, _SUM) for a in args)
    return f"{left} {node.op.value} {right}", _COMPARE, False


def _print_add(node: Node, args: Sequence[_Printed]) -> _Printed:
    return " + ".join(_wrap(a, _SUM if i == 0 else _TERM) for i, a in enumerate(args)), _SUM, False


_PRINT: dict[Op, Callable[[Node, Sequence[_Printed]], _Printed]] = {
    Op.TRUE: lambda n, a: ("true", _TERM, False),
    Op.FALSE: lambda n, a: ("false", _TERM, False),
    Op.INT: _print_int,
    Op.OBJ: lambda n, a: (n.name, _TERM, False),
    Op.VAR: lambda n, a: (n.name, _TERM, False),
    Op.AT: lambda n, a: (f"at({a[0][0]}, {n.name})", _TERM, False),
    Op.TAG: lambda n, a: (f"{n.name}({a[0][0]})", _TERM, False),
    Op.NUM: lambda n, a: (f"num({n.name})", _TERM, False),
    Op.MASS: lambda n, a: (f"mass({n.name})", _TERM, False),
    Op.COUNT: lambda n, a: (f"count({n.name}. {a[0][0]})", _TERM, False),
    Op.B2I: lambda n, a: (f"[{a[0][0]}]", _TERM, False),
    Op.NOT: _print_not,
    Op.AND: _print_junction,
    Op.OR: _print_junction,
    Op.IMPLIES: _print_implies,
    Op.FORALL: lambda n, a: (f"{n.op.value} {n.name}. {a[0][0]}", _UNARY, True),
    Op.EXISTS: lambda n, a: (f"{n.op.value} {n.name}. {a[0][0]}", _UNARY, True),
    **dict.fromkeys((Op.EQ, Op.NE, Op.LT, Op.LE, Op.GT, Op.GE), _print_compare),
    Op.ADD: _print_add,
    Op.SUB: lambda n, a: (f"{_wrap(a[0], _SUM)} - {_wrap(a[1], _TERM)}", _SUM, False),
    Op.MUL: lambda n, a: (f"{a[0][0]} * {_wrap(a[1], _TERM)}", _TERM, False),
}


def format_goal(node: Node) -> str:
    """Return ``node`` in the goal language (the text form above).

    Parameters
    ----------
    node
        A formula (or a number) built by a ``NodeFactory``.

    Returns
    -------
    str
        Text that :func:`~mocct_smt.goals.parser.parse_goal` turns back into
        the identical node (with the same vocabulary and factory), for every
        formula without B2I nodes.
    """
    return fold(node, lambda n, args: _PRINT[n.op](n, args))[0]


def describe(node: Node, limit: int = 40) -> str:
    """Return the printed form of ``node``, shortened for error messages."""
    text = str(node)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def need_bool(node: Node, op: str, unary: bool = False) -> None:
    """Raise :class:`GoalTypeError` unless ``node`` is a truth value."""
    if not node.is_bool:
        what = "an object" if node.type is Type.OBJ else "a number"
        needs = "a truth value" if unary else "truth values"
        raise GoalTypeError(f"{describe(node)} is {what}, but '{op}' needs {needs}")


def need_number(node: Node, context: str) -> None:
    """Raise :class:`GoalTypeError` unless ``node`` is a number.

    ``context`` is ``"comparison"`` or an arithmetic operator (``"+"``).
    """
    if not node.is_number:
        what = "object" if node.type is Type.OBJ else "truth value"
        if context == "comparison":
            head = "comparison needs numbers"
        elif context == "*":
            head = "'*' needs a number"
        else:
            head = f"'{context}' needs numbers"
        raise GoalTypeError(f"{head}, got {what} {describe(node)}")


def _need_ref(node: Node, op: str) -> None:
    if node.op is not Op.OBJ and node.op is not Op.VAR:
        raise GoalTypeError(f"'{op}' needs an object or variable, got {describe(node)}")


class NodeFactory:
    """Builds nodes, sharing equal ones and simplifying trivial cases.

    Two calls with the same arguments return the same object, so that
    ``f.And(a, b) is f.And(a, b)``. The simplifications keep every node in a
    canonical form, which :func:`format_goal` and
    :func:`~mocct_smt.goals.parser.parse_goal` preserve:

    - ``And``/``Or`` flatten nested ``And``/``Or``, drop neutral constants and
      repeated arguments, and absorb (``And`` with FALSE is FALSE); with no
      argument left they give the neutral constant, with one, that argument.
    - ``Not(TRUE)`` is FALSE, ``Not(Not(x))`` is ``x``.
    - ``Implies`` with a constant side reduces (``TRUE -> x`` is ``x``,
      ``x -> FALSE`` is ``Not(x)``, ...).
    - ``ForAll(v, TRUE)`` is TRUE, ``Exists(v, FALSE)`` is FALSE,
      ``Count(v, FALSE)`` is 0 (true on every domain, even an empty one).
    - Comparisons of two INTs fold to TRUE/FALSE.
    - ``Add`` flattens nested ``Add``, sums its INT arguments into one constant
      placed last (dropped when 0); ``Sub`` of two INTs folds and ``x - 0``
      is ``x``; ``Mul(k, t)`` folds constants, ``Mul(0, t)`` is 0,
      ``Mul(1, t)`` is ``t``, ``Mul(k, Mul(j, t))`` is ``Mul(k*j, t)``, and a
      negative ``k`` gives ``Sub(0, Mul(-k, t))`` (the grammar has no
      negative literals).
    - ``B2I(TRUE)`` is 1, ``B2I(FALSE)`` is 0.

    Every constructor checks the types of its arguments and raises
    :class:`~mocct_smt.goals.errors.GoalTypeError` (without position).
    """

    def __init__(self) -> None:
        self._table: dict[tuple[Any, ...], Node] = {}
        self._true = self._make(Op.TRUE, (), None, Type.BOOL)
        self._false = self._make(Op.FALSE, (), None, Type.BOOL)

    def __len__(self) -> int:
        """Number of distinct nodes built so far."""
        return len(self._table)

    def _make(self, op: Op, args: tuple[Node, ...], payload: int | str | None, type_: Type) -> Node:
        # Node equality is identity, so the key compares children by identity.
        key = (op, args, type(payload), payload)
        node = self._table.get(key)
        if node is None:
            node = Node(op, args, payload, type_)
            self._table[key] = node
        return node

    # Leaves -----------------------------------------------------------------

    def TRUE(self) -> Node:
        """Return the constant true."""
        return self._true

    def FALSE(self) -> Node:
        """Return the constant false."""
        return self._false

    def Bool(self, value: bool) -> Node:
        """Return TRUE or FALSE."""
        return self._true if value else self._false

    def Int(self, value: int) -> Node:
        """Return the integer constant ``value``."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise GoalTypeError(f"an integer constant needs an int, got {value!r}")
        return self._make(Op.INT, (), value, Type.INT)

    def Obj(self, name: str) -> Node:
        """Return a reference to the object with id ``name``."""
        return self._make(Op.OBJ, (), name, Type.OBJ)

    def Var(self, name: str) -> Node:
        """Return a reference to the bound variable ``name``."""
        return self._make(Op.VAR, (), name, Type.OBJ)

    # Atoms ------------------------------------------------------------------

    def At(self, ref: Node, site: str) -> Node:
        """Return ``at(ref, site)``; ``ref`` is an OBJ or VAR leaf."""
        _need_ref(ref, "at")
        return self._make(Op.AT, (ref,), site, Type.BOOL)

    def Tag(self, tag: str, ref: Node) -> Node:
        """Return ``tag(ref)``; ``ref`` is an OBJ or VAR leaf."""
        _need_ref(ref, tag)
        return self._make(Op.TAG, (ref,), tag, Type.BOOL)

    def Num(self, site: str) -> Node:
        """Return ``num(site)``, the number of objects at ``site``."""
        return self._make(Op.NUM, (), site, Type.INT)

    def Mass(self, site: str) -> Node:
        """Return ``mass(site)``, the total mass at ``site``."""
        return self._make(Op.MASS, (), site, Type.REAL)

    def Count(self, var: str, body: Node) -> Node:
        """Return ``count(var. body)``."""
        need_bool(body, "count", unary=True)
        if body is self._false:
            return self.Int(0)
        return self._make(Op.COUNT, (body,), var, Type.INT)

    def B2I(self, cond: Node) -> Node:
        """Return 1 if ``cond`` holds, else 0 (no surface syntax)."""
        need_bool(cond, "count", unary=True)
        if cond is self._true:
            return self.Int(1)
        if cond is self._false:
            return self.Int(0)
        return self._make(Op.B2I, (cond,), None, Type.INT)

    # Connectives ------------------------------------------------------------

    def Not(self, x: Node) -> Node:
        """Return ``!x``."""
        need_bool(x, "!", unary=True)
        if x is self._true:
            return self._false
        if x is self._false:
            return self._true
        if x.op is Op.NOT:
            return x.args[0]
        return self._make(Op.NOT, (x,), None, Type.BOOL)

    def _junction(self, op: Op, args: tuple[Node, ...], symbol: str) -> Node:
        unit, zero = (self._true, self._false) if op is Op.AND else (self._false, self._true)
        flat: dict[Node, None] = {}  # an ordered set
        for a in args:
            need_bool(a, symbol)
            if a is zero:
                return zero
            if a is unit:
                continue
            for b in a.args if a.op is op else (a,):
                flat[b] = None
        if not flat:
            return unit
        if len(flat) == 1:
            return next(iter(flat))
        return self._make(op, tuple(flat), None, Type.BOOL)

    def And(self, *args: Node) -> Node:
        """Return the conjunction of ``args`` (TRUE for none)."""
        return self._junction(Op.AND, args, "&")

    def Or(self, *args: Node) -> Node:
        """Return the disjunction of ``args`` (FALSE for none)."""
        return self._junction(Op.OR, args, "|")

    def Implies(self, premise: Node, conclusion: Node) -> Node:
        """Return ``premise -> conclusion``."""
        need_bool(premise, "->")
        need_bool(conclusion, "->")
        if premise is self._true:
            return conclusion
        if premise is self._false or conclusion is self._true:
            return self._true
        if conclusion is self._false:
            return self.Not(premise)
        return self._make(Op.IMPLIES, (premise, conclusion), None, Type.BOOL)

    def ForAll(self, var: str, body: Node) -> Node:
        """Return ``forall var. body``."""
        need_bool(body, "forall", unary=True)
        if body is self._true:
            return body
        return self._make(Op.FORALL, (body,), var, Type.BOOL)

    def Exists(self, var: str, body: Node) -> Node:
        """Return ``exists var. body``."""
        need_bool(body, "exists", unary=True)
        if body is self._false:
            return body
        return self._make(Op.EXISTS, (body,), var, Type.BOOL)

    # Comparisons ------------------------------------------------------------

    def Compare(self, op: Op, left: Node, right: Node) -> Node:
        """Return the comparison ``left op right`` (``op`` in EQ ... GE)."""
        if op not in COMPARISONS:
            raise ValueError(f"{op.name} is not a comparison")
        need_number(left, "comparison")
        need_number(right, "comparison")
        if left.op is Op.INT and right.op is Op.INT:
            return self.Bool(_FOLD[op](left.value, right.value))
        return self._make(op, (left, right), None, Type.BOOL)

    def Eq(self, left: Node, right: Node) -> Node:
        """Return ``left == right``."""
        return self.Compare(Op.EQ, left, right)

    def Ne(self, left: Node, right: Node) -> Node:
        """Return ``left != right``."""
        return self.Compare(Op.NE, left, right)

    def Lt(self, left: Node, right: Node) -> Node:
        """Return ``left < right``."""
        return self.Compare(Op.LT, left, right)

    def Le(self, left: Node, right: Node) -> Node:
        """Return ``left <= right``."""
        return self.Compare(Op.LE, left, right)

    def Gt(self, left: Node, right: Node) -> Node:
        """Return ``left > right``."""
        return self.Compare(Op.GT, left, right)

    def Ge(self, left: Node, right: Node) -> Node:
        """Return ``left >= right``."""
        return self.Compare(Op.GE, left, right)

    # Arithmetic -------------------------------------------------------------

    @staticmethod
    def _number_type(args: tuple[Node, ...]) -> Type:
        return Type.REAL if any(a.type is Type.REAL for a in args) else Type.INT

    def Add(self, *args: Node) -> Node:
        """Return the sum of ``args`` (0 for none)."""
        terms: list[Node] = []
        constant = 0
        for a in args:
            need_number(a, "+")
            for b in a.args if a.op is Op.ADD else (a,):
                if b.op is Op.INT:
                    constant += b.value
                else:
                    terms.append(b)
        if constant != 0 or not terms:
            terms.append(self.Int(constant))
        if len(terms) == 1:
            return terms[0]
        args_ = tuple(terms)
        return self._make(Op.ADD, args_, None, self._number_type(args_))

    def Sub(self, left: Node, right: Node) -> Node:
        """Return ``left - right``."""
        need_number(left, "-")
        need_number(right, "-")
        if left.op is Op.INT and right.op is Op.INT:
            return self.Int(left.value - right.value)
        if right.op is Op.INT and right.value == 0:
            return left
        args = (left, right)
        return self._make(Op.SUB, args, None, self._number_type(args))

    def Mul(self, k: int | Node, t: Node) -> Node:
        """Return ``k * t`` for an integer constant ``k``."""
        if isinstance(k, Node):
            if k.op is not Op.INT:
                raise GoalTypeError(f"'*' needs an integer constant on its left, got {describe(k)}")
            k = k.value
        need_number(t, "*")
        if k < 0:
            return self.Sub(self.Int(0), self.Mul(-k, t))
        if k == 0:
            return self.Int(0)
        if t.op is Op.INT:
            return self.Int(k * t.value)
        if k == 1:
            return t
        if t.op is Op.MUL:
            k, t = k * t.args[0].value, t.args[1]
        return self._make(Op.MUL, (self.Int(k), t), None, t.type)

    # Generic ----------------------------------------------------------------

    def apply(self, op: Op, args: tuple[Node, ...], payload: int | str | None = None) -> Node:
        """Build a node of kind ``op`` through the simplifying constructors.

        This is how walkers rebuild a node with new children.
        """
        if op is Op.TRUE:
            return self._true
        if op is Op.FALSE:
            return self._false
        if op in COMPARISONS:
            return self.Compare(op, *args)
        if op is Op.AND:
            return self.And(*args)
        if op is Op.OR:
            return self.Or(*args)
        if op is Op.ADD:
            return self.Add(*args)
        if op is Op.NOT:
            return self.Not(args[0])
        if op is Op.IMPLIES:
            return self.Implies(args[0], args[1])
        if op is Op.SUB:
            return self.Sub(args[0], args[1])
        if op is Op.MUL:
            return self.Mul(args[0], args[1])
        if op is Op.B2I:
            return self.B2I(args[0])
        if isinstance(payload, int) and op is Op.INT:
            return self.Int(payload)
        if not isinstance(payload, str):
            raise ValueError(f"{op.name} node needs a name payload")
        if op is Op.OBJ:
            return self.Obj(payload)
        if op is Op.VAR:
            return self.Var(payload)
        if op is Op.AT:
            return self.At(args[0], payload)
        if op is Op.TAG:
            return self.Tag(payload, args[0])
        if op is Op.NUM:
            return self.Num(payload)
        if op is Op.MASS:
            return self.Mass(payload)
        if op is Op.COUNT:
            return self.Count(payload, args[0])
        if op is Op.FORALL:
            return self.ForAll(payload, args[0])
        if op is Op.EXISTS:
            return self.Exists(payload, args[0])
        raise ValueError(f"unknown node kind {op!r}")  # pragma: no cover
