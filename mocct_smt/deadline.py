"""One place that decides "stop now": the time limit, the memory limit, Ctrl-C and a stop request.

A solve makes one :class:`Deadline` from its options and makes it *active*
(:func:`active`) for everything it runs. Every long computation — the search
loops, the root heuristic and each bound inside it, the SMT encoding's
action enumeration — asks the active deadline (:func:`check`, or
``current().check()`` in a hot loop), which raises
:class:`~mocct_smt.errors.DeadlineReached` with the reason. The engine that
made the deadline catches it and returns its best plan so far with an honest
status (``feasible`` with a plan, ``unknown`` without) and
``stats["stopped"]`` set to the reason.

Why a context variable and not an argument: a bound is built by a function
of the instance alone (``walk_bound(inst)``) and called from several engines
(astar, smt's propagator, lns, ons); threading a deadline by hand through
each of them is what let the root heuristic run outside every limit. An
activated deadline is never looser than the one around it (:func:`active`
takes the earlier instant), so an engine run inside another (lns's repair by
astar) stops at whichever limit comes first.

Ctrl-C: in the main thread it is the :class:`KeyboardInterrupt` itself,
which :mod:`mocct_smt.interrupt` raises again when a finalizer swallows it;
every engine catches it as ``"interrupted"``. Other threads never see that
exception (z3's callbacks run in the thread of its check), so there an
activated deadline reads the flag in which the guard records every SIGINT,
and stops with reason ``"interrupted"``. (Not in the main thread: stopping
there on the flag, before a re-raised interrupt arrives, let that interrupt
land after the solve, outside every handler.) Threads start with no active
deadline (Python copies no context into a new thread); code run in another
thread is handed the :class:`Deadline` object itself.

Code that cannot ask — a third-party parser's inner loops (PyYAML scans a
run of 20 MB of spaces in one call), networkx's shortest paths of a large
distance matrix — runs under :func:`preempting`, which raises the same
:class:`~mocct_smt.errors.DeadlineReached` in the main thread at the
deadline's instant, wherever it is (the command line loads an instance so,
within its ``--time-limit``).
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator

from . import interrupt
from .errors import DeadlineReached

__all__ = ["STOPS", "Deadline", "active", "check", "current", "now", "preempting", "rss_mb", "stop_reason"]

_MAIN = threading.main_thread()

#: Seconds between two readings of the resident memory (psutil costs a few microseconds).
MEMORY_EVERY_S = 0.05

#: The clock every deadline reads: :func:`time.perf_counter`. A test of a time limit replaces it with a
#: fake clock (``monkeypatch.setattr(mocct_smt.deadline, "clock", fake)``), so that no test depends on real time.
clock: Callable[[], float] = time.perf_counter


def now() -> float:
    """The time by the deadlines' clock (:data:`clock`), in seconds."""
    return clock()


def rss_mb() -> float:
    """The resident memory of this process, in MB."""
    import psutil

    return float(psutil.Process(os.getpid()).memory_info().rss) / (1024 * 1024)


class Deadline:
    """When a solve must stop: an instant, a memory limit, Ctrl-C, a stop request.

    Parameters
    ----------
    at
        An instant of the deadlines' clock (:func:`now`, :func:`time.perf_counter`), or ``None`` (no time limit).
    memory_mb
        Resident memory limit in MB (``math.inf``: none).
    stop
        Asked at every check: ``True`` stops as a time limit does
        (reason ``"stop requested"``).
    interruptible
        Whether a Ctrl-C recorded by :mod:`mocct_smt.interrupt` stops it
        outside the main thread (every solve's deadline does; the inactive
        default does not, so that code run outside a solve is left to
        Python's own :class:`KeyboardInterrupt`).

    Attributes
    ----------
    peak_mb
        The largest resident memory read so far (0 before the first reading).
    """

    __slots__ = ("_next_memory", "at", "interruptible", "memory_mb", "peak_mb", "stop")

    def __init__(
        self,
        at: float | None = None,
        *,
        memory_mb: float = math.inf,
        stop: Callable[[], bool] | None = None,
        interruptible: bool = True,
    ) -> None:
        self.at = at
        self.memory_mb = memory_mb
        self.stop = stop
        self.interruptible = interruptible
        self.peak_mb = 0.0
        self._next_memory = 0.0

    @classmethod
    def after(
        cls, seconds: float | None, *, memory_mb: float = math.inf, stop: Callable[[], bool] | None = None
    ) -> Deadline:
        """A deadline ``seconds`` from now (``None``: no time limit)."""
        at = None if seconds is None else now() + max(0.0, seconds)
        return cls(at, memory_mb=memory_mb, stop=stop)

    def remaining(self) -> float | None:
        """Seconds left (``None``: no time limit; never negative)."""
        return None if self.at is None else max(0.0, self.at - now())

    def within(self, seconds: float | None) -> Deadline:
        """A deadline ending ``seconds`` from now or at this one, whichever is earlier (same other limits)."""
        at = self.at
        if seconds is not None:
            mine = now() + max(0.0, seconds)
            at = mine if at is None else min(at, mine)
        return self._with_at(at)

    def share(self, fraction: float, cap: float | None = None) -> Deadline:
        """A sub-budget: ``fraction`` of the time left (at most ``cap`` seconds; ``cap`` alone without a limit)."""
        left = self.remaining()
        seconds = cap if left is None else (left * fraction if cap is None else min(cap, left * fraction))
        return self.within(seconds)

    def later(self, seconds: float) -> Deadline:
        """The same limits, its instant ``seconds`` later (a backstop behind an engine's own stop; none stays none)."""
        return self._with_at(None if self.at is None else self.at + seconds)

    def with_stop(self, stop: Callable[[], bool]) -> Deadline:
        """The same limits, also stopping when ``stop()`` says so (reason ``"stop requested"``)."""
        return self.tighter(Deadline(self.at, memory_mb=self.memory_mb, stop=stop, interruptible=self.interruptible))

    def tighter(self, other: Deadline) -> Deadline:
        """The deadline that stops at the first limit of either."""
        if self is NEVER or other is self:
            return other
        at = other.at if self.at is None else (self.at if other.at is None else min(self.at, other.at))
        stops = list(dict.fromkeys(f for f in (self.stop, other.stop) if f is not None))
        stop = stops[0] if len(stops) == 1 else ((lambda: any(f() for f in stops)) if stops else None)
        return Deadline(
            at,
            memory_mb=min(self.memory_mb, other.memory_mb),
            stop=stop,
            interruptible=self.interruptible or other.interruptible,
        )

    def _with_at(self, at: float | None, interruptible: bool | None = None) -> Deadline:
        out = Deadline(
            at,
            memory_mb=self.memory_mb,
            stop=self.stop,
            interruptible=self.interruptible if interruptible is None else interruptible,
        )
        out._next_memory = self._next_memory
        return out

    def stop_requested(self) -> bool:
        """Whether its stop request says stop (and only that: not its time, memory or Ctrl-C)."""
        return self.stop is not None and self.stop()

    def reason(self) -> str | None:
        """Why the solve must stop now (``"interrupted"``, ``"time limit"``, ``"stop requested"``, ``"memory limit"``), or None."""
        if self.interruptible and interrupt.requested() and threading.current_thread() is not _MAIN:
            return "interrupted"
        t = now()
        if self.at is not None and t >= self.at:
            return "time limit"
        if self.stop is not None and self.stop():
            return "stop requested"
        if t >= self._next_memory and not math.isinf(self.memory_mb):
            self._next_memory = t + MEMORY_EVERY_S
            mb = rss_mb()
            if mb > self.peak_mb:
                self.peak_mb = mb
            if mb > self.memory_mb:
                return "memory limit"
        return None

    def check(self) -> None:
        """Raise :class:`~mocct_smt.errors.DeadlineReached` (with the reason) if the solve must stop."""
        why = self.reason()
        if why is not None:
            raise DeadlineReached(why)


