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
* an interrupt an engine has handled (:func:`acknowledge`) does not end the
  process by SIGINT at exit, even where it passed through a string ``exec``
  (CPython records it there as the script's own: :func:`_forget_caught_interrupt`);
* with ``hard_exit`` (the command line), a second Ctrl-C ends the process at
  once, killed by SIGINT as if no handler were installed;
* with ``terminate`` (the command line), SIGTERM and SIGHUP (what ``timeout``,
  job schedulers and a closed terminal send) act like Ctrl-C: a
  :class:`KeyboardInterrupt` in the main thread and :func:`requested`. A
  SIGHUP that was ignored when the guard was installed (``nohup``) stays
  ignored. The signal is forwarded to the child processes registered with
  :func:`forward_to` as SIGINT (a terminal's Ctrl-C reaches them through the
  process group, ``kill -TERM PID`` only this process), and :func:`received`
  names it.

The first signal therefore behaves like the time limit (the engine returns
its best plan so far, ``stats["stopped"] == "interrupted"``) and the second
one stops everything (the registered children first, with SIGKILL). A child
started by an engine calls :func:`exit_with_parent` so that it never outlives
a parent killed by SIGKILL.
"""

from __future__ import annotations

import _thread
import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator
from types import FrameType
from typing import Any

__all__ = [
    "acknowledge", "exit_with_parent", "forward_to", "received", "requested", "sigint_blocked", "sigint_guard",
    "unblock_sigint",
]

# how long after a swallowed interrupt it is raised again (seconds)
REDELIVERY_DELAY = 0.01
#: Seconds between two looks of :func:`exit_with_parent` at the parent's pid.
PARENT_POLL_S = 0.5
#: The signals that ``terminate`` makes act like Ctrl-C.
TERMINATING = tuple(getattr(signal, n) for n in ("SIGTERM", "SIGHUP") if hasattr(signal, n))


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
        self.previous_handlers: dict[int, Any] = {}  # SIGTERM, SIGHUP: put back on exit
        self.signal: str | None = None  # the name of the first signal received
        self.children: set[int] = set()  # pids that get the terminating signals as SIGINT


def _fresh_state() -> None:
    """The state of a newly installed guard."""
    _st.count = 0
    _st.signal = None


_st = _State()


def requested() -> bool:
    """Whether Ctrl-C was pressed since the guard was installed (or last acknowledged)."""
    return _st.event.is_set()


def received() -> str | None:
    """The name of the first signal the guard received (``"SIGINT"``, ``"SIGTERM"``, ``"SIGHUP"``), or ``None``.

    Unlike :func:`requested`, not cleared by :func:`acknowledge`: it says why
    a solve stopped (``stats["signal"]``) after the engine has returned.
    """
    return _st.signal


def forward_to(pid: int | None, add: bool = True) -> None:
    """Register (``add``) or unregister a child process: SIGTERM and SIGHUP reach it as SIGINT.

    An engine's child processes are killed by their parent once it has their
    answers; this only lets them answer (their best plan) first. ``None``
    (a process that has not started) is ignored.
    """
    if pid is None:
        return
    if add:
        _st.children.add(pid)
    else:
        _st.children.discard(pid)


def exit_with_parent(poll: float = PARENT_POLL_S, parent: int | None = None) -> threading.Thread:
    """In a child process: a daemon thread that ends the process at once when its parent has died.

    A parent killed by SIGKILL runs no cleanup; its children would run on
    under PID 1, holding a core and memory. The thread notices that the
    parent pid changed within ``poll`` seconds.

    Parameters
    ----------
    poll
        Seconds between two looks.
    parent
        The parent's pid; default: the process that started this one with
        :mod:`multiprocessing`, else the current parent. (A parent that died
        before this call is noticed only if named here or by multiprocessing.)
    """
    if parent is None:
        import multiprocessing

        started_by = multiprocessing.parent_process()
        parent = started_by.pid if started_by is not None and started_by.pid is not None else os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(poll)
        os._exit(1)

    thread = threading.Thread(target=watch, name="exit-with-parent", daemon=True)
    thread.start()
    return thread


@contextlib.contextmanager
def sigint_blocked() -> Iterator[None]:
    """SIGINT blocked in this thread for the block: a child process started here inherits it blocked.

    A Ctrl-C (or a forwarded SIGTERM) that reaches a child while it imports
    its modules would end it with a traceback; blocked, it waits until the
    child calls :func:`unblock_sigint`, where it is handled. (This thread's
    process still gets it: another thread receives it.)
    """
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def unblock_sigint() -> None:
    """In a child started under :func:`sigint_blocked`: deliver SIGINT from here on (a pending one at once)."""
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def _signal_children(sig: int) -> None:
    for pid in list(_st.children):
        with contextlib.suppress(OSError):
            os.kill(pid, sig)


def acknowledge() -> None:
    """Mark the pending interrupt as handled: it is not raised again, and :func:`requested` is false.

    Called by :func:`mocct_smt.api.solve` once an engine has returned, and by
    an engine that acts on :func:`requested` instead of the exception.
    """
    handled = _st.pending or _st.event.is_set()
    _st.pending = False
    _st.redelivery = False
    _st.event.clear()
    if handled:
        _forget_caught_interrupt()


def _forget_caught_interrupt() -> None:
    """Clear CPython's record of a :class:`KeyboardInterrupt` that left a string ``exec()``, once it is handled.

    ``exec`` of a string (a module imported lazily that runs ``exec("from
    numpy import *")``, every ``namedtuple`` and ``dataclass`` being made) runs
    through the code path of a top-level script, which records an interrupt
    leaving it as the script's own unhandled one. An engine that then catches
    it and returns its best plan does not clear that record, and the
    interpreter, at exit, ends the process by SIGINT whatever it returns (a
    child killed by SIGINT, not the command line's exit code). That same code
    path clears the record when it starts, so a string ``exec`` of nothing
    clears it. A real unhandled interrupt of the script is recorded only when
    the script ends, after this.
    """
    exec("pass")  # noqa: S102 - a constant string: only the interpreter's bookkeeping runs


def _release_semaphores() -> None:
    """Unlink the named semaphores of this process's multiprocessing queues and locks, as their finalizers would.

    A process ended by a signal runs no finalizer: multiprocessing's resource
    tracker then unlinks them itself, warning "There appear to be N leaked
    semaphore objects" on stderr. Each semaphore is registered with a
    ``multiprocessing.util.Finalize`` whose callback is ``SemLock._cleanup``
    (CPython 3.11; ``tests/test_interrupt.py`` fails if that changes); only
    those run here, nothing that could wait.
    """
    from multiprocessing import synchronize, util

    registry = getattr(util, "_finalizer_registry", {})
    cleanup = getattr(synchronize.SemLock, "_cleanup", None)
    for finalizer in list(registry.values()):
        if cleanup is not None and getattr(finalizer, "_callback", None) is cleanup:
            with contextlib.suppress(Exception):
                finalizer()


def _stop_now(signum: int = signal.SIGINT) -> None:
    """End the process as the signal's default action does (the shell sees 'killed by SIGINT'), its children first."""
    with contextlib.suppress(OSError, ValueError):
        print("mocct-smt: interrupted again, stopping at once", file=sys.stderr, flush=True)
    _signal_children(signal.SIGKILL)
    # not "leaked semaphore objects" from the resource tracker once this process is gone
    with contextlib.suppress(Exception):
        _release_semaphores()
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)
    os._exit(128 + signum)  # pragma: no cover - only if the signal did not end the process


def _handler(signum: int, frame: FrameType | None) -> None:
    if _st.signal is None:
        _st.signal = signal.Signals(signum).name
    if signum != signal.SIGINT:
        # kill -TERM reaches this process only: the children answer as to Ctrl-C
        _signal_children(signal.SIGINT)
    if signum == signal.SIGINT and _st.redelivery:
        # raised again by _redeliver(): not a new Ctrl-C
        _st.redelivery = False
        if not _st.pending:
            return  # handled in the meantime
        raise KeyboardInterrupt
    _st.count += 1
    _st.pending = True
    _st.event.set()
    if _st.count > 1 and _st.hard_exit:
        _stop_now(signum)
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
def sigint_guard(*, hard_exit: bool = False, terminate: bool = False) -> Iterator[None]:
    """Install the Ctrl-C handling described in the module docstring for the ``with`` block.

    Nested guards share the outermost one. Outside the main thread (where
    signal handlers cannot be installed), or when the program has its own
    SIGINT handler, the guard changes nothing.

    Parameters
    ----------
    hard_exit
        A second Ctrl-C ends the process at once (the command line).
    terminate
        SIGTERM and SIGHUP act like Ctrl-C (the command line); each only if
        it has its default action (an ignored or handled one is left alone).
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
    _fresh_state()
    _st.hard_exit = hard_exit
    acknowledge()
    _st.previous_hook = sys.unraisablehook if sys.unraisablehook is not _unraisable else sys.__unraisablehook__
    _st.previous_handlers = {}
    if terminate:
        for sig in TERMINATING:
            if signal.getsignal(sig) in (signal.SIG_DFL, _handler):
                _st.previous_handlers[sig] = signal.SIG_DFL
                signal.signal(sig, _handler)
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
            for sig in list(_st.previous_handlers):
                signal.signal(sig, _st.previous_handlers.pop(sig))
            sys.unraisablehook = _st.previous_hook
            _st.depth = 0
            acknowledge()
            break
        except KeyboardInterrupt:
            late = True
    if late and sys.exc_info()[0] is None:
        raise KeyboardInterrupt
