"""Tests that every bound may read ``inst.dist`` as a metric: the loader closes a matrix, coordinates are Euclidean."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mocct_smt import Instance, load_instance
from mocct_smt.bounds.requirements import site_requirements
from mocct_smt.bounds.walk import WalkBound

ROOT = Path(__file__).resolve().parents[2]
def _shipped() -> list[Path]:
    return sorted((ROOT / "domains").rglob("*.yaml")) + sorted((ROOT / "tests" / "data").rglob("*.yaml"))


def _violation(dist: tuple[tuple[float, ...], ...]) -> float:
    """The largest ``d[a][c] − d[a][b] − d[b][c]`` relative to ``max(1, d[a][c])`` over finite entries (≤ 0 when closed)."""
    d = np.array(dist, dtype=float)
    worst = -math.inf
    with np.errstate(invalid="ignore"):
        for b in range(len(d)):
            via = d[:, b, None] + d[None, b, :]
            excess = np.where(np.isfinite(via), (d - via) / np.maximum(1.0, np.where(np.isfinite(d), d, 1.0)), -math.inf)
            worst = max(worst, float(excess.max()))
    return worst


@pytest.mark.parametrize("path", _shipped(), ids=lambda p: str(p.relative_to(ROOT)))
def test_shipped_instances_have_metric_distances(path: Path) -> None:
    """Tests the triangle inequality of every shipped instance's distances (to rounding: 1e-12 relative)."""
    inst = load_instance(path)  # at most 52 sites today: the cubic check takes milliseconds
    assert _violation(inst.dist) <= 1e-12


def _matrix_instance(matrix: list[list[float | None]]) -> Instance:
    return Instance.from_dict({
        "combine": "sum",
        "mode": "single-only",
        "capacity": {"solo": 2, "pair": 2},
        "goals": [{"id": "G1"}],
        "robots": [{"id": "r1", "at": "G1"}],
        "objects": [{"id": "o1"}, {"id": "o2"}],
        "distances": {"sites": ["G1", "o1", "o2"], "matrix": matrix},
        "goal": "forall o. at(o, G1)",
    })


def test_the_loader_closes_a_matrix_under_shortest_paths() -> None:
    """Tests that a matrix with a detour cheaper than an edge, and a missing edge, is read closed."""
    inst = _matrix_instance([[0, 10, 1], [10, 0, None], [1, 2, 0]])
    g, o1, o2 = (inst.site_index[s] for s in ("G1", "o1", "o2"))
    assert inst.dist[g][o1] == 3.0  # G1 -> o2 -> o1, not the edge of 10
    assert inst.dist[o1][o2] == 11.0  # the missing edge: o1 -> G1 -> o2
    assert _violation(inst.dist) <= 0.0


def test_the_walk_bound_reads_the_distances_as_they_are() -> None:
    """Tests that the walk bound computes no closure of its own: its metric is the instance's distances."""
    inst = _matrix_instance([[0, 10, 1], [10, 0, None], [1, 2, 0]])
    bound = WalkBound(inst, site_requirements(inst).allowed)
    assert bound.D is inst.dist