#: The deadline that never stops (outside every solve).
NEVER = Deadline(interruptible=False)

_current: contextvars.ContextVar[Deadline] = contextvars.ContextVar("mocct_smt_deadline", default=NEVER)


#: What a long loop catches to stop with its best so far (:func:`stop_reason` names why).
STOPS = (DeadlineReached, KeyboardInterrupt, MemoryError)


def stop_reason(exc: BaseException) -> str:
    """The stop reason an engine reports for one of :data:`STOPS`.

    A deadline says its own reason; Ctrl-C in the main thread is
    ``"interrupted"``; a :class:`MemoryError` (an allocation refused before
    the memory limit's next reading) is ``"memory limit"``.
    """
    if isinstance(exc, DeadlineReached):
        return exc.reason
    if isinstance(exc, KeyboardInterrupt):
        return "interrupted"
    if isinstance(exc, MemoryError):
        return "memory limit"
    raise TypeError(f"not a stop: {exc!r}")


def current() -> Deadline:
    """The active deadline (:data:`NEVER` outside every solve)."""
    return _current.get()


def check() -> None:
    """``current().check()``: raise :class:`~mocct_smt.errors.DeadlineReached` if the active solve must stop."""
    _current.get().check()


@contextlib.contextmanager
def active(deadline: Deadline) -> Iterator[Deadline]:
    """Make ``deadline`` (tightened by the one already active) the active deadline in the block.

    Yields
    ------
    Deadline
        The deadline in force: never looser than the enclosing one.
    """
    effective = _current.get().tighter(deadline)
    token = _current.set(effective)
    try:
        yield effective
    finally:
        _current.reset(token)


@contextlib.contextmanager
def exempt() -> Iterator[None]:
    """Run the block with no active deadline.

    Only for a short, polynomial computation whose result an engine needs to
    answer honestly at its limit (the direct plan: the plan that is always
    there); everything else stays under the solve's deadline.
    """
    token = _current.set(NEVER)
    try:
        yield
    finally:
        _current.reset(token)


@contextlib.contextmanager
def preempting(deadline: Deadline) -> Iterator[None]:
    """Raise :class:`~mocct_smt.errors.DeadlineReached` (``"time limit"``) at ``deadline``'s instant, whatever runs.

    A timer (``SIGALRM``) interrupts the main thread at the next bytecode, so
    that pure-Python code that never asks the deadline (a parser) stops too;
    a C call in progress finishes first. For a computation whose partial
    result is thrown away (loading an instance), never for an engine, which
    stops itself with its best plan. Outside the main thread, without
    ``setitimer`` or without a time limit it changes nothing.
    """
    if deadline.at is None or threading.current_thread() is not _MAIN or not hasattr(signal, "setitimer"):
        yield
        return

    def fire(signum: int, frame: object) -> None:
        raise DeadlineReached("time limit")

    previous = signal.signal(signal.SIGALRM, fire)
    try:
        # armed inside the try: a deadline already past fires at once (0 would disarm the timer)
        signal.setitimer(signal.ITIMER_REAL, max(1e-6, deadline.at - now()))
        yield
    finally:
        try:
            signal.setitimer(signal.ITIMER_REAL, 0)
        finally:  # the handler is put back even when the timer fires on the way out (it fires once)
            signal.signal(signal.SIGALRM, previous)
