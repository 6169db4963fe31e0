"""Tests of the compiled search core (mocct_smt/core): it makes the Python core's search, state for state.

The compiled step builder must yield the Python builder's children in the
same order (the labels of twin groups aside, which are codes of the same
order), and astar with either core must reach the same status and cost with
the same expansion and generation counts. Without the extension the package
still imports and runs the Python core, and says so.
"""

from __future__ import annotations

import math
import random
import subprocess
import sys
from pathlib import Path

import pytest

from mocct_smt import Instance, Status, load_instance, solve
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.core import COMPILED, status, step_builder
from mocct_smt.core.partial import PartialStep
from mocct_smt.engines.astar import AstarOptions
from mocct_smt.engines.decompose import StepDecomposition, robot_classes
from mocct_smt.errors import EngineOptionError
from mocct_smt.generate import generate_instance
from mocct_smt.steps import State, initial_state, successors

from ..engines._random import random_instance

ROOT = Path(__file__).resolve().parents[2]
needs_compiled = pytest.mark.skipif(not COMPILED, reason="the compiled core is not built here")
INF = math.inf


def _instances() -> list[Instance]:
    """Small instances of every mode, combine and goal form, and three-robot ones (twin groups)."""
    out = [random_instance(i) for i in range(0, 36, 3)]
    for seed in range(3):
        for combine in ("max", "sum"):
            data = generate_instance(4, 3, seed, side=200, combine=combine)
            out.append(Instance.from_dict(data, source=f"<three robots {seed} {combine}>"))
    return out


def _random_states(inst: Instance, rng: random.Random, walks: int = 3, depth: int = 3) -> list[State]:
    """The initial state and the states of a few random walks from it."""
    out = [initial_state(inst)]
    for _ in range(walks):
        s = out[0]
        for _ in range(depth):
            nxt = sorted(successors(inst, s))
            if not nxt:
                break
            s = rng.choice(nxt)
            out.append(s)
    return out


def _same_children(py: StepDecomposition, c: object, p: PartialStep, q: PartialStep, limit: float, left: list[int]) -> None:
    """Assert equal children (all but the labels' representation) below ``p`` and ``q``, recursively."""
    a = list(py.children(p, limit))
    b = list(c.children(q, limit))  # type: ignore[attr-defined]
    assert [x[:5] + x[6:] for x in a] == [y[:5] + y[6:] for y in b]
    assert [py.complete(x) for x in a] == [c.complete(y) for y in b]  # type: ignore[attr-defined]
    for x, y in zip(a, b, strict=True):
        left[0] -= 1
        if left[0] <= 0:
            return
        if not py.complete(x):
            _same_children(py, c, x, y, limit, left)


@needs_compiled
@pytest.mark.parametrize("k", range(len(_instances())))
def test_the_compiled_builder_yields_the_python_builders_children(k: int) -> None:
    """Tests, on random states of small instances (twins included), equal children in equal order at every depth, with and without a cost limit."""
    inst = _instances()[k]
    compiled = step_builder("compiled", inst.n_sites, inst.n_robots)
    assert compiled is not None
    classes = robot_classes(inst)
    rng = random.Random(k)
    for s in _random_states(inst, rng):
        for symmetry in (False, True):
            py = StepDecomposition(inst, s, classes, symmetry)
            c = compiled(inst, s, classes, symmetry)
            assert c.n_groups == py.n_groups
            for limit in (INF, rng.uniform(50.0, 400.0)):
                _same_children(py, c, py.root(), c.root(), limit, [5000])


def _cross_check() -> list[tuple[str, Instance]]:
    """The instances both cores must agree on: seeded random ones, the tiny domains and Figure 5 at n = 6."""
    out = [(f"random-{i}", random_instance(i)) for i in range(0, 60, 4)]
    out += [(p.stem, load_instance(p)) for p in sorted((ROOT / "domains" / "tiny").glob("*.yaml"))]
    out += [(p.stem, load_instance(p)) for p in sorted((ROOT / "domains" / "figure5").glob("*.yaml"))]
    for seed in range(2):
        out.append((f"three-robots-{seed}", Instance.from_dict(generate_instance(4, 3, seed, side=200))))
    return out


CROSS = _cross_check()


