"""Exceptions of mocct-smt.

Every error the toolkit raises on purpose derives from :class:`MocctError`, so
that the command line can turn it into one clear line and exit code 1. Where a
built-in exception fits, the subclass inherits it too.
"""

from __future__ import annotations


class MocctError(Exception):
    """Root of every error raised by mocct-smt on purpose."""


class InstanceError(MocctError, ValueError):
    """An instance file breaks a rule of SPEC Section 1.

    Parameters
    ----------
    source
        The file name (or ``"<dict>"`` for instances built in Python).
    field
        The field that is wrong, as a dotted path (``"objects[2].mass"``).
    message
        What is wrong, stated as the rule.
    line
        The line in the file, where the parser knows it.
    detail
        Extra lines shown under the message (the caret under a goal's
        syntax error); not part of ``str()``.
    """

    def __init__(
        self,
        source: str,
        field: str,
        message: str,
        line: int | None = None,
        detail: str | None = None,
    ):
        self.source = source
        self.detail = detail
        self.field = field
        self.message = message
        self.line = line
        where = f"{source}:{line}" if line is not None else source
        super().__init__(f"{where}: {field}: {message}" if field else f"{where}: {message}")


class PlanError(MocctError, ValueError):
    """A plan file is malformed, or a plan breaks a rule of the step model.

    Parameters
    ----------
    message
        The rule that is broken, e.g.
        ``"step 2, unit r1+r2: mass 4 exceeds pair capacity 3"``.
    step
        The 1-based step where the rule is broken, if any.
    """

    def __init__(self, message: str, step: int | None = None):
        self.message = message
        self.step = step
        super().__init__(message)


class InvalidPlanError(MocctError):
    """An engine returned a plan that the validator rejects (a bug in the engine)."""


class EngineUnavailableError(MocctError):
    """The requested engine does not exist or cannot run on this machine."""


class UsageError(MocctError):
    """A command was called with arguments that do not fit together."""


class EngineOptionError(UsageError, ValueError):
    """An engine was given an option it does not have, or a value of the wrong kind."""


class OutputError(MocctError):
    """An output file (plan, PDDL, SMT-LIB, figure) cannot be written."""


class DeadlineReached(Exception):
    """Raised by a successor function that ran past the search's deadline.

    One expansion can enumerate many thousands of steps (four robots, many
    destinations); a successor function that checks the clock raises this so
    that :func:`mocct_smt.engines.search.best_first` stops at the time limit
    instead of after the expansion, and returns its best plan so far as usual.
    Not a :class:`MocctError`: it never reaches the user.

    Raised by :meth:`mocct_smt.deadline.Deadline.check` for every limit of a
    solve, not only its time.

    Parameters
    ----------
    reason
        Why the solve stops: ``"time limit"``, ``"interrupted"``,
        ``"memory limit"`` or ``"stop requested"`` (the result's
        ``stats["stopped"]``).
    """

    def __init__(self, reason: str = "time limit") -> None:
        self.reason = reason
        super().__init__(reason)


def one_line(message: object) -> str:
    """``message`` as one printable line: control characters (a newline in a user's id) escaped.

    Error messages quote what the user wrote; a name or field holding a
    newline or an escape sequence must not break the one-line rule of the
    command line, nor drive the terminal.
    """
    text = str(message)
    if text.isprintable():
        return text
    return "".join(ch if ch.isprintable() else ascii(ch)[1:-1] for ch in text)
