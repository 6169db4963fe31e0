"""Errors of the goal language (SPEC Section 4).

Every goal error derives from :class:`GoalError` (itself a
:class:`~mocct_smt.errors.MocctError`) and, where one fits, from the matching
built-in exception. An error that knows where in the goal text it happened
carries ``line`` and ``column`` (both 1-based) and ``text`` (the source line),
and prints as one line of message followed by the source line and a caret::

    goal: line 2, column 9: expected ')' but found '&'
      (pink(o) & at(o, G1)
              ^

:attr:`GoalError.short` is the first line alone, for one-line reports.
"""

from __future__ import annotations

from mocct_smt.errors import MocctError

__all__ = [
    "GoalError",
    "GoalNameError",
    "GoalSyntaxError",
    "GoalTypeError",
    "UnsupportedGoalError",
]


def _locate(source: str, offset: int) -> tuple[int, int, str]:
    """Return the 1-based line and column of ``offset`` and the text of its line."""
    offset = max(0, min(offset, len(source)))
    line = source.count("\n", 0, offset) + 1
    start = source.rfind("\n", 0, offset) + 1
    end = source.find("\n", offset)
    if end < 0:
        end = len(source)
    return line, offset - start + 1, source[start:end].rstrip("\r")


#: Width of the source excerpt shown above the caret.
WINDOW = 60


def _window(text: str, column: int, width: int = WINDOW) -> tuple[str, int]:
    """About ``width`` characters of ``text`` around ``column``, and the column within them.

    A long goal is cut around the error, with ``...`` marking what is left
    out, so that the caret line stays readable.
    """
    if len(text) <= width:
        return text, column
    start = max(0, min(column - 1 - width // 2, len(text) - width))
    end = start + width
    head = "..." if start > 0 else ""
    tail = "..." if end < len(text) else ""
    return head + text[start:end] + tail, column - start + len(head)


class GoalError(MocctError):
    """Root of every error about a goal formula.

    Parameters
    ----------
    message
        What is wrong, without position (e.g. ``"unknown site 'Q9'"``).
    source
        The whole goal text, when the error comes from parsing it.
    offset
        The 0-based character offset into ``source`` where the error is.

    Attributes
    ----------
    message
        As given.
    line, column
        1-based position, or ``None`` when the error has no position (for
        example when a formula is built in Python through the factory).
    text
        The source line that holds the error, or ``None``.
    """

    def __init__(self, message: str, source: str | None = None, offset: int | None = None):
        self.message = message
        self.line: int | None = None
        self.column: int | None = None
        self.text: str | None = None
        if source is not None and offset is not None:
            self.line, self.column, self.text = _locate(source, offset)
        super().__init__(self.short)

    @property
    def short(self) -> str:
        """The one-line form: position (when known) and message."""
        if self.line is None:
            return f"goal: {self.message}"
        return f"goal: line {self.line}, column {self.column}: {self.message}"

    def __str__(self) -> str:
        if self.text is None or self.column is None:
            return self.short
        text, column = _window(self.text, self.column)
        # Keep tabs in the caret line so that the caret lines up under them.
        pad = "".join(c if c == "\t" else " " for c in text[: column - 1])
        return f"{self.short}\n  {text}\n  {pad}^"


class GoalSyntaxError(GoalError, SyntaxError):
    """The goal text does not follow the grammar of SPEC Section 4.

    Also fills the attributes of :class:`SyntaxError` (``msg``, ``filename``
    ``"goal"``, ``lineno``, ``offset``), so that tracebacks show the caret.
    """

    def __init__(self, message: str, source: str, offset: int):
        super().__init__(message, source, offset)
        self.msg = message
        self.filename = "goal"
        self.lineno = self.line
        self.offset = self.column


class GoalNameError(GoalError, NameError):
    """A name in the goal is not known in its namespace.

    Parameters
    ----------
    kind
        ``"unknown object"``, ``"unknown site"``, ``"unknown tag"``,
        ``"unbound variable"`` or ``"shadowing"`` (a quantifier variable named
        like an object, or like a variable already bound around it).
    name
        The name as written.
    suggestion
        The closest known name of the right namespace, or ``None``.
    message
        The full message; by default ``"{kind} '{name}'"`` followed by
        ``"; did you mean '{suggestion}'?"`` when there is a suggestion.
    source, offset
        As for :class:`GoalError`.
    """

    def __init__(
        self,
        kind: str,
        name: str,
        suggestion: str | None = None,
        message: str | None = None,
        source: str | None = None,
        offset: int | None = None,
    ):
        self.kind = kind
        self.suggestion = suggestion
        if message is None:
            message = f"{kind} '{name}'"
            if suggestion is not None:
                message += f"; did you mean '{suggestion}'?"
        super().__init__(message, source, offset)
        self.name = name


class GoalTypeError(GoalError, TypeError):
    """A number stands where a truth value belongs, or the reverse."""


class UnsupportedGoalError(GoalError):
    """A walker met a node kind that its target does not handle.

    Parameters
    ----------
    walker
        The name of the walker class.
    op
        The name of the node kind (an :class:`~mocct_smt.goals.ast.Op` name).
    """

    def __init__(self, walker: str, op: str):
        self.walker = walker
        self.op = op
        super().__init__(f"{walker} does not support {op} nodes")
