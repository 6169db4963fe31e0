"""Tests of the deterministic PDDL names."""

from __future__ import annotations

from mocct_smt import Instance
from mocct_smt.pddl import build_task
from mocct_smt.pddl.names import pddl_name


def test_name_form() -> None:
    """Tests that a name is the kind letter, the index and the lower-cased, sanitised id."""
    assert pddl_name("s", 4, "G_1") == "s4-g-1"
    assert pddl_name("r", 0, "r1") == "r0-r1"


def test_ids_differing_only_in_case_get_distinct_names_and_map_back() -> None:
    """Tests that ids equal up to case (one PDDL name) stay apart and map back both ways."""
    inst = Instance.from_dict(
        {
            "goals": [{"id": "G", "at": [0, 0]}],
            "robots": [{"id": "R_a", "at": "G"}],
            "objects": [{"id": "g", "at": [10, 0]}, {"id": "o_1", "at": [0, 10]}],
            "goal": "forall o. at(o, G)",
        }
    )
    task = build_task(inst)
    names = task.names
    sites = [names.name("site", i) for i in range(inst.n_sites)]
    assert len(set(sites)) == inst.n_sites
    for i in range(inst.n_sites):
        assert names.element(sites[i]) == ("site", i)
        assert names.element(sites[i].upper()) == ("site", i)
    assert names.name("robot", 0) == "r0-r-a"
    assert names.name("object", 1) == "o1-o-1"
