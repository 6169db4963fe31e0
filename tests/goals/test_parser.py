"""Tests of the goal parser: grammar, precedence, names and errors."""

from __future__ import annotations

import pytest

from mocct_smt.goals import (
    GoalError,
    GoalNameError,
    GoalSyntaxError,
    GoalTypeError,
    GoalVocabulary,
    NodeFactory,
    Op,
    parse_goal,
)
from tests.goals.helpers import VOCAB

F1 = "forall o. pink(o) & cylinder(o) -> at(o, G1)"
F2 = "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4"
F3 = "0 < num(G2) < num(G1) & num(G3) == num(G1) + num(G2)"


@pytest.fixture
def f() -> NodeFactory:
    return NodeFactory()


def test_f1_quantifier_body_takes_the_implication(f: NodeFactory) -> None:
    """Tests that F1 reads as forall o. ((pink(o) & cylinder(o)) -> at(o, G1))."""
    o = f.Var("o")
    expected = f.ForAll(
        "o", f.Implies(f.And(f.Tag("pink", o), f.Tag("cylinder", o)), f.At(o, "G1"))
    )
    assert parse_goal(F1, VOCAB, f) is expected


def test_f2_count_and_num(f: NodeFactory) -> None:
    """Tests that F2 is a conjunction of a count comparison and a num equation."""
    o = f.Var("o")
    count = f.Count("o", f.And(f.Tag("pink", o), f.At(o, "G1")))
    expected = f.And(f.Ge(count, f.Int(2)), f.Eq(f.Num("G1"), f.Int(4)))
    assert parse_goal(F2, VOCAB, f) is expected


def test_f3_chain_expands_to_conjunction(f: NodeFactory) -> None:
    """Tests that the chain 0 < a < b in F3 means 0 < a & a < b."""
    g1, g2, g3 = f.Num("G1"), f.Num("G2"), f.Num("G3")
    expected = f.And(f.Lt(f.Int(0), g2), f.Lt(g2, g1), f.Eq(g3, f.Add(g1, g2)))
    assert parse_goal(F3, VOCAB, f) is expected


@pytest.mark.parametrize(
    ("text", "same_as"),
    [
        ("at(o1, G1) | at(o2, G1) & at(o3, G1)", "at(o1, G1) | (at(o2, G1) & at(o3, G1))"),
        ("at(o1, G1) -> at(o2, G1) -> at(o3, G1)", "at(o1, G1) -> (at(o2, G1) -> at(o3, G1))"),
        ("at(o1, G1) | at(o2, G1) -> at(o3, G1)", "(at(o1, G1) | at(o2, G1)) -> at(o3, G1)"),
        ("!at(o1, G1) & at(o2, G1)", "(!at(o1, G1)) & at(o2, G1)"),
        ("not at(o1, G1) and at(o2, G1) or true", "((!at(o1, G1)) & at(o2, G1)) | true"),
        (
            "at(o1, G1) & exists o. at(o, G2) | at(o, G3)",
            "at(o1, G1) & (exists o. (at(o, G2) | at(o, G3)))",
        ),
        ("num(G1) = 2", "num(G1) == 2"),
        ("num(G1)-num(G2) > 3-1", "(num(G1) - num(G2)) > 2"),
        ("num(G1) - num(G2) + num(G3) > 0", "((num(G1) - num(G2)) + num(G3)) > 0"),
        ("2 * num(G1) + 1 >= 3", "((2 * num(G1)) + 1) >= 3"),
        ("2 * 3 * num(G1) > 0", "6 * num(G1) > 0"),
        ("true->at(o1, G1)", "at(o1, G1)"),
        ("num(o-4) >= 1 & red-ish(o3)", "(num(o-4) >= 1) & red-ish(o3)"),
        ("1 < 2 < 3", "true"),
        ("count(o. at(o, G1) & false) == 0", "true"),
        ("forall o.\n  pink(o) &\n  cylinder(o)\n  -> at(o, G1)", F1),
    ],
)
def test_precedence_and_lexing(f: NodeFactory, text: str, same_as: str) -> None:
    """Tests precedence, associativity, '=' as '==', hyphens and folding by parsing both forms."""
    assert parse_goal(text, VOCAB, f) is parse_goal(same_as, VOCAB, f)


