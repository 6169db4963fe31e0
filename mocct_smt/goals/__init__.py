"""The goal language of SPEC Section 4: parse, print, evaluate, ground.

Typical use::

    vocab = GoalVocabulary(objects=("o1", "o2"), sites=("o1", "o2", "G1"), tags={"pink"})
    factory = NodeFactory()
    goal = parse_goal("forall o. pink(o) -> at(o, G1)", vocab, factory)
    format_goal(goal)                                   # 'forall o. pink(o) -> at(o, G1)'
    test = compile_goal(goal, objects, sites, tags_of, mass_of)
    test((2, 0))                                        # obj_site: site indices per object

Formulas are immutable, shared :class:`Node` objects built by a
:class:`NodeFactory`; targets (evaluators, z3, PDDL) are :class:`Walker`
subclasses over grounded formulas (:func:`ground`).
"""

from mocct_smt.goals.ast import Node, NodeFactory, Type, format_goal
from mocct_smt.goals.errors import (
    GoalError,
    GoalNameError,
    GoalSyntaxError,
    GoalTypeError,
    UnsupportedGoalError,
)
from mocct_smt.goals.evaluate import World, compile_goal, evaluate
from mocct_smt.goals.ground import free_variables, ground
from mocct_smt.goals.ops import Op
from mocct_smt.goals.parser import KEYWORDS, parse_goal
from mocct_smt.goals.vocab import GoalVocabulary
from mocct_smt.goals.walker import Walker

__all__ = [
    "KEYWORDS",
    "GoalError",
    "GoalNameError",
    "GoalSyntaxError",
    "GoalTypeError",
    "GoalVocabulary",
    "Node",
    "NodeFactory",
    "Op",
    "Type",
    "UnsupportedGoalError",
    "Walker",
    "World",
    "compile_goal",
    "evaluate",
    "format_goal",
    "free_variables",
    "ground",
    "parse_goal",
]
