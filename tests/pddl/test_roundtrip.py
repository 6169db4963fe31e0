"""Round trip: export, read back with UP's PDDLReader, solve with SymK, map back, validate."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mocct_smt import Instance, load_instance, solve, validate_steps
from mocct_smt.pddl import GroundingCapError, build_lifted

from ..conftest import DOMAINS
from ._helpers import paper_cut, round_trip

TINY = sorted(p.stem for p in (DOMAINS / "tiny").glob("*.yaml"))
# UP's PDDLReader (pyparsing) needs 10-20 s for the ~120 kB domains of the
# two-robot scenarios: those run with --runslow only. The paper's scenarios
# themselves (0.3-2.3 MB of ground export, and SymK does not finish their 6-7
# objects in minutes) are bench/pddl_paper.py's: the suite takes each cut to a
# few objects (tests/pddl/_helpers.py, PAPER_CUTS).
FAST = ("one-solo", "pink-only", "skim-line", "two-goals")
PAPER = sorted(p.stem for p in (DOMAINS / "paper").glob("*.yaml"))
#: The shipped instances whose goal the classical export cannot state within its cap (README: use --numeric).
CLASSICAL_PAST_THE_CAP = ("paper/f3",)
CASES = (
    [f"tiny/{n}" if n in FAST else pytest.param(f"tiny/{n}", marks=pytest.mark.slow) for n in TINY]
    + [pytest.param(f"paper-cut/{n}", marks=pytest.mark.slow) for n in PAPER if f"paper/{n}" not in CLASSICAL_PAST_THE_CAP]
    + list(CLASSICAL_PAST_THE_CAP)
)


def _instance(path: str) -> Instance:
    kind, name = path.split("/")
    return paper_cut(name) if kind == "paper-cut" else load_instance(DOMAINS / f"{path}.yaml")


def _parts(inst: Instance) -> tuple:
    """Robots, goals and objects by id and place (site indices differ once objects are cut), and the rest."""

    def at(site: int) -> object:
        return inst.coords[site] if inst.coords is not None else inst.site_ids[site]

    robots = tuple((r.id, at(r.start), r.tail_length, r.solo_capacity) for r in inst.robots)
    goals = tuple((inst.site_ids[g], at(g)) for g in inst.goal_sites)
    objects = frozenset((o.id, at(o.site), o.mass, o.tags) for o in inst.objects)
    return robots, goals, objects, (inst.pair_capacity, inst.skim_radius, inst.costs, inst.combine, inst.mode)


def test_the_paper_cuts_are_their_scenarios_with_fewer_objects() -> None:
    """Tests that each paper cut keeps its scenario's robots, goals, capacities, tail, overheads, combine, mode
    and horizon, and some of its objects, unchanged."""
    for name in PAPER:
        full, cut = load_instance(DOMAINS / "paper" / f"{name}.yaml"), paper_cut(name)
        (fr, fg, fo, frest), (cr, cg, co, crest) = _parts(full), _parts(cut)
        assert (cr, cg, crest) == (fr, fg, frest), name
        assert co < fo and len(co) >= 2, name
        assert cut.horizon == (cut.n_objects if full.horizon_auto else full.horizon), name


@pytest.mark.parametrize("path", CASES)
def test_round_trip_through_files_and_symk(path: str, tmp_path: Path) -> None:
    """Tests that the exported files, read back and solved by SymK, give a plan the validator accepts (optimal under sum)."""
    if path in CLASSICAL_PAST_THE_CAP:
        inst = load_instance(DOMAINS / f"{path}.yaml")
        # f3's counting goal is past the classical export's comparison cap: the export refuses and names --numeric
        with pytest.raises(GroundingCapError, match="--numeric keeps num and mass as fluents"):
            build_lifted(inst)
        return
    inst = _instance(path)
    steps, status = round_trip(inst, tmp_path)
    checked = validate_steps(inst, steps)
    assert status.name == "SOLVED_OPTIMALLY"
    if inst.combine.value == "sum":
        ref = solve(inst, "exact")
        assert ref.cost is not None
        assert math.isclose(checked.cost, ref.cost, rel_tol=1e-6)