def test_object_ids_and_variables_are_distinct_leaves(f: NodeFactory) -> None:
    """Tests that an object id becomes an OBJ leaf and a bound variable a VAR leaf."""
    node = parse_goal(
        "exists o. at(o, G1) & at(o1, o)", GoalVocabulary(["o1"], ["o1", "o", "G1"], []), f
    )
    body = node.args[0]
    assert body.args[0].args[0].op is Op.VAR
    assert body.args[1].args[0].op is Op.OBJ
    assert body.args[1].payload == "o"  # a site may share a variable's name


def test_keywords_are_accepted_as_site_names(f: NodeFactory) -> None:
    """Tests that a site named like a keyword can be written where a site is expected."""
    vocab = GoalVocabulary(["o1"], ["o1", "at"], [])
    assert parse_goal("at(o1, at)", vocab, f) is f.At(f.Obj("o1"), "at")


def test_factory_is_optional() -> None:
    """Tests that parse_goal builds its own factory when given none."""
    assert parse_goal(F1, VOCAB).op is Op.FORALL


# Errors -----------------------------------------------------------------------


def test_syntax_error_on_a_multiline_goal() -> None:
    """Tests line, column, text and the caret of a syntax error in the second line."""
    text = "forall o.\n  (pink(o) & at(o, G1)\n   & num(G1) == 2"
    with pytest.raises(GoalSyntaxError) as info:
        parse_goal(text, VOCAB)
    error = info.value
    assert (error.line, error.column) == (3, 18)
    assert error.text == "   & num(G1) == 2"
    assert error.short == "goal: line 3, column 18: expected ')' but found end of goal"
    assert str(error) == (
        "goal: line 3, column 18: expected ')' but found end of goal\n"
        "     & num(G1) == 2\n"
        "                   ^"
    )
    assert isinstance(error, SyntaxError) and isinstance(error, GoalError)
    assert (error.lineno, error.offset, error.filename) == (3, 18, "goal")


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ("forall o. (pink(o) at(o, G1))", "expected ')' but found 'at'", 20),
        ("at(o1 G1)", "expected ',' but found 'G1'", 7),
        ("", "expected a formula but found end of goal", 1),
        ("at(o1, G1) at(o2, G1)", "expected end of goal but found 'at'", 12),
        ("G1 == 2", "expected a formula but found 'G1'", 1),
        ("forall . at(o1, G1)", "expected a variable but found '.'", 8),
        ("forall at. true", "expected a variable but found 'at'", 8),
        ("forall o at(o, G1)", "expected '.' but found 'at'", 10),
        ("num(G1) # 2", "unexpected character '#'", 9),
        ("at(, G1)", "expected an object but found ','", 4),
        ("num(2)", "expected a site but found '2'", 5),
        ("num(G1) + > 2", "expected a formula but found '>'", 11),
    ],
)
def test_syntax_error_messages(text: str, message: str, column: int) -> None:
    """Tests the message and column of each kind of syntax error."""
    with pytest.raises(GoalSyntaxError) as info:
        parse_goal(text, VOCAB)
    assert info.value.message == message
    assert (info.value.line, info.value.column) == (1, column)


def test_deep_nesting_is_a_syntax_error() -> None:
    """Tests that absurdly deep parentheses give a syntax error, not a RecursionError."""
    with pytest.raises(GoalSyntaxError, match="nested too deeply"):
        parse_goal("(" * 5000 + "true" + ")" * 5000, VOCAB)


