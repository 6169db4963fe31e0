"""The lower bound an anytime engine reports beside its plan: the root bound, where it is affordable.

Shared by ``lns`` and ``trips`` (engines do not import each other). The
root bound (:func:`~mocct_smt.bounds.heuristic.root_bound`, obtained through
:func:`mocct_smt.bounds.obtain`, premises checked) is astar's admissible
heuristic at the initial state where that is affordable
(:func:`astar_affordable`), else its per-object part ``h_req`` where that
part's premise holds, else nothing; its kind says which.
"""

from __future__ import annotations

from typing import Any

from ..bounds import obtain
from ..errors import DeadlineReached
from ..model import Instance

__all__ = ["ASTAR_OBJECTS", "ASTAR_ROBOTS", "astar_affordable", "root_lower_bound"]

#: Most robots for which astar's heuristic adds a walk bound exponential in the objects.
ASTAR_ROBOTS = 3
#: ... and the most objects (loose sites) for which that heuristic is affordable then.
ASTAR_OBJECTS = 12


def astar_affordable(inst: Instance, loose: int) -> bool:
    """Whether astar's heuristic is cheap enough with ``loose`` sites to clear: with at most three robots it adds a walk bound exponential in the objects.

    Parameters
    ----------
    inst
        The instance.
    loose
        The sites still to clear.

    Returns
    -------
    bool
    """
    return inst.n_robots > ASTAR_ROBOTS or loose <= ASTAR_OBJECTS


def root_lower_bound(inst: Instance) -> tuple[Any, float, str]:
    """astar's heuristic, the root lower bound and the name of the bound that gave it (module docstring).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    tuple
        ``(h, value, kind)``: the heuristic (``None`` when the deadline came
        first), the bound (0 without one) and its kind.
    """
    try:
        h_astar: Any = obtain(inst, "astar")
        affordable = astar_affordable(inst, inst.n_objects)
        root = obtain(inst, "root", h=h_astar if affordable else None)
    except DeadlineReached:
        return None, 0.0, "none (the deadline came first)"
    return h_astar, root.value, root.kind
