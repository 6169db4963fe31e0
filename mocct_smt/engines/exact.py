"""The ``exact`` engine: the paper's uninformed "Exact" search.

Uniform-cost search (best-first with h = 0) over ``(state, steps used)`` on the
full step model of :mod:`mocct_smt.steps`: every unit, every skim set, every
destination. Optimal within the horizon; exponential, and meant as the
reference the other engines are checked against. Interchangeable robots are
collapsed by the shared core's canonical key (:func:`.search.canonical_key`).
Steps are built robot by robot (operator decomposition, :func:`.search.decomposed`)
unless ``decompose=False``, which enumerates every joint step of a state at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from ..model import Instance
from ..plan import SolveResult
from .base import EngineOptions
from .decompose import decomposed
from .options import Options
from .search import best_first, canonical_key, full_successors

__all__ = ["ExactOptions", "run"]


@dataclass(frozen=True)
class ExactOptions(Options):
    """The options of ``exact``.

    Attributes
    ----------
    decompose
        Build steps robot by robot (operator decomposition); ``False``: the
        joint product of the units' options.
    """

    engine: ClassVar[str] = "exact"
    decompose: bool = True


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Solve ``inst`` optimally by uniform-cost search.

    Parameters
    ----------
    inst
        The instance (its horizon bounds the steps).
    opts
        The deadline, node limit and progress callback, and the
        :class:`ExactOptions`.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, or at a limit ``feasible``/``unknown``.
    """
    options = opts.of(ExactOptions)
    return best_first(
        inst,
        decomposed(inst) if options.decompose else full_successors(inst),
        lambda s: 0.0,
        engine="exact",
        proves_optimality=True,
        limits=opts,
        key=canonical_key(inst),
    )