@needs_compiled
@pytest.mark.parametrize("name", [n for n, _ in CROSS])
def test_both_cores_make_the_same_search(name: str) -> None:
    """Tests that astar with the compiled core reaches the Python core's status and cost with equal expansion, generation and queue counts."""
    inst = dict(CROSS)[name]
    ref = solve(inst, "astar", max_expanded=4000, core="python")
    got = solve(inst, "astar", max_expanded=4000, core="compiled")
    if ref.stats.proof == "no goal state":  # solve proves it before any search: no core ran
        assert got.status is ref.status is Status.INFEASIBLE and got.stats.proof == "no goal state"
        return
    assert ref.stats["core"] == "python" and got.stats["core"] == "compiled"
    assert got.status is ref.status
    assert got.cost == ref.cost
    assert got.lower_bound == ref.lower_bound
    for field in ("expanded", "generated", "stored", "intermediate", "dive_expanded"):
        assert got.stats[field] == ref.stats[field], field
    assert got.steps == ref.steps


def test_at_least_is_the_heuristic_unless_the_stop_holds() -> None:
    """Tests the lazy heuristic on random states and thresholds: a lower bound of h, equal to h whenever h itself does not satisfy the stop test."""
    rng = random.Random(7)
    for k, inst in enumerate(_instances()):
        h = astar_heuristic(inst)
        lazy = astar_heuristic(inst)
        for s in _random_states(inst, random.Random(k), walks=4):
            exact = h(s)
            for _ in range(3):
                bound = rng.uniform(0.0, 2.0 * exact) if exact < INF else rng.uniform(0.0, 500.0)
                v = lazy.at_least(s, lambda x, b=bound: x >= b)
                assert v <= exact
                if exact < bound:
                    assert v == exact
                else:
                    assert v >= bound
            assert lazy(s) == exact  # the partial values never leak into h itself


def test_an_unknown_core_is_an_option_error() -> None:
    """Tests the one-line error of astar's core option."""
    with pytest.raises(EngineOptionError, match=r"^engine 'astar': option core must be one of compiled, python, not 'fast'$"):
        AstarOptions.parse({"core": "fast"})
    assert AstarOptions.parse({"core": "python"}).core == "python"


