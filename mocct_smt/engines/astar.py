"""The ``astar`` engine: A* over the full step model, with an admissible, consistent heuristic.

The search space and the successors are those of ``exact`` (every unit, skim
set and destination of :func:`mocct_smt.steps.successors`), on the shared core
(:func:`.search.best_first`, canonical keys collapsing interchangeable
robots). Only the order of expansion differs: ``f = g + h`` with the
heuristic of :mod:`mocct_smt.bounds.heuristic` (every term argued there and
in the modules it combines), so the first goal popped is optimal within the
horizon. Nodes that cannot finish within the horizon are dropped by
:func:`mocct_smt.bounds.steps_needed.steps_lower_bound`, and the
intermediate nodes of a plan's last step are bounded by
:func:`mocct_smt.bounds.count.last_step_bound`. All three are obtained
through :func:`mocct_smt.bounds.obtain`, which checks their premises.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import ClassVar

from ..bounds import obtain
from ..core import Core
from ..deadline import active
from ..errors import DeadlineReached
from ..model import Instance
from ..plan import SolveResult
from .base import EngineOptions
from .decompose import decomposed
from .options import Options
from .search import best_first, canonical_key, full_successors, stopped_early

__all__ = ["AstarOptions", "run"]


@dataclass(frozen=True)
class AstarOptions(Options):
    """The options of ``astar``.

    Attributes
    ----------
    decompose
        Build steps robot by robot (operator decomposition); ``False``: the
        joint product of the units' options.
    upper_bound
        Search only for plans cheaper than this (``auto`` passes its first
        plan's cost); ending without one proves that cost optimal.
    core
        ``compiled`` (the default: the compiled search core where it is
        built) or ``python`` (the pure-Python reference).
    """

    engine: ClassVar[str] = "astar"
    decompose: bool = True
    upper_bound: float | None = None
    core: Core = Core.COMPILED


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Solve ``inst`` optimally by A* with the heuristic of :mod:`mocct_smt.bounds.heuristic`.

    Parameters
    ----------
    inst
        The instance (its horizon bounds the steps).
    opts
        The deadline, node limit and progress callback, and the
        :class:`AstarOptions`.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, or at a limit ``feasible``/``unknown``
        (with the smallest open ``f`` as lower bound).
    """
    options = opts.of(AstarOptions)
    start = time.perf_counter()
    # building the heuristic (a metric closure, count matrices) is under the deadline too
    with active(opts.deadline):
        try:
            core = options.core
            last = obtain(inst, "last_step", core=core) if options.decompose else None
            succ = decomposed(inst, last_step=last, core=core) if options.decompose else full_successors(inst)
            h = obtain(inst, "astar", core=core)
            need = obtain(inst, "steps")
        except DeadlineReached as exc:
            return stopped_early(inst, "astar", exc.reason, start)
        except KeyboardInterrupt:
            return stopped_early(inst, "astar", "interrupted", start)
        return best_first(
            inst, succ, h, engine="astar", proves_optimality=True, limits=opts,
            key=canonical_key(inst), steps_needed=need, upper_bound=options.upper_bound,
        )
