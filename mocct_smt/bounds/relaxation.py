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
from scipy.optimize import Bounds, LinearConstraint, linprog, milp
from scipy.sparse import coo_array, csr_array, vstack

from .cuts import node_matrix, violation
from .network import RouteNetwork

__all__ = ["CutLP", "Outcome", "Priced", "Relaxation", "Shape", "Solved"]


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


#: A cut leaves the priced LP when it has no dual and x clears it by more than this (see :class:`CutLP`).
DROP_SLACK = 1.0


@dataclass(frozen=True)
class Priced:
    """One solve of a :class:`CutLP`.

    Attributes
    ----------
    outcome
        How HiGHS ended (``OPTIMAL`` also when columns with negative reduced
        cost are left: the restricted LP was solved).
    bound
        The value of the dual solution scaled into feasibility on *every*
        edge (:meth:`CutLP.solve`): a proven lower bound on the LP over the
        whole network with the pool's cuts, whatever edges the restricted LP
        held. ``None`` without an optimal solve.
    x
        The restricted LP's solution, a value per edge of the network (0 off
        the active edges).
    priced
        The inactive edges whose reduced cost is negative, most negative first.
    """

    outcome: Outcome
    bound: float | None
    x: npt.NDArray[np.float64] | None
    priced: npt.NDArray[np.intp]


@dataclass
class CutLP:
    """The LP of rounded capacity cuts, min c·x with x(δ(U)) ≥ 2⌈m(U)/C⌉ and x ≥ 0, by column generation.

    The restricted LP holds the ``active`` edges only, so its rows stay
    short on a complete graph (a cut of ``|U|`` nodes crosses
    ``|U|·(n − |U|)`` edges). Its bound is nevertheless proven for the
    whole network: for duals ``y ≥ 0`` of the cut rows, every edge ``e``
    has ``s_e = Σ_{U : e ∈ δ(U)} y_U``, and ``θ·y`` with ``θ = min(1, min_e
    c_e / s_e)`` is feasible for the dual of the LP on every edge (each
    dual row ``s_e ≤ c_e`` holds), so by weak duality ``θ·Σ_U y_U·2⌈m(U)/C⌉``
    is at most that LP's optimum, which is at most the optimum of the
    integer relaxation, which is at most every plan's walks (:mod:`.routing`).
    The bound is computed here from ``y`` and the costs, not read from HiGHS.

    Attributes
    ----------
    net
        The network.
    active
        Which edges the restricted LP holds.
    cuts
        The cut sets (the depot in none), the pool.
    rows
        Which of them the restricted LP holds: a cut leaves it when it has
        no dual and ``x`` clears it by more than :data:`DROP_SLACK` (the optimum stays optimal without it), and
        comes back through :meth:`violated`, after which it stays (so that
        alternative optima cannot cycle a cut in and out).
    """

    net: RouteNetwork
    active: npt.NDArray[np.bool_]
    cuts: list[frozenset[int]] = field(default_factory=list)
    rows: list[bool] = field(default_factory=list)
    _sticky: set[int] = field(default_factory=set)
    _members: list[npt.NDArray[np.bool_]] = field(default_factory=list)

    def add(self, sets: list[frozenset[int]]) -> int:
        """Add the sets not in the pool yet; return how many were new."""
        known = set(self.cuts)
        new = [u for u in dict.fromkeys(sets) if u not in known]
        for u in new:
            row = np.zeros(self.net.n_nodes, dtype=bool)
            row[list(u)] = True
            self._members.append(row)
        self.cuts.extend(new)
        self.rows.extend([True] * len(new))
        return len(new)

    def violated(self, x: npt.NDArray[np.float64], tolerance: float) -> int:
        """Put back into the LP the pool's cuts that ``x`` violates; return how many."""
        out = [k for k, on in enumerate(self.rows) if not on]
        if not out:
            return 0
        short = violation(self.net, node_matrix(self.net, x), [self.cuts[k] for k in out])
        back = [k for k, v in zip(out, short, strict=True) if v > tolerance]
        for k in back:
            self.rows[k] = True
            self._sticky.add(k)
        return len(back)

    def solve(self, time_limit: float | None) -> Priced:
        """Solve the restricted LP, price every edge, and certify a bound from the duals.

        Parameters
        ----------
        time_limit
            Seconds HiGHS may use (``None``: no limit; at most 0: no solve).

        Returns
        -------
        Priced
        """
        none = np.zeros(0, dtype=np.intp)
        if not any(self.rows) or (time_limit is not None and time_limit <= 0):
            return Priced(Outcome.TIMEOUT, None, None, none)
        net = self.net
        cols = np.flatnonzero(self.active)
        held = np.flatnonzero(self.rows)
        members = np.array([self._members[k] for k in held])
        crossing = members[:, net.tail[cols]] != members[:, net.head[cols]]
        need = np.array([2.0 * net.trips_out(self.cuts[k]) for k in held])
        a = csr_array(crossing.astype(np.float64))
        limit = np.inf if time_limit is None else max(time_limit, 1e-3)
        # scipy takes a sparse A_ub (its stubs say arrays only)
        res = linprog(  # type: ignore[call-overload]
            net.cost[cols], A_ub=-a, b_ub=-need, bounds=(0, None), method="highs", options={"time_limit": limit}
        )
        if res.status == 2:
            return Priced(Outcome.INFEASIBLE, math.inf, None, none)
        if res.status != 0 or res.x is None:
            return Priced(Outcome.TIMEOUT if res.status == 1 else Outcome.FAILED, None, None, none)
        y = np.maximum(-np.asarray(res.ineqlin.marginals, dtype=np.float64), 0.0)
        x = np.zeros(net.n_edges)
        x[cols] = res.x
        slack = crossing @ res.x - need
        for k, yk, sk in zip(held, y, slack, strict=True):
            if yk <= 0 and sk > DROP_SLACK and k not in self._sticky:
                self.rows[k] = False
        used = np.flatnonzero(y > 0)
        load = np.zeros(net.n_edges)
        if len(used):
            load = _cut_load(members[used].astype(np.float64), y[used], net.tail, net.head)
        reduced = net.cost - load
        priced = np.flatnonzero((reduced < -1e-9 * np.maximum(1.0, net.cost)) & ~self.active)
        priced = priced[np.argsort(reduced[priced], kind="stable")]
        over = load > net.cost
        theta = 1.0 if not over.any() else float(np.min(net.cost[over] / load[over]))
        return Priced(Outcome.OPTIMAL, max(theta, 0.0) * float(y @ need), x, priced)


def _cut_load(inside: npt.NDArray[np.float64], y: npt.NDArray[np.float64], tail: npt.NDArray[np.intp],
              head: npt.NDArray[np.intp]) -> npt.NDArray[np.float64]:
    """Every edge's dual load: the sum of ``y[k]`` over the cuts ``k`` whose set (row ``k`` of ``inside``, 0/1)
    it crosses.

    An edge (a, b) crosses set k when exactly one end is inside: ``m_a + m_b − 2 m_a m_b``. Summed with the
    weights, ``w[a] + w[b] − 2 Q[a, b]`` with ``w = y M`` and ``Q = Mᵀ diag(y) M``: matrix products over the
    nodes, not a cuts × edges table (at 1 000 nodes, 1 000 cuts × 500 000 edges took 17 s and 500 MB).
    """
    w = y @ inside
    q = inside.T @ (y[:, None] * inside)
    return np.maximum(w[tail] + w[head] - 2.0 * q[tail, head], 0.0)
