"""Tests of the engine interface (issue 33): one entry point per engine, options parsed once, one deadline everywhere."""

from __future__ import annotations

import importlib
import inspect
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from mocct_smt import Instance, load_instance, solve
from mocct_smt.bounds import cuts as cuts_module
from mocct_smt.bounds.cuts import FRACTIONAL_SCALES, TOLERANCE, node_matrix, violated_capacity_cuts
from mocct_smt.bounds.network import route_network
from mocct_smt.deadline import Deadline
from mocct_smt.engines import ENGINE_SPECS, EngineOptions, Options, engine_spec, get_engine
from mocct_smt.engines.astar import AstarOptions
from mocct_smt.generate import generate_instance
from mocct_smt.routing import route_plan, routing_view
from mocct_smt.routing import solver as routing_solver
from mocct_smt.validate import validate_steps

from ._random import routing_instance

ROOT = Path(__file__).resolve().parents[2]
FIG1 = ROOT / "domains" / "paper" / "fig1.yaml"
#: The engines that need no external planner.
IN_PROCESS = sorted(n for n in ENGINE_SPECS if not n.startswith("pddl:"))


@pytest.mark.parametrize("name", sorted(ENGINE_SPECS))
def test_each_engine_has_one_entry_point_taking_one_argument_object(name: str) -> None:
    """Tests that every registered engine's function takes ``(inst, opts)`` and nothing else, and that its module
    offers no keyword variant beside it (no public ``solve_*``)."""
    spec = engine_spec(name)
    module_name, _ = spec.target.split(":")
    fn = spec.load()
    params = list(inspect.signature(fn).parameters.values())
    assert [p.name for p in params[:2]] == ["inst", "opts"]
    assert all(p.default is not inspect.Parameter.empty for p in params[2:])  # pddl's planner name, bound per entry
    module = importlib.import_module(module_name)
    assert not [a for a in vars(module) if a.startswith("solve_") and callable(getattr(module, a))]


@pytest.mark.parametrize("name", IN_PROCESS)
def test_the_engines_options_are_parsed_once_per_solve(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that api.solve parses the engine's own options exactly once and the engine reads that object
    (engines that run others build those engines' options themselves: other classes)."""
    counts: Counter[type[Options]] = Counter()
    real = Options.parse.__func__  # type: ignore[attr-defined]

    def counting(cls: type[Options], values: Any = None) -> Options:
        counts[cls] += 1
        return real(cls, values)  # type: ignore[no-any-return]

    monkeypatch.setattr(Options, "parse", classmethod(counting))
    extra = {"max_iterations": 2} if name in ("lns", "trips") else ({"cores": 1} if name == "auto" else {})
    res = solve(load_instance(FIG1), name, time_limit=60, **extra)
    assert res.steps is not None
    assert counts[engine_spec(name).options_class()] == 1


def test_an_engine_handed_another_engines_options_says_so() -> None:
    """Tests that ``opts.of`` refuses options of the wrong engine with a TypeError naming both (a caller's bug)."""
    with pytest.raises(TypeError, match="engine 'exact' was handed AstarOptions, not ExactOptions"):
        get_engine("exact")(load_instance(FIG1), EngineOptions(options=AstarOptions()))


@pytest.mark.parametrize("name", ["exact", "astar", "basic", "ons", "lns", "trips", "smt"])
def test_a_stop_request_of_the_deadline_reaches_every_engine(name: str) -> None:
    """Tests that a stop request carried by the deadline alone (no time limit) ends each engine, which says so
    and returns a valid plan or none (the one way a --gap or auto's proof reaches an engine)."""
    inst = Instance.from_dict(generate_instance(8, 3, 1))
    asked: list[int] = []

    def stop() -> bool:
        asked.append(1)
        return len(asked) > 3

    res = get_engine(name)(inst, EngineOptions(Deadline(None, stop=stop)))
    assert asked, "the engine never asked its deadline"
    assert res.stats.get("stopped") == "stop requested" or res.status.value == "optimal", res.stats
    if res.steps is not None:
        validate_steps(inst, res.steps)


def test_pyvrp_stops_at_the_deadlines_stop_request(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that PyVRP's search asks the shared deadline once per iteration and ends at its stop request (not at
    a runtime of its own), and that the route plan is still a valid plan."""
    inst = routing_instance(30, 3)
    view = routing_view(inst)
    asked: list[int] = []

    def stop() -> bool:
        asked.append(1)
        return len(asked) >= 20

    got = route_plan(inst, view, deadline=Deadline(None, stop=stop), seed=0)
    assert len(asked) == 20  # stopped at the request, after 19 iterations that did not
    assert got is not None
    validate_steps(inst, got[0])
    assert isinstance(routing_solver.pyvrp_stop(Deadline(), 5).criteria[0], routing_solver.DeadlineStop)


def test_the_capacity_cut_separators_ask_the_deadline() -> None:
    """Tests that the rounded-capacity separators ask the deadline between them, before each fractional flow, once per
    node inside the per-customer loops, and inside the large-set family, and that a stop anywhere ends the separation
    at once: after it, only the guards of the steps left ask (at most three), and no step runs."""
    inst = routing_instance(12, 2)
    view = routing_view(inst)
    assert view is not None
    net = route_network(inst, view, other_sites=True)
    x = np.full(net.n_edges, 0.5)
    asked: list[int] = []

    def never() -> bool:
        asked.append(1)
        return False

    violated_capacity_cuts(net, x, Deadline(None, stop=never), large=False)
    # before each of the three separators and before the local moves, once per effective capacity of the
    # fractional flow, and once per node in the per-customer minimum cuts
    assert len(asked) == 3 + 1 + len(FRACTIONAL_SCALES) + net.n_nodes
    small = len(asked)
    asked.clear()
    violated_capacity_cuts(net, x, Deadline(None, stop=never))
    assert len(asked) > small + 2  # the large sets (found < LARGE_BELOW here) ask before, inside and after them
    total = len(asked)

    for large in (False, True):
        for k in range(1, total + 1):
            asked.clear()

            def at_k(k: int = k) -> bool:
                asked.append(1)
                return len(asked) >= k

            violated_capacity_cuts(net, x, Deadline(None, stop=at_k), large=large)
            assert len(asked) <= k + 3, (large, k)

    asked.clear()

    def first() -> bool:
        asked.append(1)
        return True

    got = violated_capacity_cuts(net, x, Deadline(None, stop=first), large=False)
    assert len(asked) == 2  # the first ask stops it (no flow, no growing); the local moves' guard asks once more
    components = {u for t in (0.0, 0.5, 1.0 - TOLERANCE) for u in cuts_module._components(node_matrix(net, x), t)}
    assert set(got) <= components  # only what the components (asked nothing) gave
