"""Round trip: export, read back with UP's PDDLReader, solve with SymK, map back, validate."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mocct_smt import load_instance, solve, validate_steps
from mocct_smt.pddl import GroundingCapError, build_lifted

from ..conftest import DOMAINS
from ._helpers import round_trip

TINY = sorted(p.stem for p in (DOMAINS / "tiny").glob("*.yaml"))
# UP's PDDLReader (pyparsing) needs 10-20 s for the ~120 kB domains of the
# two-robot scenarios, and SymK does not finish the paper's 6-7 object
# scenarios within two minutes here (bench/results/notes/): those run with
# --runslow only.
FAST = ("one-solo", "pink-only", "skim-line", "two-goals")
PAPER = sorted(p.stem for p in (DOMAINS / "paper").glob("*.yaml"))
CASES = [f"tiny/{n}" if n in FAST else pytest.param(f"tiny/{n}", marks=pytest.mark.slow) for n in TINY] + [
    pytest.param(f"paper/{n}", marks=pytest.mark.slow) for n in PAPER
]


#: The shipped instances whose goal the classical export cannot state within its cap (README: use --numeric).
CLASSICAL_PAST_THE_CAP = ("paper/f3",)


@pytest.mark.parametrize("path", CASES)
def test_round_trip_through_files_and_symk(path: str, tmp_path: Path) -> None:
    """Tests that the exported files, read back and solved by SymK, give a plan the validator accepts (optimal under sum)."""
    inst = load_instance(DOMAINS / f"{path}.yaml")
    if path in CLASSICAL_PAST_THE_CAP:
        # f3's counting goal is past the classical export's comparison cap: the export refuses and names --numeric
        with pytest.raises(GroundingCapError, match="--numeric keeps num and mass as fluents"):
            build_lifted(inst)
        return
    steps, status = round_trip(inst, tmp_path)
    checked = validate_steps(inst, steps)
    assert status.name == "SOLVED_OPTIMALLY"
    if inst.combine.value == "sum":
        ref = solve(inst, "exact")
        assert ref.cost is not None
        assert math.isclose(checked.cost, ref.cost, rel_tol=1e-6)
