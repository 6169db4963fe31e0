"""Tests of grounding and of the walker base."""

from __future__ import annotations

from collections.abc import Sequence

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mocct_smt.goals import (
    GoalNameError,
    Node,
    NodeFactory,
    Op,
    UnsupportedGoalError,
    Walker,
    evaluate,
    free_variables,
    ground,
    parse_goal,
)
from tests.goals.helpers import OBJECTS, TAGS_OF, VOCAB, formulas, states, world_of_state
from tests.goals.test_parser import F1, F2, F3

FACTORY = NodeFactory()
GROUNDED_KINDS = {
    Op.TRUE, Op.FALSE, Op.INT, Op.OBJ, Op.AT, Op.NUM, Op.MASS, Op.B2I,
    Op.NOT, Op.AND, Op.OR, Op.IMPLIES,
    Op.EQ, Op.NE, Op.LT, Op.LE, Op.GT, Op.GE, Op.ADD, Op.SUB, Op.MUL,
}  # fmt: skip


def kinds(node: Node) -> set[Op]:
    """Return the kinds of all nodes under ``node``."""
    found = {node.op}
    for a in node.args:
        found |= kinds(a)
    return found


def g(text: str) -> Node:
    """Return the grounded form of ``text`` over the test objects."""
    return ground(parse_goal(text, VOCAB, FACTORY), OBJECTS, TAGS_OF, FACTORY)


def test_ground_f1_keeps_only_pink_cylinders() -> None:
    """Tests that F1 grounds to the conjunction over the pink cylinders o1 and o-4."""
    f = FACTORY
    assert g(F1) is f.And(f.At(f.Obj("o1"), "G1"), f.At(f.Obj("o-4"), "G1"))


def test_ground_f2_count_drops_objects_without_the_tag() -> None:
    """Tests that the count of F2 becomes a sum of B2I terms over the pink objects only."""
    f = FACTORY
    count = f.Add(*(f.B2I(f.At(f.Obj(o), "G1")) for o in ("o1", "o2", "o-4")))
    assert g(F2) is f.And(f.Ge(count, f.Int(2)), f.Eq(f.Num("G1"), f.Int(4)))


def test_ground_f3_has_nothing_to_expand() -> None:
    """Tests that a goal without quantifiers grounds to itself."""
    assert g(F3) is parse_goal(F3, VOCAB, FACTORY)


@pytest.mark.parametrize(
    ("text", "grounded"),
    [
        ("forall o. cube(o) -> at(o, G1)", "true"),
        ("exists o. cube(o)", "false"),
        ("count(o. cube(o) & at(o, G1)) == 0", "true"),
        ("count(o. red-ish(o)) + num(G1) > 1", "num(G1) + 1 > 1"),
        ("exists o. pink(o) & !cylinder(o) & at(o, G2)", "at(o2, G2)"),
        (
            "forall o. exists p. at(o, G1) | at(p, G2)",
            "(at(o1, G1) | at(o1, G2) | at(o2, G2) | at(o3, G2) | at(o-4, G2))"
            " & (at(o2, G1) | at(o1, G2) | at(o2, G2) | at(o3, G2) | at(o-4, G2))"
            " & (at(o3, G1) | at(o1, G2) | at(o2, G2) | at(o3, G2) | at(o-4, G2))"
            " & (at(o-4, G1) | at(o1, G2) | at(o2, G2) | at(o3, G2) | at(o-4, G2))",
        ),
    ],
)
def test_ground_simplifies_decided_parts(text: str, grounded: str) -> None:
    """Tests that tags are decided and the factory drops what they settle."""
    assert g(text) is parse_goal(grounded, VOCAB, FACTORY)


def test_ground_over_no_objects() -> None:
    """Tests the empty domain: forall is true, exists false, count zero."""
    f = FACTORY
    assert ground(parse_goal("forall o. at(o, G1)", VOCAB, f), (), {}, f) is f.TRUE()
    assert ground(parse_goal("exists o. at(o, G1)", VOCAB, f), (), {}, f) is f.FALSE()
    assert ground(parse_goal("count(o. at(o, G1)) == 0", VOCAB, f), (), {}, f) is f.TRUE()


