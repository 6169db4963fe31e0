"""Tests that the PDDL shipped in domains/pddl/ is what the exporter writes today."""

from __future__ import annotations

import warnings

import pytest

from mocct_smt import load_instance
from mocct_smt.pddl import build_lifted

from ..conftest import DOMAINS

TINY = sorted((DOMAINS / "tiny").glob("*.yaml"))


def test_every_tiny_instance_is_shipped() -> None:
    """Tests that domains/pddl/tiny holds one folder per tiny instance and nothing else."""
    shipped = {p.name for p in (DOMAINS / "pddl" / "tiny").iterdir() if p.is_dir()}
    assert shipped == {p.stem for p in TINY}


@pytest.mark.parametrize("path", TINY, ids=lambda p: p.stem)
def test_shipped_pddl_is_current(path) -> None:  # type: ignore[no-untyped-def]
    """Tests that the shipped domain.pddl and problem.pddl are byte-identical to a fresh lifted export (run `make pddl` after changing the exporter)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # max -> sum, said at export time
        task = build_lifted(load_instance(path))
        domain, problem = task.domain, task.problem
    folder = DOMAINS / "pddl" / "tiny" / path.stem
    assert (folder / "domain.pddl").read_text() == domain
    assert (folder / "problem.pddl").read_text() == problem