@pytest.mark.parametrize(
    ("text", "kind", "name", "suggestion", "message", "column"),
    [
        (
            "forall o. pnk(o) -> at(o, G1)",
            "unknown tag",
            "pnk",
            "pink",
            "unknown tag 'pnk'; did you mean 'pink'?",
            11,
        ),
        ("num(Q9) > 1", "unknown site", "Q9", None, "unknown site 'Q9'", 5),
        ("num(G11) > 1", "unknown site", "G11", "G1", "unknown site 'G11'; did you mean 'G1'?", 5),
        (
            "at(o11, G1)",
            "unknown object",
            "o11",
            "o1",
            "unknown object 'o11'; did you mean 'o1'?",
            4,
        ),
        ("at(box, G1)", "unknown object", "box", None, "unknown object 'box'", 4),
        (
            "(forall o. pink(o)) & at(o, G1)",
            "unbound variable",
            "o",
            None,
            "unbound variable 'o'",
            26,
        ),
        (
            "forall obj. at(ob, G1)",
            "unbound variable",
            "ob",
            "obj",
            "unbound variable 'ob'; did you mean 'obj'?",
            16,
        ),
        ("forall o1. pink(o1)", "shadowing", "o1", None, "variable 'o1' shadows object 'o1'", 8),
        (
            "count(o2. pink(o2)) > 1",
            "shadowing",
            "o2",
            None,
            "variable 'o2' shadows object 'o2'",
            7,
        ),
        (
            "forall o. exists o. at(o, G1)",
            "shadowing",
            "o",
            None,
            "variable 'o' shadows variable 'o' bound around it",
            18,
        ),
    ],
)
def test_name_errors(
    text: str, kind: str, name: str, suggestion: str | None, message: str, column: int
) -> None:
    """Tests each kind of name error: its fields, message and position."""
    with pytest.raises(GoalNameError) as info:
        parse_goal(text, VOCAB)
    error = info.value
    assert (error.kind, error.name, error.suggestion) == (kind, name, suggestion)
    assert error.message == message
    assert error.short == f"goal: line 1, column {column}: {message}"
    assert isinstance(error, NameError)


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ("num(G1) & at(o1, G1)", "num(G1) is a number, but '&' needs truth values", 1),
        ("at(o1, G1) and num(G1) + 1", "num(G1) + 1 is a number, but 'and' needs truth values", 16),
        ("at(o1, G1) | 3", "3 is a number, but '|' needs truth values", 14),
        ("num(G1) -> true", "num(G1) is a number, but '->' needs truth values", 1),
        ("!num(G1)", "num(G1) is a number, but '!' needs a truth value", 2),
        (
            "forall o. count(p. at(p, G1))",
            "count(p. at(p, G1)) is a number, but 'forall' needs a truth value",
            11,
        ),
        ("count(o. mass(G1)) > 0", "mass(G1) is a number, but 'count' needs a truth value", 10),
        ("mass(G1)", "mass(G1) is a number, but a goal must be a truth value", 1),
        ("at(o1, G1) < 2", "comparison needs numbers, got truth value at(o1, G1)", 1),
        ("0 < num(G1) < true", "comparison needs numbers, got truth value true", 15),
        ("num(G1) + pink(o1) > 0", "'+' needs numbers, got truth value pink(o1)", 11),
        (
            "1 - (at(o1, G1) & at(o2, G1)) > 0",
            "'-' needs numbers, got truth value at(o1, G1) & at(o2, G1)",
            5,
        ),
        ("2 * at(o1, G1) > 0", "'*' needs a number, got truth value at(o1, G1)", 5),
    ],
)
def test_type_errors(text: str, message: str, column: int) -> None:
    """Tests type errors both ways: numbers as truth values and truth values as numbers."""
    with pytest.raises(GoalTypeError) as info:
        parse_goal(text, VOCAB)
    assert info.value.message == message
    assert (info.value.line, info.value.column) == (1, column)
    assert isinstance(info.value, TypeError)


def test_factory_checks_types_without_position(f: NodeFactory) -> None:
    """Tests that the factory refuses ill-typed nodes built in Python."""
    with pytest.raises(GoalTypeError) as info:
        f.And(f.Num("G1"), f.TRUE())
    assert str(info.value) == "goal: num(G1) is a number, but '&' needs truth values"
    assert info.value.line is None
    with pytest.raises(GoalTypeError, match="comparison needs numbers"):
        f.Lt(f.TRUE(), f.Int(1))