def test_ground_rejects_free_variables_and_unknown_objects() -> None:
    """Tests that ground names a free variable or an object outside its domain."""
    f = FACTORY
    with pytest.raises(GoalNameError, match="unbound variable 'x'") as info:
        ground(f.At(f.Var("x"), "G1"), OBJECTS, TAGS_OF, f)
    assert info.value.kind == "unbound variable"
    with pytest.raises(GoalNameError, match="unknown object 'o9'"):
        ground(f.At(f.Obj("o9"), "G1"), OBJECTS, TAGS_OF, f)


def test_free_variables() -> None:
    """Tests that free_variables lists the unbound variables, sorted."""
    f = FACTORY
    x, y = f.Var("x"), f.Var("y")
    node = f.And(f.At(y, "G1"), f.ForAll("x", f.At(x, "G2")), f.Tag("pink", x))
    assert free_variables(node) == ("x", "y")
    assert free_variables(parse_goal(F1, VOCAB, f)) == ()


@settings(max_examples=300, deadline=None)
@given(st.data(), states)
def test_ground_agrees_with_evaluate(data: st.DataObject, state: tuple[int, ...]) -> None:
    """Tests that a random goal and its grounding have the same value on random states."""
    node = data.draw(formulas(FACTORY, depth=4))
    grounded = ground(node, OBJECTS, TAGS_OF, FACTORY)
    assert kinds(grounded) <= GROUNDED_KINDS
    world = world_of_state(state)
    assert evaluate(grounded, world) is evaluate(node, world)


def test_ground_into_another_factory() -> None:
    """Tests that every node of a grounding comes from the factory it was given."""
    other = NodeFactory()
    grounded = ground(parse_goal(F2, VOCAB, FACTORY), OBJECTS, TAGS_OF, other)
    assert grounded is ground(parse_goal(F2, VOCAB, other), OBJECTS, TAGS_OF, other)


class _CountAtoms(Walker[int]):
    """Counts AT atoms; handles only the kinds of grounded F1."""

    def __init__(self) -> None:
        super().__init__()
        self.calls = 0

    def walk_obj(self, node: Node, args: Sequence[int]) -> int:
        return 0

    def walk_at(self, node: Node, args: Sequence[int]) -> int:
        self.calls += 1
        return 1

    def walk_and(self, node: Node, args: Sequence[int]) -> int:
        return sum(args)

    walk_or = walk_and


def test_walker_memoises_shared_nodes() -> None:
    """Tests that a walker visits a node shared in the DAG once."""
    f = FACTORY
    a, b, c = (f.At(f.Obj(o), "G1") for o in ("o1", "o2", "o3"))
    walker = _CountAtoms()
    assert walker.walk(f.And(f.Or(a, b), f.Or(a, c))) == 4
    assert walker.calls == 3
    assert walker.walk(f.Or(b, c)) == 2
    assert walker.calls == 3


def test_walker_raises_named_error_for_unhandled_kinds() -> None:
    """Tests that a kind without handler raises UnsupportedGoalError naming walker and kind."""
    with pytest.raises(UnsupportedGoalError) as info:
        _CountAtoms().walk(g(F2))
    assert (info.value.walker, info.value.op) == ("_CountAtoms", "B2I")
    assert str(info.value) == "goal: _CountAtoms does not support B2I nodes"


def test_walker_handles_deep_formulas() -> None:
    """Tests that the iterative walk does not hit Python's recursion limit."""
    f = FACTORY
    node = f.At(f.Obj("o1"), "G1")
    for i in range(5000):
        node = f.And(f.At(f.Obj(f"x{i}"), "G1"), f.Not(node)) if i % 2 else f.Not(node)
    assert len(str(node)) > 5000
