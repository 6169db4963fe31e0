"""The kinds of goal formula nodes (:class:`Op`), apart from the nodes themselves.

A leaf module: :mod:`.walker` dispatches on these kinds, and :mod:`.ast`
(whose nodes print through :mod:`.printer`, a walker) imports them too, so
the kinds live below both and the printer closes no loop through the nodes.
:class:`Op` is re-exported by :mod:`.ast` and the package.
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
