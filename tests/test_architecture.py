"""Tests that follow docs/ARCHITECTURE.md: a toy engine added by its recipe, with public names only; the page's paths exist."""

from __future__ import annotations

import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import pytest

from mocct_smt import Instance, SolveResult, Status, load_instance, solve, validate_steps
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.engines import (
    ENGINE_SPECS,
    Capabilities,
    EngineOptions,
    EngineSpec,
    Options,
    engine_names,
    engine_options,
)
from mocct_smt.errors import EngineOptionError, EngineUnavailableError
from mocct_smt.stats import Stats
from mocct_smt.steps import initial_state, is_goal, successors

ROOT = Path(__file__).resolve().parents[1]
ARCHITECTURE = ROOT / "docs" / "ARCHITECTURE.md"


@dataclass(frozen=True)
class ToyOptions(Options):
    """Recipe step 1: the toy engine's options (``weight``: of the heuristic in its greedy choice)."""

    engine: ClassVar[str] = "toy"
    weight: float = 1.0

    def check(self) -> None:
        """The weight is not negative."""
        if self.weight < 0:
            self.fail("weight", "a number >= 0", self.weight)


def run_toy(inst: Instance, opts: EngineOptions) -> SolveResult:
    """A toy engine (recipe step 1): greedy on the cost of a step plus the heuristic of where it leads.

    It proves nothing, so a plan is ``feasible``; no plan within the horizon is ``unknown``.
    """
    start = time.perf_counter()
    weight = opts.of(ToyOptions).weight
    h = astar_heuristic(inst)  # a bound from mocct_smt.bounds, not from another engine
    state, plan, cost = initial_state(inst), [], 0.0
    while not is_goal(inst, state) and len(plan) < inst.horizon:
        if opts.deadline.reason() is not None:  # its time, memory, stop request
            break
        options = successors(inst, state)
        if not options:
            break
        state, (c, step) = min(options.items(), key=lambda kv: (kv[1][0] + weight * h(kv[0]), kv[0]))
        plan.append(step)
        cost += c
    stats = Stats(time_s=time.perf_counter() - start)
    if not is_goal(inst, state):
        return SolveResult(Status.UNKNOWN, None, None, None, "toy", inst.horizon, stats)
    return SolveResult(Status.FEASIBLE, tuple(plan), cost, None, "toy", inst.horizon, stats)


@pytest.fixture
def toy(monkeypatch: pytest.MonkeyPatch) -> str:
    """Recipe step 2: the registry entry (in the package, a line in mocct_smt/engines/__init__.py)."""
    spec = EngineSpec("toy", f"{__name__}:run_toy", f"{__name__}:ToyOptions", Capabilities(anytime=False))
    monkeypatch.setitem(ENGINE_SPECS, "toy", spec)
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


def test_the_toy_engines_options_are_checked_before_it_runs(toy: str) -> None:
    """Tests recipe step 1's options: parsed from text, a misspelt or negative one is a usage error naming it."""
    inst = load_instance(ROOT / "domains" / "tiny" / "one-solo.yaml")
    assert engine_options(toy, {"weight": "0.5"}) == ToyOptions(weight=0.5)
    assert solve(inst, toy, weight=0.0).status is Status.FEASIBLE
    with pytest.raises(EngineOptionError, match=r"engine 'toy' has no option 'wieght'; did you mean 'weight'\? \(its options: weight\)"):
        solve(inst, toy, wieght=2)
    with pytest.raises(EngineOptionError, match=r"engine 'toy': option weight must be a number >= 0, not -1.0"):
        solve(inst, toy, weight=-1)


def test_the_toy_engines_capabilities_come_from_its_entry(toy: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests recipe step 3: verify reads the capabilities from the entry, so it refuses the toy (it proves nothing) as --against."""
    from mocct_smt.cli import main

    instance = ROOT / "domains" / "tiny" / "one-solo.yaml"
    plan = tmp_path / "plan.json"
    assert main(["solve", str(instance), "--engine", "exact", "-o", str(plan), "--quiet"]) == 0
    assert main(["verify", str(instance), str(plan), "--against", toy]) == 2
    assert "--against toy: 'toy' never proves an optimum" in capsys.readouterr().err
    assert main(["verify", str(instance), str(plan), "--against", "exact"]) == 0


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
