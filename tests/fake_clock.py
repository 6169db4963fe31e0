"""A fake clock for the deadlines (:data:`mocct_smt.deadline.clock`), so that no limit test depends on real time.

The ``clock`` fixture (in ``tests/conftest.py``) installs one: it stands
still, so no limit ever passes by itself, until the test calls
:meth:`JumpClock.jump`, which moves it far past every limit at the moment
the test chooses.

:func:`sped_up` is the other fake: real time run faster (``make
test-slow-clock``, in the test process and in the children of
``tests/isolated.py``).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable

#: ``MOCCT_CLOCK_SPEED=K`` runs the deadlines' clock K times faster than real
#: time in every test (and every child of ``tests/isolated.py``), as on a
#: machine K times slower. A test that passes only when its solve finishes
#: within some wall-time limit fails then: the audit of "no test may depend on
#: the clock" (``make test-slow-clock``).
CLOCK_SPEED = float(os.environ.get("MOCCT_CLOCK_SPEED", "1"))


def sped_up(speed: float) -> Callable[[], float]:
    """A clock that starts now and runs ``speed`` times faster than real time."""
    start = time.perf_counter()
    return lambda: start + (time.perf_counter() - start) * speed


def speed_up_deadlines() -> None:
    """In a child process: the deadlines' clock at :data:`CLOCK_SPEED` (nothing when it is 1)."""
    if CLOCK_SPEED != 1:
        from mocct_smt import deadline

        deadline.clock = sped_up(CLOCK_SPEED)


class JumpClock:
    """A clock that stands still (at 1000) until :meth:`jump` moves it far past every limit."""

    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t

    def jump(self) -> None:
        """Move the clock a million seconds on: every deadline set before is past."""
        self.t += 1e6
