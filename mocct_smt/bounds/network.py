"""The complete graph on which the routing bounds are stated.

Node 0 is the depot. The customers' sites follow in the view's order; then,
when asked for, every other site that can hold a bundle (an empty goal site,
the site of an object that stays put). Robots of a pure view start at the
depot and only ever stand on bundle sites (sources and destinations are
object or goal sites), so these nodes hold every position a robot takes.

An edge ``{u, v}`` costs ``min(dist[u][v], dist[v][u])``: a move from ``u``
to ``v`` or back costs at least that much, so the undirected graph is a
relaxation of the instance's (possibly asymmetric) closure and equals it
when the closure is symmetric. Pairs joined in neither direction have no edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ..model import Instance
from ..routing.view import RoutingView

__all__ = ["RouteNetwork", "bins_needed", "route_network"]


@dataclass(frozen=True, eq=False)
class RouteNetwork:
    """Nodes, edges and demands of a pure route view.

    Attributes
    ----------
    sites
        The instance site of each node; node 0 is the depot.
    demand
        Each node's customer mass in exact integer units (0 off customers).
    capacity
        The largest solo capacity of a robot, in the same units.
    tail
        Edge ``k`` joins nodes ``tail[k] < head[k]``.
    head
        See ``tail``.
    cost
        Each edge's cost (finite).
    """

    sites: tuple[int, ...]
    demand: tuple[int, ...]
    capacity: int
    tail: npt.NDArray[np.intp]
    head: npt.NDArray[np.intp]
    cost: npt.NDArray[np.float64]

    @property
    def n_nodes(self) -> int:
        """The number of nodes, the depot included."""
        return len(self.sites)

    @property
    def n_edges(self) -> int:
        """The number of edges."""
        return len(self.cost)

    def cut_edges(self, inside: frozenset[int]) -> npt.NDArray[np.intp]:
        """The indices of the edges with exactly one end in ``inside``."""
        mask = np.zeros(self.n_nodes, dtype=bool)
        mask[list(inside)] = True
        return np.flatnonzero(mask[self.tail] != mask[self.head])

    def trips_out(self, inside: frozenset[int]) -> int:
        """The fewest tows that can carry the customers of ``inside`` out of it: :func:`bins_needed` of their masses.

        At least ⌈m(U)/C⌉, more where heavy customers cannot share a tow
        (the argument is in :mod:`.routing`).
        """
        return bins_needed([self.demand[v] for v in inside if self.demand[v]], self.capacity)


def bins_needed(masses: list[int], capacity: int) -> int:
    """A lower bound on the bins of size ``capacity`` that hold ``masses``: Martello and Toth's L2.

    For ``0 ≤ α ≤ C/2``: the masses above ``C − α`` each need a bin that no
    mass of ``α`` or more can share; the other masses above ``C/2`` each need
    a bin of their own too; and the masses in ``[α, C/2]`` fill at most the
    room those bins leave, the rest needing whole bins by volume. The bound
    is the largest over the ``α`` that matter (0 and each small mass), and
    is never below ⌈Σ masses / C⌉ (``α = 0`` with no mass above ``C/2``).

    Parameters
    ----------
    masses
        Positive integer masses, each at most ``capacity``.
    capacity
        The bin size.

    Returns
    -------
    int
    """
    best = -(-sum(masses) // capacity)
    big = [m for m in masses if 2 * m > capacity]
    if not big:
        return best
    small = [m for m in masses if 2 * m <= capacity]
    for alpha in dict.fromkeys([0, *small]):
        j1 = sum(1 for m in big if m > capacity - alpha)
        j2 = [m for m in big if m <= capacity - alpha]
        room = len(j2) * capacity - sum(j2)
        rest = sum(m for m in small if m >= alpha) - room
        best = max(best, j1 + len(j2) + max(0, -(-rest // capacity)))
    return best


def route_network(inst: Instance, view: RoutingView, *, other_sites: bool) -> RouteNetwork:
    """The complete graph of ``view``'s depot and customers (and, if asked, the other bundle sites).

    Parameters
    ----------
    inst
        The instance.
    view
        Its route view.
    other_sites
        Add every bundle site that is neither the depot nor a customer's.

    Returns
    -------
    RouteNetwork
    """
    sites = [view.depot, *view.customers]
    if other_sites:
        sites += [s for s in inst.bundle_sites if s not in set(sites)]
    demand = [0] * len(sites)
    for k, m in enumerate(view.demand):
        demand[k + 1] = m
    tail, head, cost = [], [], []
    d = inst.dist
    for u in range(len(sites)):
        for v in range(u + 1, len(sites)):
            c = min(d[sites[u]][sites[v]], d[sites[v]][sites[u]])
            if math.isfinite(c):
                tail.append(u)
                head.append(v)
                cost.append(c)
    return RouteNetwork(
        tuple(sites),
        tuple(demand),
        max(view.capacity),
        np.array(tail, dtype=np.intp),
        np.array(head, dtype=np.intp),
        np.array(cost, dtype=np.float64),
    )
