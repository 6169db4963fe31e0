"""The compiled search core, and whether this installation has it.

The hot loops of the search are compiled with Cython where the machine had a
C compiler when the package was installed (setup.py; the extension is
optional). :data:`COMPILED` says whether it was; :func:`status` says it in
one line (``mocct-smt --version``, and ``solve --verbose`` through the
engines' stats). The pure-Python code stays the reference: every compiled
part has a Python twin, selected by the engines' ``core`` option
(tests/core/test_compiled.py requires equal results from both).

Compiled so far: the robot-by-robot step construction of operator
decomposition (:class:`~mocct_smt.engines.decompose.StepDecomposition`,
compiled as ``CStepDecomposition`` in ``_decompose.pyx``, with each state's
unit options enumerated in C) and the cheap
terms of astar's heuristic (``h_req``, ``h_pair``, ``h_step`` of
:mod:`mocct_smt.bounds.heuristic`, as ``CheapTerms`` in ``_heuristic.pyx``),
and the per-state part of the delivery bound (``h_del`` and its grouping
``F`` of :mod:`mocct_smt.bounds.delivery`, in ``_delivery.pyx``, with the
group prices under it, ``CGroupPrice``), and the robots' walks bound's walks,
splits and first-state trial (:mod:`mocct_smt.bounds.walk`, in ``_walk.pyx``, up to
:data:`WALK_MAX_SITES` sites), and the goal-count bound's per-state cost
(:mod:`mocct_smt.bounds.count`, ``h_count`` and the last-step bound, in
``_count.pyx``), the search loop itself on packed states, C arrays and
a C heap (:class:`~mocct_smt.engines.search._BestFirst` with operator
decomposition, compiled as ``CBestFirst`` in ``_search.pyx``; the children
as C records, the heuristic's compiled terms called in C, its hash tables
``_table.pyx``), and the unit
table of the ``smt`` propagator's threshold question
(:mod:`mocct_smt.bounds.threshold`, ``CUnitTable`` in ``_threshold.pyx``),
and the propagator's trail with z3's ``fixed`` and ``decide`` callbacks
(:mod:`mocct_smt.engines.smt_trail`, ``CTrail`` in ``_trail.pyx``).
"""

from __future__ import annotations

import enum
import importlib
from typing import Any

from .partial import PartialStep

__all__ = ["Core", "CCountCost", "CDeliveryBound", "COMPILED", "CORES", "CGroupPrice", "CPartition", "CBestFirst", "CTrail", "CUnitTable", "CWalks", "CheapTerms", "WALK_MAX_SITES", "PartialStep", "compiled_applies", "smt_trail", "status", "step_builder", "unit_table"]

#: The values of the engines' ``core`` option.


class Core(enum.StrEnum):
    """Which search core runs: the compiled one (where it is built) or the pure-Python reference."""

    COMPILED = "compiled"
    PYTHON = "python"


CORES = tuple(c.value for c in Core)

#: The compiled step builder's class and the heuristic's cheap terms' (None without the extension).
CStepDecomposition: Any = None
CheapTerms: Any = None
CGroupPrice: Any = None
CPartition: Any = None
CDeliveryBound: Any = None
CWalks: Any = None
CCountCost: Any = None
CBestFirst: Any = None
#: The most sites of the compiled walks bound (its dense memo table).
WALK_MAX_SITES = 16
try:
    from . import _count, _decompose, _delivery, _heuristic, _search, _table, _walk  # noqa: F401 (_table: cimported by the others, must be built)
except ImportError as _exc:  # built without a compiler, or a source tree never built
    _WHY = str(_exc)
    COMPILED = False
else:
    CStepDecomposition = _decompose.CStepDecomposition
    CheapTerms = _heuristic.CheapTerms
    CGroupPrice = _delivery.CGroupPrice
    CPartition = _delivery.CPartition
    CDeliveryBound = _delivery.CDeliveryBound
    CWalks = _walk.CWalks
    CCountCost = _count.CCountCost
    CBestFirst = _search.CBestFirst
    _WHY = ""
    COMPILED = True



def _optional(name: str, attr: str) -> Any:
    """``mocct_smt.core.NAME.ATTR``, or None where that extension is not built (an older build, or none at all)."""
    try:
        module = importlib.import_module(f"{__name__}.{name}")
    except ImportError:
        return None
    return getattr(module, attr)


#: The compiled unit table of smt's threshold question (None without its extension).
CUnitTable: Any = _optional("_threshold", "CUnitTable")
#: The compiled trail of smt's propagator, with z3's fixed and decide callbacks in C (None without its extension).
CTrail: Any = _optional("_trail", "CTrail")

#: The bitmasks of the compiled builder are 64-bit words.
_MAX_WORD = 64


def status() -> str:
    """One line: whether the compiled core is in use, and why not."""
    if COMPILED:
        extra = (", _threshold" if CUnitTable is not None else "") + (", _trail" if CTrail is not None else "")
        return f"compiled core: on (Cython extensions mocct_smt.core._table, _decompose, _heuristic, _delivery, _walk, _count, _search{extra})"
    return f"compiled core: off, the Python core runs (the extension is not built: {_WHY})"


def unit_table(core: str, n_sites: int, n_robots: int) -> Any | None:
    """The compiled unit table of smt's threshold question for ``core``, or ``None`` where the Python one must run.

    The Python one is :class:`mocct_smt.bounds.threshold.UnitTable`; the
    compiled one (``_threshold.pyx``) answers the same, on 64-bit masks.
    """
    if step_builder(core, n_sites, n_robots) is None:
        return None
    return CUnitTable


def smt_trail(core: str, n_robots: int) -> Any | None:
    """The compiled trail of smt's propagator for ``core`` (``_trail.pyx``), or ``None`` where the Python one must run.

    The Python one is :class:`mocct_smt.engines.smt_trail.Trail`.
    """
    if core not in CORES:
        raise ValueError(f"core must be one of {', '.join(CORES)}, not {core!r}")
    if core == "python" or n_robots > _MAX_WORD:
        return None
    return CTrail


def compiled_applies(n_sites: int, n_robots: int) -> bool:
    """Whether the compiled builder can take an instance of this size (its masks are 64-bit words)."""
    return COMPILED and n_sites <= _MAX_WORD and n_robots <= _MAX_WORD


def step_builder(core: str, n_sites: int, n_robots: int) -> Any | None:
    """The compiled step builder for ``core``, or ``None`` where the Python one must run.

    ``None`` when ``core`` is ``"python"``, when the extension is not built,
    or when the instance is too large for its 64-bit masks.
    """
    if core not in CORES:
        raise ValueError(f"core must be one of {', '.join(CORES)}, not {core!r}")
    if core == "python" or not compiled_applies(n_sites, n_robots):
        return None
    return CStepDecomposition
