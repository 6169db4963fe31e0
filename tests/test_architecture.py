"""Tests that follow docs/ARCHITECTURE.md: a toy engine added by its recipe, with public names only; the page's paths exist."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest

from mocct_smt import Instance, SolveResult, Status, load_instance, solve, validate_steps
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.engines import ENGINES, EngineOptions, engine_names
from mocct_smt.errors import EngineUnavailableError
from mocct_smt.steps import initial_state, is_goal, successors

ROOT = Path(__file__).resolve().parents[1]
ARCHITECTURE = ROOT / "docs" / "ARCHITECTURE.md"


def run_toy(inst: Instance, opts: EngineOptions) -> SolveResult:
    """A toy engine (recipe step 1): greedy on the cost of a step plus the heuristic of where it leads.

    It proves nothing, so a plan is ``feasible``; no plan within the horizon is ``unknown``.
    """
    start = time.perf_counter()
    h = astar_heuristic(inst)  # a bound from mocct_smt.bounds, not from another engine
    state, plan, cost = initial_state(inst), [], 0.0
    while not is_goal(inst, state) and len(plan) < inst.horizon:
        if opts.time_limit is not None and time.perf_counter() - start > opts.time_limit:
            break
        options = successors(inst, state)
        if not options:
            break
        state, (c, step) = min(options.items(), key=lambda kv: (kv[1][0] + h(kv[0]), kv[0]))
        plan.append(step)
        cost += c
    stats = {"time_s": time.perf_counter() - start}
    if not is_goal(inst, state):
        return SolveResult(Status.UNKNOWN, None, None, None, "toy", inst.horizon, stats)
    return SolveResult(Status.FEASIBLE, tuple(plan), cost, None, "toy", inst.horizon, stats)


@pytest.fixture
def toy(monkeypatch: pytest.MonkeyPatch) -> str:
    """Recipe step 2: the registry entry (in the package, a line in mocct_smt/engines/__init__.py)."""
    monkeypatch.setitem(ENGINES, "toy", f"{__name__}:run_toy")
    return "toy"


@pytest.mark.parametrize("name", ["one-solo", "two-solos-sum", "two-solos-max", "heavy-pair"])
def test_a_toy_engine_added_by_the_recipe_solves_and_its_plan_is_valid(toy: str, name: str) -> None:
    """Tests the recipe's toy engine on shipped tiny instances: listed, solved through the API, its plan valid and no cheaper than exact's optimum."""
    inst = load_instance(ROOT / "domains" / "tiny" / f"{name}.yaml")
    assert toy in engine_names()
    got = solve(inst, toy, time_limit=30)
    assert got.status is Status.FEASIBLE and got.steps is not None and got.engine == "toy"
    assert got.cost == pytest.approx(validate_steps(inst, got.steps).cost)  # solve reports the validator's cost
    best = solve(inst, "exact", time_limit=60)
    assert best.status is Status.OPTIMAL and best.cost is not None
    assert got.cost >= best.cost - 1e-9


def test_the_registry_suggests_the_toy_engine(toy: str) -> None:
    """Tests that a misspelt name gets the registered toy engine as its suggestion."""
    inst = load_instance(ROOT / "domains" / "tiny" / "one-solo.yaml")
    with pytest.raises(EngineUnavailableError, match="did you mean 'toy'"):
        solve(inst, "tyo")


def test_every_path_the_architecture_page_names_exists() -> None:
    """Tests that every `mocct_smt/...`, `tests/...`, `docs/...` path in docs/ARCHITECTURE.md exists (but the recipes' NAME)."""
    text = ARCHITECTURE.read_text(encoding="utf-8")
    paths = set(re.findall(r"`((?:mocct_smt|tests|docs|bench|encodings|domains)/[\w/.-]*)`", text))
    assert len(paths) > 20
    missing = sorted(p for p in paths if "NAME" not in p and not (ROOT / p).exists())  # NAME: the recipes' placeholder
    assert not missing


def test_the_architecture_page_names_every_module() -> None:
    """Tests that the page's list of what each module owns names every module of the package."""
    text = ARCHITECTURE.read_text(encoding="utf-8")
    modules = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "mocct_smt").rglob("*.py") if p.name != "__init__.py")
    missing = [m for m in modules if f"`{m}`" not in text and f"`{Path(m).name}`" not in text]
    assert not missing
