"""Progress of a long solve on stderr (``mocct-smt solve --progress``), drawn with rich.

On a terminal one live status line shows the engine, the incumbent cost, the
lower bound, the gap and the horizon or f-bound, redrawn as they change
(:class:`rich.live.Live`, transient: it disappears when the solve ends).
Elsewhere (a file, a pipe) each change is one line, at most a few a second.
Nothing goes to stdout, so ``--json`` output stays one clean document.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import IO, Any

from .engines.base import ProgressEvent

__all__ = ["ProgressDisplay", "describe"]


def describe(ev: ProgressEvent, elapsed: float) -> str:
    """One line of text for ``ev``."""

    def num(v: float | None) -> str:
        return "—" if v is None else f"{v:.3f}"

    gap = ev.gap
    parts = [
        f"{elapsed:6.1f}s",
        ev.engine,
        f"incumbent {num(ev.incumbent)}",
        f"lower bound {num(ev.lower_bound)}",
        f"gap {'—' if gap is None else f'{100 * gap:.1f}%'}",
    ]
    if ev.bound_value is not None:
        parts.append(f"horizon {int(ev.bound_value)}" if ev.bound_kind == "horizon" else f"f {ev.bound_value:.3f}")
    if ev.expanded is not None:
        parts.append(f"{'conflicts' if ev.engine == 'smt' else 'expanded'} {ev.expanded}")
    return "  ".join(parts)


class ProgressDisplay:
    """A context manager whose :meth:`update` shows :class:`ProgressEvent` s on stderr.

    Parameters
    ----------
    stream
        Where to draw (default ``sys.stderr``).
    live
        Redraw one line in place (default: when ``stream`` is a terminal).
    min_interval
        In line mode, the least seconds between two lines, unless the
        incumbent improved.
    """

    def __init__(self, stream: IO[str] | None = None, *, live: bool | None = None, min_interval: float = 0.5) -> None:
        from rich.console import Console

        self.stream = stream if stream is not None else sys.stderr
        self.console = Console(file=self.stream, highlight=False, soft_wrap=True)
        self.live_mode = self.console.is_terminal if live is None else live
        self.min_interval = min_interval
        self.start = time.perf_counter()
        self._live: Any = None
        self._last_incumbent: float | None = None
        self._last_time = -1e9
        # the best numbers seen across engines (auto races several)
        self.incumbent: float | None = None
        self.lower: float | None = None

    def __enter__(self) -> ProgressDisplay:
        if self.live_mode:
            from rich.live import Live
            from rich.text import Text

            self._live = Live(Text("starting…"), console=self.console, transient=True, refresh_per_second=8)
            self._live.__enter__()
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self._live is not None:
            self._live.__exit__(exc_type, exc, tb)
            self._live = None

    def update(self, ev: ProgressEvent) -> None:
        """Show ``ev`` (with the best incumbent and lower bound of any engine so far)."""
        if ev.incumbent is not None and (self.incumbent is None or ev.incumbent < self.incumbent):
            self.incumbent = ev.incumbent
        if ev.lower_bound is not None and (self.lower is None or ev.lower_bound > self.lower):
            self.lower = ev.lower_bound
        shown = ProgressEvent(ev.engine, self.incumbent, self.lower, ev.bound_kind, ev.bound_value, ev.expanded)
        now = time.perf_counter()
        text = describe(shown, now - self.start)
        if self._live is not None:
            from rich.text import Text

            self._live.update(Text(text))
            return
        # a line per better plan, else at most one per min_interval
        if self.incumbent == self._last_incumbent and now - self._last_time < self.min_interval:
            return
        self._last_incumbent, self._last_time = self.incumbent, now
        self.console.print(text)
