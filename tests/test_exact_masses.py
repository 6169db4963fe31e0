"""Masses and capacities are compared exactly as written (issue 10, items 3 and 4; SPEC Section 1)."""

from __future__ import annotations

import json
from decimal import Decimal
from fractions import Fraction
from itertools import combinations
from pathlib import Path

import pytest
import z3
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt.api import solve
from mocct_smt.cli import main
from mocct_smt.encode.terms import PB_MAX, Z3Terms
from mocct_smt.errors import PlanError
from mocct_smt.exact import format_exact, integer_grid
from mocct_smt.loader import load_instance
from mocct_smt.model import Instance
from mocct_smt.plan import PlanOp
from mocct_smt.steps import bundle_masses, initial_state, skim_sets, unit_options
from mocct_smt.validate import validate_plan

# The issue's example: a pair tows 0.1 + 0.2 <= 0.3, which binary floats deny.
ISSUE_EXAMPLE = """\
horizon: 1
capacity: {solo: 0.1, pair: 0.3}
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects:
  - {id: o1, at: [10, 0], mass: 0.1}
  - {id: o2, at: [10, 0], mass: 0.2}
goal: forall o. at(o, G1)
"""


@pytest.mark.parametrize("engine", ["exact", "astar", "smt"])
def test_issue_example_optimum_is_20_and_verify_accepts(
    engine: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that capacity {solo: 0.1, pair: 0.3} with masses 0.1 and 0.2 gives optimum 20 with exact, astar and smt through the CLI, and that verify accepts the plan (issue 10 item 3)."""
    inst = tmp_path / "frac.yaml"
    inst.write_text(ISSUE_EXAMPLE)
    plan = tmp_path / "plan.json"
    code = main(["solve", str(inst), "--engine", engine, "--time-limit", "60", "--json", "-o", str(plan)])
    out, err = capsys.readouterr()
    assert code == 0, err
    doc = json.loads(out)
    assert doc["status"] == "optimal"
    assert doc["cost"] == pytest.approx(20.0)
    code = main(["verify", str(inst), str(plan)])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "valid plan: cost 20.000" in out


def test_verify_writes_masses_as_written(tmp_path: Path) -> None:
    """Tests that a capacity violation names the masses exactly as written (mass 0.3, not 0.30000000000000004)."""
    inst = tmp_path / "frac.yaml"
    inst.write_text(ISSUE_EXAMPLE.replace("pair: 0.3", "pair: 0.29"))
    plan = [[PlanOp(("r1", "r2"), ("o1", "o2"), "o1", "G1")]]
    with pytest.raises(PlanError) as info:
        validate_plan(load_instance(inst), plan)
    assert str(info.value) == "step 1, unit r1+r2: mass 0.3 exceeds pair capacity 0.29"
    inst.write_text(ISSUE_EXAMPLE.replace("solo: 0.1", "solo: 0.15"))
    with pytest.raises(PlanError) as info:
        validate_plan(load_instance(inst), [[PlanOp(("r1",), ("o2",), "o2", "G1")]])
    assert str(info.value) == "step 1, unit r1: mass 0.2 exceeds solo capacity 0.15 of r1"


def test_the_grid_is_exact_and_shared() -> None:
    """Tests that masses and capacities as written sit on one integer grid (0.1, 0.25 -> scale 20)."""
    inst = Instance.from_dict(
        {
            "capacity": {"solo": 0.25, "pair": 1},
            "goals": [{"id": "G1", "at": [0, 0]}],
            "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1", "solo_capacity": 0.3}],
            "objects": [{"id": "o1", "at": [1, 0], "mass": 0.1}, {"id": "o2", "at": [2, 0], "mass": 0.7}],
            "goal": "forall o. at(o, G1)",
        }
    )
    assert inst.mass_scale == 20
    assert inst.mass_units == (2, 14)
    assert inst.solo_capacity_units == (5, 6)
    assert inst.pair_capacity_units == 20
    assert inst.exact_masses == (Fraction(1, 10), Fraction(7, 10))
    assert inst.format_mass(16) == "0.8"


def test_file_text_beyond_float_precision_is_kept(tmp_path: Path) -> None:
    """Tests that a mass written with more digits than a float holds is compared as written, not as its float."""
    inst = tmp_path / "fine.yaml"
    # 0.10000000000000000001 rounds to the float 0.1, but 0.1...01 + 0.2 exceeds 0.3
    inst.write_text(ISSUE_EXAMPLE.replace("mass: 0.1}", "mass: 0.10000000000000000001}"))
    loaded = load_instance(inst)
    assert loaded.objects[0].mass == 0.1
    assert loaded.exact_masses[0] == Fraction("0.10000000000000000001")
    assert solve(loaded, "exact", time_limit=30).status.value == "infeasible"


@pytest.mark.parametrize(
    ("masses", "solo", "pair"),
    [
        ((0.1, 1), 1, 3),
        ((1, 1), 1.3, 3),
        ((0.7, 0.6), 1.3, 1.3),
        ((0.000000001, 1), 1, 1.000000001),
        # a grid of 1e12: coefficients past PbLe's range, encoded as an integer sum
        ((0.000000000001, 1), 1, 1.000000000001),
    ],
)
def test_smt_accepts_non_binary_masses(masses: tuple[float, ...], solo: float, pair: float) -> None:
    """Tests that smt solves masses and capacities that are not binary fractions (no "k is too large") to exact's optimum (issue 10 item 4)."""
    data = {
        "capacity": {"solo": solo, "pair": pair},
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": [0, 5]}],
        "objects": [{"id": f"o{i + 1}", "at": [10 * (i + 1), 0], "mass": m} for i, m in enumerate(masses)],
        "goal": "forall o. at(o, G1)",
    }
    inst = Instance.from_dict(data)
    ref = solve(inst, "exact", time_limit=60)
    got = solve(inst, "smt", time_limit=60)
    assert got.status == ref.status
    assert got.cost == pytest.approx(ref.cost)


def test_pb_beyond_z3_range_falls_back_to_an_integer_sum() -> None:
    """Tests that a capacity constraint with coefficients beyond PbLe's range is encoded (as an integer sum) with the same models."""
    terms = Z3Terms()
    xs = [terms.bool_var(f"x{i}") for i in range(3)]
    weights = [Fraction(PB_MAX + 5), Fraction(3), Fraction(PB_MAX)]
    bound = Fraction(PB_MAX + 8)
    f = terms.weighted_le(xs, weights, bound)
    for bits in range(8):
        chosen = [(bits >> i) & 1 == 1 for i in range(3)]
        s = z3.Solver()
        s.add(f)
        s.add(*[x if c else z3.Not(x) for x, c in zip(xs, chosen, strict=True)])
        expected = sum(w for w, c in zip(weights, chosen, strict=True) if c) <= bound
        assert (s.check() == z3.sat) == expected


def test_format_exact() -> None:
    """Tests that exact masses are written as a user writes them."""
    assert format_exact(Fraction(3, 10)) == "0.3"
    assert format_exact(Fraction(3)) == "3"
    assert format_exact(Fraction(-1, 8)) == "-0.125"
    assert format_exact(Fraction(1, 3)) == "1/3"
    assert format_exact(Fraction(1, 10**25)) == "0." + "0" * 24 + "1"
    assert integer_grid([Fraction(1, 10), Fraction(1, 4)]) == (20, (2, 5))


# ---------------------------------------------------------------------- properties

# decimals with one or two places, as a user writes them
_DECIMAL = st.integers(min_value=1, max_value=300).map(lambda k: Decimal(k) / 100)


def _cluster(masses: list[Decimal], solo: Decimal, pair: Decimal) -> Instance:
    """Objects around (10, 0), within a pair's reach of each other; robots at G1."""
    text = (
        f"capacity: {{solo: {solo}, pair: {pair}}}\n"
        "goals: [{id: G1, at: [0, 0]}]\n"
        "robots: [{id: r1, at: G1}, {id: r2, at: G1}]\n"
        "objects:\n"
        + "".join(f"  - {{id: o{i + 1}, at: [{10 + i}, {i % 2}], mass: {m}}}\n" for i, m in enumerate(masses))
        + "goal: forall o. at(o, G1)\n"
    )
    import tempfile

    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(text)
    try:
        return load_instance(f.name)
    finally:
        Path(f.name).unlink()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(masses=st.lists(_DECIMAL, min_size=1, max_size=4), solo=_DECIMAL, pair=_DECIMAL)
def test_skim_and_solo_feasibility_equal_fraction_arithmetic(
    masses: list[Decimal], solo: Decimal, pair: Decimal
) -> None:
    """Tests that the step model's skims and solo moves are exactly those whose Fraction mass fits the capacity, and that the validator agrees."""
    inst = _cluster(masses, solo, pair)
    exact = [Fraction(m) for m in masses]
    state = initial_state(inst)
    units = bundle_masses(inst, state.obj_site)
    assert {s: Fraction(u, inst.mass_scale) for s, u in units.items()} == dict(enumerate(exact))
    got = {S for _, S in skim_sets(inst, 0, 1, units)}
    sites = range(len(masses))
    want = {
        S
        for k in range(1, len(masses) + 1)
        for S in combinations(sites, k)
        if sum(exact[s] for s in S) <= Fraction(pair)
    }
    assert got == want
    options = unit_options(inst, state)
    solo_sources = {op.op.sources[0] for op in options.get((0,), [])}
    assert solo_sources == {s for s in sites if exact[s] <= Fraction(solo)}
    # the validator's verdict on gathering everything matches too
    ids = tuple(o.id for o in inst.objects)
    plan = [[PlanOp(("r1", "r2"), ids, ids[0], "G1")]]
    fits = sum(exact) <= Fraction(pair)
    try:
        validate_plan(inst, plan)
        accepted = True
    except PlanError as exc:
        accepted = False
        assert "exceeds pair capacity" in str(exc)
    assert accepted == fits


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(masses=st.lists(_DECIMAL, min_size=2, max_size=3), solo=_DECIMAL, pair=_DECIMAL)
def test_smt_equals_exact_on_fractional_instances(masses: list[Decimal], solo: Decimal, pair: Decimal) -> None:
    """Tests that smt and exact agree (status and optimum) on random instances with decimal masses and capacities."""
    inst = _cluster(masses, solo, pair)
    ref = solve(inst, "exact", time_limit=60)
    got = solve(inst, "smt", time_limit=60)
    assert got.status == ref.status
    if ref.cost is not None:
        assert got.cost == pytest.approx(ref.cost)


def test_goal_mass_terms_are_exact(tmp_path: Path) -> None:
    """Tests that mass(SITE) compares exact sums: mass(G1) == mass(o3) holds for 0.1 + 0.2 against 0.3 in the evaluator, exact, astar and smt alike (binary floats say 0.30000000000000004)."""
    text = (
        "goals: [{id: G1, at: [0, 0]}]\n"
        "robots: [{id: r1, at: G1}, {id: r2, at: G1}]\n"
        "objects:\n"
        "  - {id: o1, at: [10, 0], mass: 0.1}\n"
        "  - {id: o2, at: [0, 10], mass: 0.2}\n"
        "  - {id: o3, at: [50, 50], mass: 0.3}\n"
        'goal: "mass(G1) == mass(o3)"\n'
    )
    inst = load_instance(write_instance(tmp_path, text))
    g1, o3 = inst.site_index["G1"], inst.site_index["o3"]
    assert inst.goal_test((g1, g1, o3)) is True
    assert inst.goal_test((g1, inst.site_index["o2"], o3)) is False
    ref = solve(inst, "exact", time_limit=60)
    assert ref.status.value == "optimal"
    for engine in ("astar", "smt"):
        got = solve(inst, engine, time_limit=60)
        assert got.status.value == "optimal"
        assert got.cost == pytest.approx(ref.cost)


def write_instance(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "inst.yaml"
    path.write_text(text)
    return path
