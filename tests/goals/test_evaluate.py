"""Tests of the reference evaluator and the compiled evaluator."""

from __future__ import annotations

import importlib
from fractions import Fraction
from unittest import mock

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mocct_smt.goals import (
    GoalNameError,
    GoalSyntaxError,
    NodeFactory,
    compile_goal,
    evaluate,
    parse_goal,
)
from tests.goals.helpers import (
    ALL_SITES,
    MASS_OF,
    OBJECTS,
    TAGS_OF,
    VOCAB,
    formulas,
    states,
    world_of,
    world_of_state,
)
from tests.goals.test_parser import F1, F2, F3

FACTORY = NodeFactory()
# o1, o-4: pink cylinders; o2: pink; o3: cylinder, red-ish.
HOME = {"o1": "o1", "o2": "o2", "o3": "o3", "o-4": "o-4"}


def at(**moves: str) -> dict[str, str]:
    """Return the state where the objects are home except those moved (o_4 is o-4)."""
    return HOME | {k.replace("_", "-"): v for k, v in moves.items()}


CASES = [
    # F1: every pink cylinder (o1, o-4) at G1; others anywhere.
    (F1, at(), False),
    (F1, at(o1="G1"), False),
    (F1, at(o1="G1", o_4="G1"), True),
    (F1, at(o1="G1", o_4="G1", o2="G2", o3="G1"), True),
    # F2: at least two pink objects at G1, and four objects at G1.
    (F2, at(o1="G1", o2="G1", o3="G1", o_4="G1"), True),
    (F2, at(o1="G1", o2="G1", o3="G1"), False),
    (F2, at(o1="G1", o3="G1", o_4="G2"), False),
    # F3: 0 < num(G2) < num(G1) and num(G3) == num(G1) + num(G2).
    (F3, at(o1="G1", o2="G1", o3="G2"), False),
    (F3, at(o1="G1", o2="G1", o3="G2", o_4="G3"), False),
    (
        "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2)",
        at(o1="G1", o2="G1", o3="G2", o_4="G3"),
        True,
    ),
    ("0 < num(G2) < num(G1)", at(o1="G1", o3="G2"), False),
    ("0 < num(G2) <= num(G1)", at(o1="G1", o3="G2"), True),
    ("num(G1) == 0 < num(G2)", at(o3="G2"), True),
    ("3 > num(G1) >= 2 != num(G2)", at(o1="G1", o2="G1"), True),
    # Implications.
    ("at(o1, G1) -> at(o2, G1)", at(), True),
    ("at(o1, G1) -> at(o2, G1)", at(o1="G1"), False),
    ("at(o1, G1) -> at(o2, G1) -> at(o3, G1)", at(o1="G1", o2="G1"), False),
    ("(at(o1, G1) -> at(o2, G1)) -> at(o3, G1)", at(), False),
    # count, exists, tags, bundles on object sites.
    ("count(o. cylinder(o)) == 3", at(), True),
    ("count(o. red-ish(o) | at(o, G2)) == 2", at(o1="G2"), True),
    ("count(o. at(o, o1)) == 2", at(o2="o1"), True),
    ("exists o. at(o, G3) & !pink(o)", at(o2="G3"), False),
    ("exists o. at(o, G3) & !pink(o)", at(o3="G3"), True),
    ("forall o. exists p. !at(o, G1) & pink(p)", at(), True),
    ("num(o1) == 2 & at(o2, o1)", at(o2="o1"), True),
    # mass: o1 1.0, o2 0.5, o3 2.25, o-4 0.75.
    ("mass(G1) == 1.5", at(), None),
    ("2 * mass(G1) == 3", at(o1="G1", o2="G1"), True),
    ("mass(G1) > 1 & mass(G1) < 2", at(o1="G1", o2="G1"), True),
    ("mass(G1) + mass(G2) == 4 + num(G3)", at(o1="G1", o3="G2", o_4="G2"), True),
    ("mass(G1) - mass(G2) == 0", at(), True),
    ("true & !false", at(), True),
]


@pytest.mark.parametrize(("text", "site_of", "expected"), [c for c in CASES if c[2] is not None])
def test_evaluate_hand_made_states(text: str, site_of: dict[str, str], expected: bool) -> None:
    """Tests the paper's goals, chains, implications, count, exists and mass on known states."""
    node = parse_goal(text, VOCAB, FACTORY)
    assert evaluate(node, world_of(site_of)) is expected
    test = compile_goal(node, OBJECTS, ALL_SITES, TAGS_OF, MASS_OF)
    state = tuple(ALL_SITES.index(site_of[o]) for o in OBJECTS)
    assert test(state) is expected


