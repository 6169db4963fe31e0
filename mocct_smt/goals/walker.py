"""A memoising, bottom-up walker over formula DAGs (pysmt's ``DagWalker``).

Subclass :class:`Walker` and override one ``walk_<op>`` method per node kind
the target handles (``walk_and``, ``walk_at``, ``walk_b2i``, ...; the name is
``"walk_" + op.name.lower()``). Each method receives the node and the results
of walking its children, in order. Every kind left alone raises
:class:`~mocct_smt.goals.errors.UnsupportedGoalError` through
:meth:`Walker.walk_error`, so a target states what it does not support
instead of failing obscurely.

The walk is :func:`~mocct_smt.goals.ast.fold`: iterative (deep formulas do
not hit Python's recursion limit) and memoised by node identity, so a node
shared in the DAG is walked once per walker. Binders (FORALL, EXISTS, COUNT) are walked like any node: their body
is walked with its variable free. Targets that need bindings walk grounded
formulas (:func:`~mocct_smt.goals.ground.ground`) instead.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Generic, NoReturn, TypeVar

from mocct_smt.goals.ast import Node, fold
from mocct_smt.goals.errors import UnsupportedGoalError
from mocct_smt.goals.ops import Op

__all__ = ["Walker"]

T = TypeVar("T")


class Walker(Generic[T]):
    """Bottom-up walker with one handler per :class:`~mocct_smt.goals.ops.Op`.

    Results are memoised for the lifetime of the walker; create a new walker
    when the context that the handlers depend on changes.
    """

    def __init__(self) -> None:
        self.memo: dict[Node, T] = {}
        self._handlers: dict[Op, Callable[[Node, Sequence[T]], T]] = {
            op: getattr(self, "walk_" + op.name.lower()) for op in Op
        }

    def walk(self, node: Node) -> T:
        """Return the result of walking ``node``.

        Raises
        ------
        UnsupportedGoalError
            If the formula holds a node kind the walker does not handle.
        """
        handlers = self._handlers
        return fold(node, lambda n, args: handlers[n.op](n, args), self.memo)

    def walk_error(self, node: Node, args: Sequence[T] = ()) -> NoReturn:
        """Raise :class:`UnsupportedGoalError` for ``node``."""
        raise UnsupportedGoalError(type(self).__name__, node.op.name)

    def walk_true(self, node: Node, args: Sequence[T]) -> T:
        """Handle TRUE."""
        return self.walk_error(node, args)

    def walk_false(self, node: Node, args: Sequence[T]) -> T:
        """Handle FALSE."""
        return self.walk_error(node, args)

    def walk_int(self, node: Node, args: Sequence[T]) -> T:
        """Handle an integer constant."""
        return self.walk_error(node, args)

    def walk_obj(self, node: Node, args: Sequence[T]) -> T:
        """Handle an object reference."""
        return self.walk_error(node, args)

    def walk_var(self, node: Node, args: Sequence[T]) -> T:
        """Handle a variable reference."""
        return self.walk_error(node, args)

    def walk_at(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``at(ref, site)``."""
        return self.walk_error(node, args)

    def walk_tag(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``tag(ref)``."""
        return self.walk_error(node, args)

    def walk_num(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``num(site)``."""
        return self.walk_error(node, args)

    def walk_mass(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``mass(site)``."""
        return self.walk_error(node, args)

    def walk_count(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``count(var. body)``."""
        return self.walk_error(node, args)

    def walk_b2i(self, node: Node, args: Sequence[T]) -> T:
        """Handle B2I (truth value as 0/1)."""
        return self.walk_error(node, args)

    def walk_not(self, node: Node, args: Sequence[T]) -> T:
        """Handle negation."""
        return self.walk_error(node, args)

    def walk_and(self, node: Node, args: Sequence[T]) -> T:
        """Handle conjunction."""
        return self.walk_error(node, args)

    def walk_or(self, node: Node, args: Sequence[T]) -> T:
        """Handle disjunction."""
        return self.walk_error(node, args)

    def walk_implies(self, node: Node, args: Sequence[T]) -> T:
        """Handle implication."""
        return self.walk_error(node, args)

    def walk_forall(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``forall var. body``."""
        return self.walk_error(node, args)

    def walk_exists(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``exists var. body``."""
        return self.walk_error(node, args)

    def walk_eq(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``==``."""
        return self.walk_error(node, args)

    def walk_ne(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``!=``."""
        return self.walk_error(node, args)

    def walk_lt(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``<``."""
        return self.walk_error(node, args)

    def walk_le(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``<=``."""
        return self.walk_error(node, args)

    def walk_gt(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``>``."""
        return self.walk_error(node, args)

    def walk_ge(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``>=``."""
        return self.walk_error(node, args)

    def walk_add(self, node: Node, args: Sequence[T]) -> T:
        """Handle a sum."""
        return self.walk_error(node, args)

    def walk_sub(self, node: Node, args: Sequence[T]) -> T:
        """Handle a difference."""
        return self.walk_error(node, args)

    def walk_mul(self, node: Node, args: Sequence[T]) -> T:
        """Handle ``k * t``."""
        return self.walk_error(node, args)
