"""Tests of the PDDL benchmark set in domains/pddl/benchmarks/."""

from __future__ import annotations

import math
import warnings

import pytest

from mocct_smt import load_instance, solve
from mocct_smt.pddl import build_lifted
from mocct_smt.pddl.benchmarks import BENCHMARKS, read_optima
from mocct_smt.pddl.lifted import shared_domain_text

from ..conftest import DOMAINS

SET = DOMAINS / "pddl" / "benchmarks"


def test_the_set_is_complete_and_current() -> None:
    """Tests that every benchmark has its instance, its current lifted problem, the domains and a README optimum."""
    assert (SET / "domain.pddl").read_text() == shared_domain_text(False)
    assert (SET / "domain-numeric.pddl").read_text() == shared_domain_text(True)
    optima = read_optima(SET / "README.md")
    assert set(optima) == {b.name for b in BENCHMARKS}
    assert len(BENCHMARKS) >= 20
    for b in BENCHMARKS:
        inst = load_instance(SET / f"{b.name}.yaml")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            task = build_lifted(inst, numeric=b.numeric)
        assert (SET / f"{b.name}.pddl").read_text() == task.problem, b.name
        float(optima[b.name])  # every optimum is proven (a number)


@pytest.mark.slow
@pytest.mark.timeout(3600)
@pytest.mark.parametrize("name", [b.name for b in BENCHMARKS])
def test_readme_optimum_is_astars(name: str) -> None:
    """Tests that astar proves again the optimum the README lists for each benchmark problem."""
    optimum = float(read_optima(SET / "README.md")[name])
    got = solve(load_instance(SET / f"{name}.yaml"), "astar", time_limit=1800)
    assert got.status.value == "optimal" and got.cost is not None
    assert math.isclose(got.cost, optimum, abs_tol=5e-4)
