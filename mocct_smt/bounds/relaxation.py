"""The edge relaxations of the routing bounds, as HiGHS models (through scipy).

One variable ``x_e`` per edge of a :class:`~.network.RouteNetwork` counts how
often the robots move along that edge. A relaxation is a family of
constraints on ``x`` with a pool of cut sets that grows between solves; the
arguments that make each family valid are in :mod:`.routing`.

The value reported for a solve is a *proven* lower bound on the model: the
LP optimum, or for a MILP HiGHS's dual bound (which is its optimum when it
ends, and still a bound when it stops at its time limit). An infeasible
model has bound ``inf``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np
import numpy.typing as npt
from scipy.optimize import Bounds, LinearConstraint, milp
from scipy.sparse import coo_array, csr_array, vstack

from .network import RouteNetwork

__all__ = ["Outcome", "Relaxation", "Shape", "Solved"]


class Shape(Enum):
    """Which family of constraints a relaxation states."""

    #: 0/1 edges, every node of degree 2, subtour cuts x(δ(U)) ≥ 2.
    TOUR = "tour"
    #: Integer-or-real x ≥ 0 and rounded capacity cuts x(δ(U)) ≥ 2⌈m(U)/C⌉.
    WALKS = "walks"


class Outcome(Enum):
    """How a solve ended."""

    OPTIMAL = "optimal"
    TIMEOUT = "timeout"
    INFEASIBLE = "infeasible"
    FAILED = "failed"


@dataclass(frozen=True)
class Solved:
    """One solve: its outcome, the lower bound it proves (or ``None``) and its ``x``."""

    outcome: Outcome
    bound: float | None
    x: npt.NDArray[np.float64] | None


@dataclass
class Relaxation:
    """A relaxation on ``net`` with a growing pool of cut sets.

    Attributes
    ----------
    net
        The network.
    shape
        The family of constraints.
    integral
        Whether ``x`` is integer (a MILP) or real (an LP).
    odd_limit
        Parity of the degrees (only with ``integral``): ``None`` for none;
        ``0`` for every node even (one closed walk); ``k > 0`` for at most
        ``k`` nodes other than the depot odd (``k`` walks from the depot).
    cuts
        The cut sets ``U`` so far (the depot in none of them).
    """

    net: RouteNetwork
    shape: Shape
    integral: bool = False
    odd_limit: int | None = None
    cuts: list[frozenset[int]] = field(default_factory=list)

    def add(self, sets: list[frozenset[int]]) -> int:
        """Add the sets not in the pool yet; return how many were new."""
        known = set(self.cuts)
        new = [u for u in dict.fromkeys(sets) if u not in known]
        self.cuts.extend(new)
        return len(new)

    def solve(self, time_limit: float | None) -> Solved:
        """Solve the model with the cuts so far, within ``time_limit`` seconds (``None``: no limit).

        Parameters
        ----------
        time_limit
            Seconds HiGHS may use; at most 0 means no solve at all.

        Returns
        -------
        Solved
        """
        if time_limit is not None and time_limit <= 0:
            return Solved(Outcome.TIMEOUT, None, None)
        n_vars, rows, lower, upper = self._rows()
        c = np.zeros(n_vars)
        c[: self.net.n_edges] = self.net.cost
        limit = np.inf if time_limit is None else max(time_limit, 1e-3)
        res = milp(
            c,
            integrality=self._integrality(n_vars),
            bounds=self._bounds(n_vars),
            constraints=LinearConstraint(rows, lower, upper),
            options={"disp": False, "mip_rel_gap": 1e-9, "time_limit": limit},
        )
        return self._read(res)

    def _read(self, res: object) -> Solved:
        status = getattr(res, "status", 4)
        x = getattr(res, "x", None)
        x_edges = None if x is None else np.asarray(x[: self.net.n_edges], dtype=np.float64)
        if status == 2:
            return Solved(Outcome.INFEASIBLE, math.inf, None)
        bound = getattr(res, "mip_dual_bound", None) if self._is_mip() else getattr(res, "fun", None)
        if bound is not None and not math.isfinite(bound):
            bound = None
        if status == 0 and bound is not None:
            return Solved(Outcome.OPTIMAL, float(bound), x_edges)
        if status == 1:
            return Solved(Outcome.TIMEOUT, None if bound is None or not self._is_mip() else float(bound), None)
        return Solved(Outcome.FAILED, None, None)

    def _is_mip(self) -> bool:
        return self.integral or self.shape is Shape.TOUR

    def _parity_vars(self) -> tuple[int, int]:
        """How many ``z`` (half-degree) and ``y`` (odd) variables the model has."""
        if not self.integral or self.odd_limit is None or self.shape is Shape.TOUR:
            return 0, 0
        n = self.net.n_nodes
        return n, (n - 1 if self.odd_limit > 0 else 0)

    def _integrality(self, n_vars: int) -> npt.NDArray[np.int_]:
        return np.full(n_vars, 1 if self._is_mip() else 0)

    def _bounds(self, n_vars: int) -> Bounds:
        upper = np.full(n_vars, np.inf)
        if self.shape is Shape.TOUR:
            upper[:] = 1.0
        n_z, n_y = self._parity_vars()
        upper[self.net.n_edges + n_z : self.net.n_edges + n_z + n_y] = 1.0
        return Bounds(np.zeros(n_vars), upper)

    def _rows(self) -> tuple[int, csr_array, npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        net = self.net
        n_z, n_y = self._parity_vars()
        n_vars = net.n_edges + n_z + n_y
        blocks, lower, upper = [], [], []
        if self.cuts:
            blocks.append(self._cut_rows(n_vars))
            need = [2.0 if self.shape is Shape.TOUR else 2.0 * net.trips_out(u) for u in self.cuts]
            lower += need
            upper += [np.inf] * len(self.cuts)
        if self.shape is Shape.TOUR:
            blocks.append(self._degree_rows(n_vars, 0, 0))
            lower += [2.0] * net.n_nodes
            upper += [2.0] * net.n_nodes
        elif n_z:
            blocks.append(self._degree_rows(n_vars, n_z, n_y))
            lower += [0.0] * net.n_nodes
            upper += [0.0] * net.n_nodes
            if n_y:
                blocks.append(csr_array((np.ones(n_y), (np.zeros(n_y, dtype=np.intp), np.arange(n_y) + net.n_edges + n_z)), shape=(1, n_vars)))
                lower.append(0.0)
                upper.append(float(self.odd_limit or 0))
        return n_vars, csr_array(vstack(blocks)), np.array(lower), np.array(upper)

    def _cut_rows(self, n_vars: int) -> csr_array:
        rows, cols = [], []
        for i, u in enumerate(self.cuts):
            edges = self.net.cut_edges(u)
            rows.append(np.full(len(edges), i))
            cols.append(edges)
        r, k = np.concatenate(rows), np.concatenate(cols)
        return csr_array(coo_array((np.ones(len(r)), (r, k)), shape=(len(self.cuts), n_vars)))

    def _degree_rows(self, n_vars: int, n_z: int, n_y: int) -> csr_array:
        """deg(v) for TOUR; deg(v) − 2 z_v − y_v (no y at the depot) for parity."""
        net = self.net
        m = net.n_edges
        edges = np.arange(m)
        r = [net.tail, net.head]
        k = [edges, edges]
        v = [np.ones(m), np.ones(m)]
        if n_z:
            nodes = np.arange(net.n_nodes)
            r.append(nodes)
            k.append(m + nodes)
            v.append(np.full(net.n_nodes, -2.0))
        if n_y:
            others = np.arange(1, net.n_nodes)
            r.append(others)
            k.append(m + n_z + others - 1)
            v.append(-np.ones(n_y))
        rows, cols, vals = np.concatenate(r), np.concatenate(k), np.concatenate(v)
        return csr_array(coo_array((vals, (rows, cols)), shape=(net.n_nodes, n_vars)))
