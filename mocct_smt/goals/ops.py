"""The kinds of goal formula nodes (:class:`Op`), apart from the nodes themselves.

A leaf module below :mod:`.ast` (the nodes and their text form) and
:mod:`.walker` (which dispatches on these kinds). :class:`Op` is exported by
the package.
"""

from __future__ import annotations

from enum import Enum

__all__ = ["Op"]


class Op(Enum):
    """The kinds of formula nodes."""

    TRUE = "true"
    FALSE = "false"
    INT = "int"
    OBJ = "obj"
    VAR = "var"
    AT = "at"
    TAG = "tag"
    NUM = "num"
    MASS = "mass"
    COUNT = "count"
    B2I = "b2i"
    NOT = "!"
    AND = "&"
    OR = "|"
    IMPLIES = "->"
    FORALL = "forall"
    EXISTS = "exists"
    EQ = "=="
    NE = "!="
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="
    ADD = "+"
    SUB = "-"
    MUL = "*"
