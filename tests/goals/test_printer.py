"""Tests that printed goals parse back to the identical node."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mocct_smt.goals import Node, NodeFactory, format_goal, parse_goal
from tests.goals.helpers import VOCAB, formulas
from tests.goals.test_parser import F1, F2, F3

# One factory for the whole module: round trips must give the very same node.
FACTORY = NodeFactory()


@pytest.mark.parametrize(
    ("text", "printed"),
    [
        (F1, F1),
        (F2, F2),
        (F3, "0 < num(G2) & num(G2) < num(G1) & num(G3) == num(G1) + num(G2)"),
        ("(forall o. at(o, G1)) & at(o1, G2)", "(forall o. at(o, G1)) & at(o1, G2)"),
        ("at(o1, G2) & forall o. at(o, G1)", "at(o1, G2) & forall o. at(o, G1)"),
        ("(at(o1, G2) & forall o. at(o, G1)) | true", "true"),
        (
            "(at(o1, G2) & forall o. at(o, G1)) | at(o2, G1)",
            "(at(o1, G2) & forall o. at(o, G1)) | at(o2, G1)",
        ),
        ("!(num(G1) == 4)", "!(num(G1) == 4)"),
        ("!(at(o1, G1) | at(o2, G1))", "!(at(o1, G1) | at(o2, G1))"),
        ("(at(o1, G1) -> at(o2, G1)) -> at(o3, G1)", "(at(o1, G1) -> at(o2, G1)) -> at(o3, G1)"),
        ("num(G1) - (num(G2) - num(G3)) > 0", "num(G1) - (num(G2) - num(G3)) > 0"),
        ("num(G1) + (num(G2) - num(G3)) > 0", "num(G1) + (num(G2) - num(G3)) > 0"),
        ("2 * (num(G1) + 1) > 0", "2 * (num(G1) + 1) > 0"),
        ("num(G1) + 1 - 4 < 0", "num(G1) + 1 - 4 < 0"),
        ("1 + num(G1) + 2 < 0 - 3", "num(G1) + 3 < 0 - 3"),
        ("mass(G1) + (0 - 2) >= 1", "mass(G1) + (0 - 2) >= 1"),
    ],
)
def test_format(text: str, printed: str) -> None:
    """Tests the printed form of parsed goals, and that it parses back to the same node."""
    node = parse_goal(text, VOCAB, FACTORY)
    assert format_goal(node) == printed
    assert parse_goal(printed, VOCAB, FACTORY) is node


def test_negative_multiplier_prints_as_subtraction() -> None:
    """Tests that -3 * t, which has no literal syntax, prints as 0 - 3 * t and parses back."""
    f = FACTORY
    node = f.Lt(f.Mul(-3, f.Num("G1")), f.Int(1))
    assert format_goal(node) == "0 - 3 * num(G1) < 1"
    assert parse_goal(format_goal(node), VOCAB, f) is node


def test_grounded_b2i_prints_as_iverson_bracket() -> None:
    """Tests that B2I, which has no surface syntax, still prints for reading."""
    f = FACTORY
    node = f.Ge(f.Add(f.B2I(f.At(f.Obj("o1"), "G1")), f.B2I(f.At(f.Obj("o2"), "G1"))), f.Int(1))
    assert format_goal(node) == "[at(o1, G1)] + [at(o2, G1)] >= 1"


def test_str_and_repr_use_the_printer() -> None:
    """Tests that str() and repr() of a node show the goal text."""
    node = parse_goal(F2, VOCAB, FACTORY)
    assert str(node) == F2
    assert repr(node) == f"Node({F2})"


@settings(max_examples=300, deadline=None)
@given(st.data())
def test_round_trip_of_random_formulas(data: st.DataObject) -> None:
    """Tests that every random factory-built formula prints and parses back to itself."""
    node: Node = data.draw(formulas(FACTORY, depth=4))
    text = format_goal(node)
    assert parse_goal(text, VOCAB, FACTORY) is node, text
