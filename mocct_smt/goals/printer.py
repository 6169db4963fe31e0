"""Printing formulas in the goal language, so that they parse back.

For every node built by a :class:`~mocct_smt.goals.ast.NodeFactory` from the
surface language, ``parse_goal(format_goal(n), vocab, factory) is n``.
Parentheses are written only where the grammar needs them, with one
exception for readability: a comparison under ``!`` is parenthesised
(``!(num(G1) == 4)``). A comparison chain prints expanded
(``0 < num(G2) & num(G2) < num(G1)``); a negative constant prints as
``(0 - 3)``, since the grammar has no negative literals.

B2I nodes, which appear only in grounded formulas, print as ``[phi]``
(Iverson's bracket); that notation is for reading only and does not parse.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from mocct_smt.goals.walker import Walker

if TYPE_CHECKING:  # Node.__str__ prints through this module: no import of ast at run time
    from mocct_smt.goals.ast import Node

__all__ = ["format_goal"]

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


class _Printer(Walker[_Printed]):
    def walk_true(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return "true", _TERM, False

    def walk_false(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return "false", _TERM, False

    def walk_int(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        if node.value < 0:
            return f"0 - {-node.value}", _SUM, False
        return str(node.value), _TERM, False

    def walk_obj(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return node.name, _TERM, False

    walk_var = walk_obj

    def walk_at(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"at({args[0][0]}, {node.name})", _TERM, False

    def walk_tag(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"{node.name}({args[0][0]})", _TERM, False

    def walk_num(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"num({node.name})", _TERM, False

    def walk_mass(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"mass({node.name})", _TERM, False

    def walk_count(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"count({node.name}. {args[0][0]})", _TERM, False

    def walk_b2i(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"[{args[0][0]}]", _TERM, False

    def walk_not(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        text, level, open_ = args[0]
        if level < _UNARY or level == _COMPARE:
            return f"!({text})", _UNARY, False
        return f"!{text}", _UNARY, open_

    def _junction(self, args: Sequence[_Printed], symbol: str, level: int) -> _Printed:
        last = len(args) - 1
        parts = [_wrap(a, level + 1, i == last) for i, a in enumerate(args)]
        open_ = args[last][2] and args[last][1] >= level + 1
        return f" {symbol} ".join(parts), level, open_

    def walk_and(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return self._junction(args, "&", _AND)

    def walk_or(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return self._junction(args, "|", _OR)

    def walk_implies(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        left = _wrap(args[0], _OR)
        right = _wrap(args[1], _IMPLIES, last=True)
        return f"{left} -> {right}", _IMPLIES, args[1][2]

    def walk_forall(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"{node.op.value} {node.name}. {args[0][0]}", _UNARY, True

    walk_exists = walk_forall

    def _compare(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        left, right = (_wrap(a, _SUM) for a in args)
        return f"{left} {node.op.value} {right}", _COMPARE, False

    walk_eq = walk_ne = walk_lt = walk_le = walk_gt = walk_ge = _compare

    def walk_add(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        parts = [_wrap(a, _SUM if i == 0 else _TERM) for i, a in enumerate(args)]
        return " + ".join(parts), _SUM, False

    def walk_sub(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"{_wrap(args[0], _SUM)} - {_wrap(args[1], _TERM)}", _SUM, False

    def walk_mul(self, node: Node, args: Sequence[_Printed]) -> _Printed:
        return f"{args[0][0]} * {_wrap(args[1], _TERM)}", _TERM, False


def format_goal(node: Node) -> str:
    """Return ``node`` in the goal language.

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
    return _Printer().walk(node)[0]
