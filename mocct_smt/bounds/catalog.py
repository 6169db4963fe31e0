"""The one way to obtain a bound: each bound with its premises, checked before it is built.

An engine never calls a bound's formula: it calls :func:`obtain` with the
bound's name (or :func:`applies`, to ask first), and gets ``None`` where a
premise of the bound's argument fails on the instance. Every bound module
states its premises beside its argument as a ``PREMISES`` mapping (term
name to :class:`~.premises.Premise` tuple), which this module reads on every
call, so the statement and the check cannot drift apart: a term whose
premises are left out of ``PREMISES`` is refused (:class:`KeyError`), and the
fuzz (``tests/bounds/test_premise_fuzz.py``) fails when any one premise is
removed from a mapping.

The terms that :func:`~.heuristic.astar_heuristic` combines are entries too
(``h_req``, ``h_pair``, ``walk``, ``count``, ``delivery``), and the
heuristic gates each of them through :func:`applies`, so the fuzz can price
each term alone.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..model import Instance
from .premises import Premise, failing

__all__ = ["CATALOG", "BoundEntry", "applies", "failing_premises", "obtain", "premises_of"]


@dataclass(frozen=True)
class BoundEntry:
    """A bound: where its formula and its premises are written.

    Attributes
    ----------
    name
        The bound's name (the key of :data:`CATALOG`).
    module
        The module (under ``mocct_smt.bounds``) whose docstring argues it
        and whose ``PREMISES`` names its premises.
    builder
        The formula's builder in that module, called as ``builder(inst, **kwargs)``;
        ``None`` for a term that only :func:`applies` gates (inside :mod:`.heuristic`).
    kind
        What the built object is: ``"state"`` (``f(state) -> float``),
        ``"steps"`` (``f(state) -> int``, steps still needed), ``"last-step"``
        (``f(state, undecided, blocked) -> float``), ``"root"`` (a
        :class:`~.heuristic.RootBound`), ``"routing"`` (a
        :class:`~.routing.RoutingBound`) or ``"prices"`` (a
        :class:`~.prices.StepPrices`).
    """

    name: str
    module: str
    builder: str | None
    kind: str


def _entry(name: str, module: str, builder: str | None, kind: str) -> tuple[str, BoundEntry]:
    return name, BoundEntry(name, module, builder, kind)


#: Every bound of the package, by name.
CATALOG: dict[str, BoundEntry] = dict(
    [
        _entry("astar", "heuristic", "astar_heuristic", "state"),
        _entry("h_req", "heuristic", "requirement_term", "state"),
        _entry("h_pair", "heuristic", "pair_term", "state"),
        _entry("h_step", "heuristic", "step_term", "state"),
        _entry("root", "heuristic", "root_bound", "root"),
        _entry("walk", "walk", "walk_bound", "state"),
        _entry("count", "count", "count_term", "state"),
        _entry("last_step", "count", "last_step_bound", "last-step"),
        _entry("delivery", "delivery", "delivery_bound", "state"),
        _entry("crossing", "crossing", "crossing_bound", "state"),
        _entry("steps", "steps_needed", "steps_lower_bound", "steps"),
        _entry("steps_separation", "steps_needed", None, "steps"),
        _entry("prices", "prices", "StepPrices", "prices"),
        _entry("lookahead", "prices", "lookahead_bound", "lookahead"),
        _entry("routing", "routing", "routing_lower_bound", "routing"),
    ]
)


def _module(entry: BoundEntry) -> Any:
    return importlib.import_module(f"{__package__}.{entry.module}")


def premises_of(name: str) -> tuple[Premise, ...]:
    """The premises the bound ``name`` states beside its argument (its module's ``PREMISES[name]``).

    Raises
    ------
    KeyError
        ``name`` is no bound, or its module states no premises for it.
    """
    stated: dict[str, tuple[Premise, ...]] = _module(CATALOG[name]).PREMISES
    return stated[name]


def failing_premises(inst: Instance, name: str) -> list[Premise]:
    """The premises of bound ``name`` that ``inst`` does not have (empty: the bound applies)."""
    return failing(inst, premises_of(name))


def applies(inst: Instance, name: str) -> bool:
    """Whether every premise of bound ``name`` holds on ``inst``."""
    return not failing_premises(inst, name)


def obtain(inst: Instance, name: str, **kwargs: Any) -> Any:
    """The bound ``name`` of ``inst``, built only where its premises hold.

    Parameters
    ----------
    inst
        The instance.
    name
        A key of :data:`CATALOG`.
    **kwargs
        Passed to the bound's builder (a deadline, a heuristic to look ahead with, ...).

    Returns
    -------
    object or None
        What the builder returns (see :attr:`BoundEntry.kind`); ``None`` when
        a premise fails, or when the builder itself finds that the bound
        does not apply (budgets, no constrained object).
    """
    entry = CATALOG[name]
    if entry.builder is None:
        raise ValueError(f"bound {name!r} is a term of another bound; ask applies()")
    if not applies(inst, name):
        return None
    build: Callable[..., Any] = getattr(_module(entry), entry.builder)
    return build(inst, **kwargs)
