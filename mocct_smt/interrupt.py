"""Ctrl-C that cannot be lost.

Python turns SIGINT into a :class:`KeyboardInterrupt` raised at whatever
bytecode the main thread runs next. When that is a finalizer (a ``__del__``
run by garbage collection, a weakref or ``gc`` callback), Python cannot
propagate the exception: it prints "Exception ignored in ..." and carries on,
and the interrupt is lost. An ``smt`` solve without a time limit then runs on
for as long as z3 likes (a test run once hung 48 minutes after pyparsing's
``Forward.__del__`` swallowed its SIGINT). Whether this happens depends only
on when garbage collection runs.

:func:`sigint_guard` closes that hole without depending on the collector:

* every SIGINT sets a flag (:func:`requested`) that engines running foreign
  code poll (the ``smt`` engine interrupts z3's context when it sees it), so
  an interrupt is recorded even if its exception is lost;
* a :class:`KeyboardInterrupt` swallowed by a finalizer reaches
  :data:`sys.unraisablehook`, which has it raised again, from a helper
  thread via :func:`_thread.interrupt_main`, once the finalizer has returned;
  this repeats until an engine (or the command line) gets it;
* with ``hard_exit`` (the command line), a second Ctrl-C ends the process at
  once, killed by SIGINT as if no handler were installed.

The first Ctrl-C therefore behaves like the time limit (the engine returns
its best plan so far, ``stats["stopped"] == "interrupted"``) and the second
one stops everything.
"""

from __future__ import annotations

import _thread
import contextlib
import os
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any

__all__ = ["acknowledge", "requested", "sigint_guard"]

# how long after a swallowed interrupt it is raised again (seconds)
REDELIVERY_DELAY = 0.01


class _State:
    """The guard's state: one per process, touched by the main thread and one helper at a time."""

    def __init__(self) -> None:
        self.depth = 0
        self.hard_exit = False
        self.count = 0
        self.pending = False
        self.redelivery = False
        self.event = threading.Event()
        self.previous_hook: Any = None


_st = _State()


def requested() -> bool:
    """Whether Ctrl-C was pressed since the guard was installed (or last acknowledged)."""
    return _st.event.is_set()


def acknowledge() -> None:
    """Mark the pending interrupt as handled: it is not raised again, and :func:`requested` is false.

    Called by :func:`mocct_smt.api.solve` once an engine has returned, and by
    an engine that acts on :func:`requested` instead of the exception.
    """
    _st.pending = False
    _st.redelivery = False
    _st.event.clear()


def _stop_now() -> None:
    """End the process as SIGINT's default action does (the shell sees 'killed by SIGINT')."""
    print("mocct-smt: interrupted again, stopping at once", file=sys.stderr, flush=True)
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    os.kill(os.getpid(), signal.SIGINT)
    os._exit(130)  # pragma: no cover - only if SIGINT did not end the process


def _handler(signum: int, frame: FrameType | None) -> None:
    if _st.redelivery:
        # raised again by _redeliver(): not a new Ctrl-C
        _st.redelivery = False
        if not _st.pending:
            return  # handled in the meantime
        raise KeyboardInterrupt
    _st.count += 1
    _st.pending = True
    _st.event.set()
    if _st.count > 1 and _st.hard_exit:
        _stop_now()
    raise KeyboardInterrupt


def _redeliver() -> None:
    if _st.pending and _st.depth > 0:
        _st.redelivery = True
        _thread.interrupt_main(signal.SIGINT)


def _unraisable(unraisable: Any) -> None:
    exc_type = getattr(unraisable, "exc_type", None)
    if _st.depth > 0 and isinstance(exc_type, type) and issubclass(exc_type, KeyboardInterrupt):
        # a finalizer swallowed the interrupt: raise it again once it has returned
        timer = threading.Timer(REDELIVERY_DELAY, _redeliver)
        timer.daemon = True
        timer.start()
        return
    hook = _st.previous_hook or sys.__unraisablehook__
    hook(unraisable)


@contextlib.contextmanager
def sigint_guard(*, hard_exit: bool = False) -> Iterator[None]:
    """Install the Ctrl-C handling described in the module docstring for the ``with`` block.

    Nested guards share the outermost one. Outside the main thread (where
    signal handlers cannot be installed), or when the program has its own
    SIGINT handler, the guard changes nothing.

    Parameters
    ----------
    hard_exit
        A second Ctrl-C ends the process at once (the command line).
    """
    if _st.depth > 0:
        _st.depth += 1
        try:
            yield
        finally:
            _st.depth -= 1
        return
    current = signal.getsignal(signal.SIGINT)
    if threading.current_thread() is not threading.main_thread() or current not in (
        signal.default_int_handler,
        _handler,  # left behind by a guard that could not finish its exit: taken over
    ):
        yield
        return
    _st.count = 0
    _st.hard_exit = hard_exit
    acknowledge()
    _st.previous_hook = sys.unraisablehook if sys.unraisablehook is not _unraisable else sys.__unraisablehook__
    signal.signal(signal.SIGINT, _handler)
    sys.unraisablehook = _unraisable
    _st.depth = 1
    try:
        yield
    finally:
        _uninstall()


def _uninstall() -> None:
    """Put Python's own handling back, even if a Ctrl-C arrives meanwhile (it is raised afterwards)."""
    late = False
    while True:
        try:
            # the handler first: from here on a Ctrl-C is Python's plain KeyboardInterrupt
            signal.signal(signal.SIGINT, signal.default_int_handler)
            sys.unraisablehook = _st.previous_hook
            _st.depth = 0
            acknowledge()
            break
        except KeyboardInterrupt:
            late = True
    if late and sys.exc_info()[0] is None:
        raise KeyboardInterrupt
