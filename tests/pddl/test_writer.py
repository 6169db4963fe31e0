"""Tests of the PDDL files: determinism, read-back by UP, refusals, the command line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from mocct_smt import Instance, load_instance
from mocct_smt.cli import main
from mocct_smt.generate import generate_instance
from mocct_smt.pddl import GroundingCapError, build_task, export_pddl
from mocct_smt.pddl import problem as problem_module

from ..conftest import DOMAINS, ROOT
from ._helpers import export_quietly, read_back

FIG1 = DOMAINS / "paper" / "fig1.yaml"
SMALL = DOMAINS / "tiny" / "two-goals.yaml"
TWO_ROBOTS = DOMAINS / "tiny" / "two-solos-sum.yaml"


def _export_in_fresh_process(out: Path, seed: str) -> None:
    """Both variants of a two-robot instance (pairs, mass levels), in a new interpreter."""
    code = (
        "import sys, warnings; warnings.simplefilter('ignore');"
        "from mocct_smt import load_instance; from mocct_smt.pddl import export_pddl;"
        "inst = load_instance(sys.argv[1]);"
        "export_pddl(inst, sys.argv[2] + '/classical'); export_pddl(inst, sys.argv[2] + '/numeric', numeric=True)"
    )
    env = dict(os.environ, PYTHONHASHSEED=seed)
    subprocess.run([sys.executable, "-c", code, str(TWO_ROBOTS), str(out)], check=True, env=env, cwd=ROOT)


def test_export_is_byte_identical_across_runs(tmp_path: Path) -> None:
    """Tests that two runs (in processes with different hash seeds) write the same bytes, in both variants."""
    _export_in_fresh_process(tmp_path / "a", "1")
    _export_in_fresh_process(tmp_path / "b", "2")
    for variant in ("classical", "numeric"):
        for name in ("domain.pddl", "problem.pddl"):
            a = (tmp_path / "a" / variant / name).read_bytes()
            assert a == (tmp_path / "b" / variant / name).read_bytes()
            assert len(a) > 100


def test_classical_variant_is_read_back_without_numeric_fluents(tmp_path: Path) -> None:
    """Tests that UP's PDDLReader reads the classical files back, with conditional effects, action costs and no numeric fluents."""
    inst = load_instance(SMALL, combine="sum")
    export_quietly(inst, tmp_path)
    text = (tmp_path / "domain.pddl").read_text()
    assert ":conditional-effects" in text and ":action-costs" in text
    assert ":numeric-fluents" not in text and "(mass " not in text
    problem, _ = read_back(tmp_path)
    task = build_task(inst)
    assert len(problem.actions) == task.n_actions
    assert {a.name for a in problem.actions} == set(task.actions)
    kind = problem.kind
    assert kind.has_conditional_effects()
    assert not kind.has_numeric_fluents() if hasattr(kind, "has_numeric_fluents") else True


def test_numeric_variant_keeps_mass_and_count_as_fluents(tmp_path: Path) -> None:
    """Tests that --numeric writes mass and num as numeric fluents and no mass levels, and reads back."""
    inst = load_instance(SMALL, combine="sum")
    export_quietly(inst, tmp_path, numeric=True)
    text = (tmp_path / "domain.pddl").read_text()
    assert "(mass ?s - site)" in text and "(num ?s - site)" in text
    assert "(lev " not in text
    read_back(tmp_path)


def test_combine_max_warns_that_pddl_optimises_the_sum(tmp_path: Path) -> None:
    """Tests that exporting a combine: max instance warns that sequential PDDL optimises the sum cost."""
    inst = load_instance(DOMAINS / "tiny" / "two-solos-max.yaml")
    with pytest.warns(UserWarning, match=r"combine is max, but sequential PDDL optimises the sum"):
        export_pddl(inst, tmp_path)


def test_cli_export_pddl(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that the CLI writes both files, warns on stderr for max, and exits 0."""
    assert main(["export-pddl", str(DOMAINS / "tiny" / "two-solos-max.yaml"), "-o", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "mocct-smt: warning: two-solos-max: combine is max, but sequential PDDL optimises the sum" in err
    assert (tmp_path / "domain.pddl").is_file() and (tmp_path / "problem.pddl").is_file()


def test_cli_grounding_cap_is_one_clear_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that passing the ground-action cap is one line naming the cap, exit 1, and nothing is written."""
    monkeypatch.setattr(problem_module, "MAX_ACTIONS", 50)
    out = tmp_path / "out"
    assert main(["export-pddl", str(FIG1), "-o", str(out), "--ground"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "mocct-smt: PDDL export: ground actions would need 51, above the cap of 50; use fewer objects or robots"
    assert not out.exists()


def test_mass_levels_cap() -> None:
    """Tests that too many distinct bundle masses for the classical variant are refused, naming --numeric."""
    data = generate_instance(8, 2, seed=0, pair_capacity=1000, combine="sum")
    for k, o in enumerate(data["objects"]):
        o["mass"] = 2**k
    inst = Instance.from_dict(data)
    with pytest.raises(GroundingCapError, match="mass levels .* use --numeric"):
        build_task(inst)
