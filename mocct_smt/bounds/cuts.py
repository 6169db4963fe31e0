"""Separation of rounded capacity inequalities, x(δ(U)) ≥ 2⌈m(U)/C⌉.

``U`` is any set of nodes without the depot that holds some customer mass.
The separators here are heuristics (finding the most violated rounded
inequality is NP-hard): each proposes candidate sets from the support graph
of a solution ``x`` and keeps those whose inequality ``x`` violates. Every
set they return gives a valid cut (the argument is in :mod:`.routing`); a
solution for which they return nothing may still violate some cut, so the
bound is then the optimum of the relaxation with the cuts found.

Candidates: the connected components of the support without the depot; for
every customer, the side of a minimum cut that separates it from the depot;
the source side of one maximum flow that finds the most violated
*fractional* capacity inequality x(δ(U)) ≥ 2m(U)/C exactly (a super-source
feeds each customer ``i`` with ``2 m_i / C``: a cut with ``U`` on the source
side costs ``x(δ(U)) − 2m(U)/C + 2m(V)/C``); and sets grown greedily from
each customer by the node most strongly joined to them.
"""

from __future__ import annotations

from collections.abc import Iterable

import networkx as nx
import numpy as np
import numpy.typing as npt

from ..deadline import Deadline
from .network import RouteNetwork

__all__ = ["violated_capacity_cuts", "violated_subtour_cuts"]

#: A violation smaller than this is solver noise, not a cut.
TOLERANCE = 1e-6


def violated_capacity_cuts(
    net: RouteNetwork, x: npt.NDArray[np.float64], deadline: Deadline
) -> list[frozenset[int]]:
    """Sets ``U`` (depot excluded) whose rounded capacity inequality ``x`` violates.

    Parameters
    ----------
    net
        The network.
    x
        A value per edge.
    deadline
        Asked between the costly steps (and inside them, per customer); once
        it says stop, the sets found so far come back.

    Returns
    -------
    list of frozenset of int
        Distinct violated sets, the components first.
    """
    support = _support(net, x)
    found: dict[frozenset[int], None] = {}

    def offer(sets: Iterable[frozenset[int]]) -> None:
        for u in sets:
            if u and 0 not in u and _violation(net, x, u) > TOLERANCE:
                found.setdefault(u, None)

    rest = support.subgraph(range(1, net.n_nodes))
    offer(frozenset(c) for c in nx.connected_components(rest))
    for finder in (_fractional_cut, _customer_cuts, _greedy_sets):
        if _expired(deadline):
            break
        offer(finder(net, support, deadline))
    return list(found)


def violated_subtour_cuts(net: RouteNetwork, x: npt.NDArray[np.float64]) -> list[frozenset[int]]:
    """The components of the support of ``x`` that miss the depot (each breaks x(δ(U)) ≥ 2).

    Parameters
    ----------
    net
        The network.
    x
        A 0/1 value per edge in which every node has degree 2.

    Returns
    -------
    list of frozenset of int
        Empty exactly when the support is one tour through every node.
    """
    support = _support(net, x)
    return [frozenset(c) for c in nx.connected_components(support) if 0 not in c]


def _support(net: RouteNetwork, x: npt.NDArray[np.float64]) -> nx.Graph:
    g = nx.Graph()
    g.add_nodes_from(range(net.n_nodes))
    for k in np.flatnonzero(x > TOLERANCE):
        g.add_edge(int(net.tail[k]), int(net.head[k]), capacity=float(x[k]))
    return g


def _violation(net: RouteNetwork, x: npt.NDArray[np.float64], u: frozenset[int]) -> float:
    return 2 * net.trips_out(u) - float(x[net.cut_edges(u)].sum())


def _expired(deadline: Deadline) -> bool:
    return deadline.reason() is not None


def _fractional_cut(net: RouteNetwork, support: nx.Graph, deadline: Deadline) -> list[frozenset[int]]:
    flow = nx.DiGraph()
    for a, b, data in support.edges(data=True):
        flow.add_edge(a, b, capacity=data["capacity"])
        flow.add_edge(b, a, capacity=data["capacity"])
    source = net.n_nodes
    for v, m in enumerate(net.demand):
        if m:
            flow.add_edge(source, v, capacity=2 * m / net.capacity)
    if 0 not in flow or _expired(deadline):  # the flow network is built: one more look before the max flow
        return []
    _, (side, _) = nx.minimum_cut(flow, source, 0)
    return [frozenset(side - {source})]


def _customer_cuts(net: RouteNetwork, support: nx.Graph, deadline: Deadline) -> list[frozenset[int]]:
    sets = []
    for v, m in enumerate(net.demand):
        if _expired(deadline):
            break
        if m and nx.has_path(support, v, 0):
            value, (side, _) = nx.minimum_cut(support, v, 0)
            if value < 2 * net.trips_out(frozenset(side)):
                sets.append(frozenset(side))
    return sets


def _greedy_sets(net: RouteNetwork, support: nx.Graph, deadline: Deadline) -> list[frozenset[int]]:
    sets = []
    for seed, m in enumerate(net.demand):
        if _expired(deadline):
            break
        if not m:
            continue
        grown = {seed}
        weight = {v: w["capacity"] for v, w in support[seed].items() if v != 0}
        while weight:
            best = max(weight, key=lambda v: (weight[v], -v))
            grown.add(best)
            del weight[best]
            for v, w in support[best].items():
                if v != 0 and v not in grown:
                    weight[v] = weight.get(v, 0.0) + w["capacity"]
            sets.append(frozenset(grown))
    return sets
