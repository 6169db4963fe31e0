"""A fake clock for the deadlines (:data:`mocct_smt.deadline.clock`), so that no limit test depends on real time.

The ``clock`` fixture (in ``tests/conftest.py``) installs one: it stands
still, so no limit ever passes by itself, until the test calls
:meth:`JumpClock.jump`, which moves it far past every limit at the moment
the test chooses.
"""

from __future__ import annotations


class JumpClock:
    """A clock that stands still (at 1000) until :meth:`jump` moves it far past every limit."""

    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t

    def jump(self) -> None:
        """Move the clock a million seconds on: every deadline set before is past."""
        self.t += 1e6