def test_without_the_extension_the_python_core_runs_and_says_so() -> None:
    """Tests, in a fresh interpreter where the extension cannot be imported, the flag, the one-line status and an astar solve on the Python core."""
    code = (
        "import sys; sys.modules['mocct_smt.core._decompose'] = None\n"
        "from mocct_smt import core, load_instance\n"
        "from mocct_smt import solve\n"
        "print(core.COMPILED); print(core.status())\n"
        f"r = solve(load_instance({str(ROOT / 'domains/tiny/two-solos-max.yaml')!r}), 'astar', core='compiled')\n"
        "print(r.status.value, r.stats['core'])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    flag, line, solved = out.strip().splitlines()
    assert flag == "False"
    assert line.startswith("compiled core: off, the Python core runs (the extension is not built: ")
    assert solved == "optimal python"


def test_the_status_line_names_the_core_in_use() -> None:
    """Tests that the one-line status says on exactly when the extension imported."""
    assert status().startswith("compiled core: on" if COMPILED else "compiled core: off")


def test_a_python_core_search_reports_it() -> None:
    """Tests that the stats name the core that ran, and that an unknown core fails before any search."""
    inst = load_instance(ROOT / "domains" / "tiny" / "two-solos-max.yaml")
    got = solve(inst, "astar", core="python")
    assert got.status is Status.OPTIMAL and got.stats["core"] == "python"
    with pytest.raises(EngineOptionError, match="engine 'astar': option core must be"):
        solve(inst, "astar", core="fast")


@needs_compiled
def test_the_compiled_cheap_terms_equal_the_python_ones() -> None:
    """Tests h_req, h_pair and h_step compiled against Python on random states of every mode and combine: equal to the last bit."""
    from mocct_smt.bounds.heuristic import _heuristic_parts

    checked = 0
    for k, inst in enumerate(_instances()):
        py, _ = _heuristic_parts(inst, "python")
        c, _ = _heuristic_parts(inst, "compiled")
        assert type(c).__name__ == "CheapTerms"
        for s in _random_states(inst, random.Random(k), walks=5):
            assert c(s) == py(s)
            checked += 1
    assert checked > 100


@needs_compiled
def test_the_compiled_delivery_bound_equals_the_python_one() -> None:
    """Tests h_del compiled (its per-state part and grouping) against Python on random states wherever the bound applies: equal values."""
    from mocct_smt.bounds import obtain

    insts = _instances() + [inst for name, inst in CROSS if name.startswith("fig5")]
    insts += [Instance.from_dict(generate_instance(6, 2, seed, combine=c)) for seed in range(2) for c in ("max", "sum")]
    checked = 0
    for k, inst in enumerate(insts):
        py = obtain(inst, "delivery")
        c = obtain(inst, "delivery", core="compiled")
        if py is None:
            assert c is None
            continue
        assert type(c).__name__ == "CDeliveryBound"
        for s in _random_states(inst, random.Random(k), walks=6, depth=4):
            assert c(s) == py(s)
            checked += 1
    assert checked > 100


@needs_compiled
def test_the_compiled_group_prices_equal_the_python_ones() -> None:
    """Tests the compiled LB(G) against the Python one on every group of up to three hubs, masses drawn at random: equal to the last bit."""
    import itertools

    from mocct_smt.bounds.delivery import (
        _PARTITIONS,
        _PERMUTATIONS,
        _group_price,
        _pair_entry,
        _setting,
        _tree_costs,
    )
    from mocct_smt.core import CGroupPrice
    from mocct_smt.deadline import check

    insts = _instances() + [inst for name, inst in CROSS if name.startswith("fig5")]
    insts += [Instance.from_dict(generate_instance(6, 2, seed, combine=c)) for seed in range(2) for c in ("max", "sum")]
    checked = 0
    for k, inst in enumerate(insts):
        st = _setting(inst)
        if st is None:
            continue
        rng = random.Random(k)
        masses = sorted(set(inst.mass_units)) + [st.c1, st.c1 + 1, st.c2, st.c2 + 1]
        for a_s, a_p in ((st.mean, 2.0 * st.mean), (0.0, 1.0)):
            tree = _tree_costs(st, a_s, a_p)
            py = _group_price(st, a_s, a_p, tree, _pair_entry(st, a_p, tree))
            c = CGroupPrice(st.hubs, st.w, st.phi, st.near, st.c1, st.c2, a_s, a_p, inst.perimeter, check, _PARTITIONS, _PERMUTATIONS)
            for n in (1, 2, 3):
                for sites in itertools.islice(itertools.combinations(st.hubs, n), 40):
                    leaves = tuple((x, rng.choice(masses)) for x in sites)
                    assert c(leaves) == py(leaves), (k, leaves)
                    checked += 1
    assert checked > 300


@needs_compiled
def test_a_compiled_partition_emptied_when_full_keeps_the_values() -> None:
    """Tests the compiled groupings F (both weightings, one shared memo of two entries, emptied again and again, its table kept) against Python's: equal values."""
    from mocct_smt.bounds.delivery import _PARTITIONS, _PERMUTATIONS, _grouping, _setting
    from mocct_smt.core import CGroupPrice, CPartition
    from mocct_smt.deadline import check

    checked = 0
    for seed in range(3):
        inst = Instance.from_dict(generate_instance(8, 2, seed, combine="max"))
        st = _setting(inst)
        assert st is not None
        py = _grouping(st, st.mean, 2.0 * st.mean)
        c = _grouping(st, st.mean, 2.0 * st.mean, compiled=True)
        py_one = _grouping(st, 0.0, 1.0)
        price = CGroupPrice(st.hubs, st.w, st.phi, st.near, st.c1, st.c2, st.mean, 2.0 * st.mean, inst.perimeter, check, _PARTITIONS, _PERMUTATIONS)
        price_one = CGroupPrice(st.hubs, st.w, st.phi, st.near, st.c1, st.c2, 0.0, 1.0, inst.perimeter, check, _PARTITIONS, _PERMUTATIONS)
        total = sum(inst.mass_units)
        small = CPartition(price, st.cmax, 2, check, inst.n_sites, inst.n_objects, total)
        # the weight-1 grouping on the same table, two values a slot (as delivery_bound builds them)
        small_one = CPartition(price_one, st.cmax, 2, check, inst.n_sites, inst.n_objects, total, small)
        rng = random.Random(seed)
        for _ in range(60):
            sites = sorted(rng.sample(st.hubs, rng.randint(1, min(5, len(st.hubs)))))
            bundles = tuple((x, rng.choice(inst.mass_units)) for x in sites)
            assert small(bundles) == py(bundles) == c(bundles)
            assert small_one(bundles) == py_one(bundles)
            checked += 1
    assert checked == 180


def test_the_goal_is_a_function_of_the_count_matrix() -> None:
    """Tests the premise of the compiled search's goal memo (keyed on the count bound's count matrix): placements of
    the objects with one count matrix agree on the goal, on random instances and goals."""
    from mocct_smt.bounds.count import count_bound

    checked = 0
    for k, inst in enumerate(_instances() + [random_instance(i) for i in range(1, 60, 2)] + [load_instance(ROOT / "domains" / "paper" / "f3.yaml")]):
        cb = count_bound(inst)
        if cb is None:
            continue
        rng = random.Random(k)
        seen: dict[tuple[int, ...], bool] = {}
        for _ in range(300):
            sites = tuple(rng.randrange(inst.n_sites) for _ in range(inst.n_objects))
            counts = [0] * (cb.n_classes * len(cb.named))
            for o, x in enumerate(sites):
                if cb.named_col[x] >= 0:
                    counts[cb.cls[o] * len(cb.named) + cb.named_col[x]] += 1
            ok = bool(inst.goal_test(sites))
            assert seen.setdefault(tuple(counts), ok) == ok, (k, sites)
            checked += 1
    assert checked > 1000


@needs_compiled
def test_the_compiled_walks_trial_decides_as_the_python_one(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests the exact walks bound's first-state trial compiled against Python at entry budgets just below, at and
    above the entries the trial spends: the same decision (exact or fallback) and the same value."""
    from mocct_smt.bounds import walk
    from mocct_smt.bounds.requirements import site_requirements
    from mocct_smt.bounds.walk import WalkBound

    insts = _instances() + [Instance.from_dict(generate_instance(6, 2, seed, combine=c)) for seed in range(2) for c in ("max", "sum")]
    decided = {True: 0, False: 0}
    for inst in insts:
        req = site_requirements(inst)
        if req.impossible or not req.allowed or inst.n_robots > 3:
            continue
        s0 = initial_state(inst)
        probe = WalkBound(inst, req.allowed)
        if probe.exact is not None:
            continue
        probe(s0)
        spent = probe._ticks  # the entries the whole trial takes
        for budget in (spent - 2, spent - 1, spent, spent + 1):
            monkeypatch.setattr(walk, "WALK_MAX_SUBSETS", budget)
            py = WalkBound(inst, req.allowed)
            c = WalkBound(inst, req.allowed, core="compiled")
            assert c._compiled is not None
            assert c(s0) == py(s0)
            assert c.exact is py.exact
            decided[bool(py.exact)] += 1
    assert decided[True] > 5 and decided[False] > 5


@needs_compiled
def test_the_compiled_walks_bound_equals_the_python_one() -> None:
    """Tests h_walk with the compiled walks against Python on random states wherever it applies (exact and fallback): equal values."""
    from mocct_smt.bounds.requirements import site_requirements
    from mocct_smt.bounds.walk import WalkBound

    insts = _instances() + [Instance.from_dict(generate_instance(6, 2, seed, combine=c)) for seed in range(2) for c in ("max", "sum")]
    checked = 0
    for k, inst in enumerate(insts):
        req = site_requirements(inst)
        if req.impossible or not req.allowed or inst.n_robots > 3:
            continue
        for exact in (True, False):
            py = WalkBound(inst, req.allowed, exact=exact)
            c = WalkBound(inst, req.allowed, exact=exact, core="compiled")
            assert c._compiled is not None
            for s in _random_states(inst, random.Random(k), walks=5, depth=4):
                assert c(s) == py(s)
                checked += 1
    assert checked > 100


@needs_compiled
def test_the_compiled_count_bound_equals_the_python_one() -> None:
    """Tests h_count and the last-step bound with the compiled cost against Python on random states, robot sets and blocked sites: equal values."""
    from mocct_smt.bounds.count import count_bound

    f3 = load_instance(ROOT / "domains" / "paper" / "f3.yaml")
    # F3's states by astar's own steps (four robots: the joint successors number millions)
    f3_states = [c.state for c in StepDecomposition(f3, initial_state(f3)).children(StepDecomposition(f3, initial_state(f3)).root())]
    cases = [(inst, _random_states(inst, random.Random(k), walks=4, depth=3)) for k, inst in enumerate(_instances())]
    cases.append((f3, [initial_state(f3), *f3_states[:60]]))
    rng = random.Random(3)
    checked = 0
    for inst, states in cases:
        py = count_bound(inst)
        c = count_bound(inst, core="compiled")
        if py is None:
            assert c is None
            continue
        assert c is not None and c._compiled is not None
        for s in states:
            assert c.h(s) == py.h(s)
            undecided = rng.randrange(1 << inst.n_robots)
            blocked = rng.randrange(1 << inst.n_sites)
            assert c.last_step(s, undecided, blocked) == py.last_step(s, undecided, blocked)
            checked += 1
    assert checked > 30


@needs_compiled
@pytest.mark.parametrize("k", range(len(_instances())))
def test_the_packed_key_collapses_exactly_the_python_keys_states(k: int) -> None:
    """Tests, on random states (twins included) and their robot permutations, that two states share the compiled loop's packed key exactly when they share the Python canonical key, and that packing a state round-trips."""
    from mocct_smt.core import CBestFirst
    from mocct_smt.deadline import NEVER
    from mocct_smt.engines.base import EngineOptions, ProgressEvent
    from mocct_smt.engines.search import canonical_key

    inst = _instances()[k]
    key = canonical_key(inst)
    loop = CBestFirst(
        inst, None, key.classes, None, astar_heuristic(inst), NEVER, engine="astar", proves_optimality=True,  # type: ignore[attr-defined]
        limits=EngineOptions(), extra_stats=None, complete=True, steps_needed=None, start=initial_state(inst),
        goal=None, upper_bound=None, event=ProgressEvent,
    )
    rng = random.Random(k)
    states = _random_states(inst, rng, walks=6)
    m = inst.n_robots
    for s in list(states):
        # the same state with its robots renamed (partners renamed too): the Python key may or may not collapse it
        perm = list(range(m))
        rng.shuffle(perm)
        inv = {p: i for i, p in enumerate(perm)}
        states.append(State(s.obj_site, tuple(s.robot_pos[perm[i]] for i in range(m)),
                            tuple(inv[s.partner[perm[i]]] for i in range(m))))
    for a in states:
        packed, back = loop.packed(a)
        assert back == a and isinstance(packed, bytes)
        for b in states:
            assert (loop.key_of(a) == loop.key_of(b)) == (key(a) == key(b))


@needs_compiled
@pytest.mark.parametrize("limit", [1, 7, 60])
def test_both_loops_stop_alike_at_a_node_limit_with_progress(limit: int) -> None:
    """Tests that at a node limit the compiled loop returns the Python loop's status, plan, cost and lower bound, after the same progress events."""
    inst = Instance.from_dict(generate_instance(5, 2, 1, combine="max"), source="<five>")
    out = {}
    for core in ("python", "compiled"):
        events: list[tuple[object, ...]] = []
        r = solve(inst, "astar", max_expanded=limit, core=core,
                  progress=lambda e, ev=events: ev.append((e.incumbent, e.lower_bound, e.bound_value, e.expanded, e.steps)))
        out[core] = (r.status, r.cost, r.lower_bound, r.steps, r.stats["expanded"], r.stats["stored"], events)
    assert out["compiled"] == out["python"]
    assert out["python"][-1]  # progress was reported


@needs_compiled
@pytest.mark.parametrize("k", range(len(_instances())))
def test_the_loops_bounds_on_packed_states_equal_the_python_callables(k: int) -> None:
    """Tests, on random states (twins included), that the compiled loop's heuristic, steps still needed and goal
    test, computed on its packed states (the cheap terms, the walks and delivery bounds' keys and need() in C),
    equal the Python heuristic's, need()'s and the goal test's values, the compiled heuristic's too."""
    from mocct_smt.bounds import obtain
    from mocct_smt.core import CBestFirst
    from mocct_smt.deadline import NEVER
    from mocct_smt.engines.base import EngineOptions, ProgressEvent
    from mocct_smt.engines.search import canonical_key

    inst = _instances()[k] if k % 2 else random_instance(k + 40)
    need = obtain(inst, "steps")
    py_h = astar_heuristic(inst, "python")
    loop = CBestFirst(
        inst, None, canonical_key(inst).classes, None, astar_heuristic(inst, "compiled"), NEVER, engine="astar",  # type: ignore[attr-defined]
        proves_optimality=True, limits=EngineOptions(), extra_stats=None, complete=True, steps_needed=need,
        start=initial_state(inst), goal=None, upper_bound=None, event=ProgressEvent,
    )
    rng = random.Random(k)
    for s in _random_states(inst, rng, walks=8, depth=4):
        h, n, goal = loop.bounds_of(s)
        assert h == py_h(s)
        assert n == need(s)
        assert goal == bool(inst.goal_test(s.obj_site))
