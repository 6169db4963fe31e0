"""Typed statistics of a solve, by engine family, with the JSON names of SPEC Section 5.

A result's ``stats`` is a mapping of field names to JSON values (SPEC
Section 5): plan files written by one version are read by the next, and a
reader looks fields up by name. Engines build their statistics as one of the
dataclasses here, so that every field an engine reports is declared once,
with its type and meaning, and a misspelt name is a type error (attribute
writes, checked by mypy) or a :class:`KeyError` (item writes) instead of a
silent new field.

Every class is also a :class:`~collections.abc.MutableMapping` of the fields
that are set: a field whose value is ``None`` is not reported (it is absent
from the mapping and from the JSON). ``dict(stats)``, ``stats.get("x")`` and
``stats == {...}`` behave as they do on the plain dictionaries of plans read
from files.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping, MutableMapping
from dataclasses import dataclass
from typing import Any, TypeVar

__all__ = ["Stats", "StatsT", "with_stats"]

StatsT = TypeVar("StatsT", bound="Stats")


@dataclass(eq=False)
class Stats(MutableMapping[str, Any]):
    """The fields every engine may report (the base of each family).

    Attributes
    ----------
    time_s
        Seconds the engine ran.
    stopped
        Why it ended before a proof: ``"time limit"``, ``"memory limit"``,
        ``"interrupted"``, ``"gap"``, ...
    signal
        The signal that interrupted it (``"SIGTERM"``, ...), when not Ctrl-C.
    proof
        How ``infeasible`` or ``optimal`` was proven, where the engine says
        (``"no goal state"``, ...).
    proved_by
        ``auto``: the engine or bound that proved the result.
    lower_bound_kind
        What the lower bound is (``"heuristic"``, ``"routing bound"``, ...).
    from_initial
        The result is the user's ``--initial`` plan (nothing cheaper found).
    fallback
        The plan is the direct plan because the search found none (``"direct"``).
    warning
        Something the user should know about the result.
    note
        A remark on how the result was reached.
    """

    time_s: float | None = None
    stopped: str | None = None
    signal: str | None = None
    proof: str | None = None
    proved_by: str | None = None
    lower_bound_kind: str | None = None
    from_initial: bool | None = None
    fallback: str | None = None
    warning: str | None = None
    note: str | None = None

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Every field this family can report, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def updated(self: StatsT, **values: Any) -> StatsT:
        """A copy with ``values`` set (the result's stats are shared; copy before changing)."""
        copy = dataclasses.replace(self)
        for key, value in values.items():
            copy[key] = value
        return copy

    def __getitem__(self, key: str) -> Any:
        if key not in self.field_names():
            raise KeyError(key)
        value = getattr(self, key)
        if value is None:
            raise KeyError(key)
        return value

    def __setitem__(self, key: str, value: Any) -> None:
        if key not in self.field_names():
            raise KeyError(f"{type(self).__name__} has no statistic {key!r}")
        setattr(self, key, value)

    def __delitem__(self, key: str) -> None:
        if key not in self:
            raise KeyError(key)
        setattr(self, key, None)

    def __iter__(self) -> Iterator[str]:
        return (k for k in self.field_names() if getattr(self, k) is not None)

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({dict(self)!r})"


def with_stats(stats: Mapping[str, Any], **values: Any) -> Mapping[str, Any]:
    """``stats`` with ``values`` set: a typed copy of a :class:`Stats`, a new dict of any other mapping."""
    if isinstance(stats, Stats):
        return stats.updated(**values)
    return {**stats, **values}
