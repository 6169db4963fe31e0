"""The lower bound an anytime engine reports beside its plan: the root bound, where it is affordable.

Shared by ``lns`` and ``trips`` (engines do not import each other). The
root bound (:func:`~mocct_smt.bounds.heuristic.root_bound`, obtained through
:func:`mocct_smt.bounds.obtain`, premises checked) is astar's admissible
heuristic at the initial state where that is affordable
(:func:`astar_affordable`), else its per-object part ``h_req`` where that
part's premise holds, else nothing; its kind says which.
"""

from __future__ import annotations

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


def root_lower_bound(inst: Instance) -> tuple[float, str]:
    """The root lower bound and the name of the bound that gave it (module docstring).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    tuple
        ``(value, kind)``: the bound (0 without one, or when the deadline
        came first) and its kind.
    """
    try:
        # astar's heuristic is built only where it is affordable
        h_astar = obtain(inst, "astar") if astar_affordable(inst, inst.n_objects) else None
        root = obtain(inst, "root", h=h_astar)
    except DeadlineReached:
        return 0.0, "none (the deadline came first)"
    return root.value, root.kind