def test_mass_is_an_exact_fraction_and_counts_are_ints() -> None:
    """Tests that mass sums to an exact Fraction while num and count stay ints."""
    f = FACTORY
    world = world_of(at(o1="G1", o2="G1"))
    mass = evaluate(f.Mass("G1"), world)
    assert mass == Fraction(3, 2) and isinstance(mass, Fraction)
    num = evaluate(f.Num("G1"), world)
    assert num == 2 and type(num) is int
    count = evaluate(parse_goal("count(o. pink(o)) == 3", VOCAB, f).args[0], world)
    assert count == 3 and type(count) is int


def test_variable_is_not_a_site() -> None:
    """Tests that a bound variable cannot stand where a site id belongs."""
    with pytest.raises(GoalNameError, match="unknown site 'p'"):
        parse_goal("forall o. exists p. at(o, p)", VOCAB, FACTORY)


def test_decimal_literal_is_a_syntax_error() -> None:
    """Tests that the grammar has no decimal literals: '1.5' does not parse."""
    with pytest.raises(GoalSyntaxError, match="expected end of goal but found '.'"):
        parse_goal("mass(G1) == 1.5", VOCAB, FACTORY)


def test_evaluate_rejects_unknown_objects() -> None:
    """Tests that evaluating a goal on a world without its object names the object."""
    node = parse_goal("at(o1, G1)", VOCAB, FACTORY)
    with pytest.raises(GoalNameError, match="unknown object 'o1'"):
        evaluate(node, world_of({"o2": "G1"}))


def test_compile_goal_rejects_sites_outside_the_site_list() -> None:
    """Tests that compile_goal names a goal site missing from the caller's site list."""
    node = parse_goal("num(G3) > 0", VOCAB, FACTORY)
    with pytest.raises(GoalNameError, match="unknown site 'G3'"):
        compile_goal(node, OBJECTS, ("o1", "o2", "o3", "o-4", "G1"), TAGS_OF, MASS_OF)


def test_compiled_goal_on_a_large_domain() -> None:
    """Tests the compiled evaluator, code and closures alike, on many objects."""
    from mocct_smt.goals import GoalVocabulary, World

    n = 400
    objects = tuple(f"o{i}" for i in range(n))
    sites = ("G1", *objects)
    tags_of = {o: frozenset({"pink"}) for o in objects[::2]}
    vocab = GoalVocabulary(objects, sites, {"pink"})
    node = parse_goal("count(o. pink(o) & at(o, G1)) >= 100 & exists o. !at(o, G1)", vocab)
    mass_of = dict.fromkeys(objects, 1.0)
    state = tuple(0 if i < 250 else i + 1 for i in range(n))  # 125 pink objects at G1
    assert compile_goal(node, objects, sites, tags_of, mass_of)(state) is True
    world = World({o: sites[k] for o, k in zip(objects, state, strict=True)}, tags_of, mass_of)
    assert evaluate(node, world) is True


@settings(max_examples=300, deadline=None)
@given(st.data(), states)
def test_compile_goal_agrees_with_evaluate(data: st.DataObject, state: tuple[int, ...]) -> None:
    """Tests that the compiled evaluator agrees with the reference evaluator on random goals and states."""
    node = data.draw(formulas(FACTORY, depth=4))
    test = compile_goal(node, OBJECTS, ALL_SITES, TAGS_OF, MASS_OF)
    assert test(state) is evaluate(node, world_of_state(state))


@settings(max_examples=100, deadline=None)
@given(st.data(), states)
def test_closure_fallback_agrees_with_evaluate(data: st.DataObject, state: tuple[int, ...]) -> None:
    """Tests that the closure evaluator used for huge goals agrees with the reference evaluator."""
    # The package exports the function evaluate, which hides the module of that name.
    module = importlib.import_module("mocct_smt.goals.evaluate")
    node = data.draw(formulas(FACTORY, depth=4))
    with mock.patch.object(module, "_MAX_SOURCE", 0):
        test = compile_goal(node, OBJECTS, ALL_SITES, TAGS_OF, MASS_OF)
    assert bool(test(state)) is evaluate(node, world_of_state(state))
