"""Tests of instance loading and validation (SPEC Section 1)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mocct_smt.errors import InstanceError
from mocct_smt.loader import load_instance
from mocct_smt.model import Combine, Instance, Mode, hull_perimeter

from .conftest import BAD, DOMAINS, SPEC_EXAMPLES

# Each broken fixture with the field and the message it must give.
BROKEN = {
    "duplicate-id.yaml": (5, "objects[1].id", "duplicate id 'o1' (already used in objects)"),
    "negative-mass.yaml": (5, "objects[1].mass", "must be > 0, got -1"),
    "unknown-pair-robot.yaml": (3, "pairs[0]", "unknown robot 'r3'; did you mean 'r1'?"),
    "pair-only-unpaired.yaml": (
        4,
        "pairs",
        "robot r3 is in no pair; in pair-only mode every robot starts in exactly one pair",
    ),
    "unreachable-site.yaml": (
        5,
        "distances.sites",
        "site 'o2' is unreachable: it is missing from distances.sites, so no travel cost "
        "reaches it (list every object and goal site once)",
    ),
    "skim-without-coordinates.yaml": (
        1,
        "skim_radius",
        "skimming (gathering more than one site) needs coordinates; give the sites 'at' "
        "coordinates or set skim_radius: 0",
    ),
    "malformed.yaml": (3, "", "malformed YAML: expected ',' or ']', but got a value"),
    "unknown-tag.yaml": (4, "goal", "unknown tag 'pnk'; did you mean 'pink'?"),
    "goal-not-a-string.yaml": (5, "goal", "must be a formula in a string (SPEC Section 4), got 5"),
    "duplicate-key.yaml": (6, "combine", "given twice (lines 3 and 6)"),
}


@pytest.mark.parametrize("name", sorted(BROKEN))
def test_broken_fixture_message(name: str) -> None:
    """Tests that each broken instance file is refused with its own field, line and message."""
    line, field, message = BROKEN[name]
    with pytest.raises(InstanceError) as info:
        load_instance(BAD / name)
    err = info.value
    assert err.field == field
    assert err.line == line
    if name == "unknown-tag.yaml":
        assert message in err.message
    else:
        assert err.message == message


def test_missing_file() -> None:
    """Tests that a missing file is one clear error, not a traceback."""
    with pytest.raises(InstanceError, match="no such file"):
        load_instance(BAD / "does-not-exist.yaml")


def test_defaults() -> None:
    """Tests the defaults of SPEC Section 1: mode, combine, horizon, L, C1, C2, costs."""
    inst = Instance.from_dict(
        {
            "goals": [{"id": "G1", "at": [0, 0]}],
            "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": [5, 5], "tail_length": 70}],
            "objects": [{"id": "o1", "at": [3, 4]}, {"id": "o2", "at": [6, 8]}],
            "goal": "forall o. at(o, G1)",
        },
        name="defaults",
    )
    assert inst.name == "defaults"
    assert inst.mode is Mode.BOTH and inst.combine is Combine.MAX
    assert inst.horizon == 2 and inst.horizon_auto
    assert inst.pair_capacity == 3 and inst.robots[0].solo_capacity == 1
    assert inst.robots[0].tail_length == 100 and inst.robots[1].tail_length == 70
    assert inst.reach(0, 1) == 70
    assert inst.costs.hook == inst.costs.dock == inst.costs.split == 0
    # sites: objects, goals, then the robot start site given by coordinates
    assert inst.site_ids == ("o1", "o2", "G1", "r2")
    assert inst.dist[0][2] == 5.0
    assert inst.initial_partner == (0, 1)


def test_distance_closure_and_missing_edges() -> None:
    """Tests that a distances matrix is closed under shortest paths and null edges are routed around."""
    inst = load_instance(SPEC_EXAMPLES / "ex10-roads.yaml")
    g, o1, o2 = (inst.site_index[s] for s in ("G1", "o1", "o2"))
    assert inst.dist[g][o2] == 17.0
    assert inst.dist[o2][g] == 17.0
    assert not inst.can_skim


def test_disconnected_sites_are_immobile() -> None:
    """Tests that sites joined by no path get infinite distance (an immobile object, paper 7.1)."""
    inst = Instance.from_dict(
        {
            "mode": "single-only",
            "goals": [{"id": "G1"}],
            "robots": [{"id": "r1", "at": "G1"}],
            "objects": [{"id": "o1"}, {"id": "o2"}],
            "distances": {"sites": ["G1", "o1", "o2"], "matrix": [[0, 5, None], [5, 0, None], [None, None, 0]]},
            "goal": "at(o1, G1)",
        }
    )
    assert math.isinf(inst.dist[inst.site_index["G1"]][inst.site_index["o2"]])


def test_pair_only_pairs_in_file_order() -> None:
    """Tests that pair-only without 'pairs' pairs robots first with second, third with fourth."""
    inst = Instance.from_dict(
        {
            "mode": "pair-only",
            "goals": [{"id": "G1", "at": [0, 0]}],
            "robots": [{"id": f"r{i}", "at": "G1"} for i in range(1, 5)],
            "objects": [{"id": "o1", "at": [1, 1]}],
            "goal": "at(o1, G1)",
        }
    )
    assert inst.initial_partner == (1, 0, 3, 2)


def test_override_to_pair_only_pairs_solo_robots() -> None:
    """Tests that --mode pair-only on a file without pairs pairs robots in file order."""
    inst = load_instance(SPEC_EXAMPLES / "ex05-single-only.yaml", mode="pair-only")
    assert inst.mode is Mode.PAIR_ONLY and inst.initial_partner == (1, 0)


@pytest.mark.parametrize(
    ("patch", "field", "message"),
    [
        ({"mode": "solo"}, "mode", "must be one of both | single-only | pair-only, got 'solo'"),
        ({"combine": "min"}, "combine", "must be one of max | sum, got 'min'"),
        ({"horizon": 0}, "horizon", "must be 'auto' or a positive integer, got 0"),
        ({"tail_length": -5}, "tail_length", "must be >= 0, got -5"),
        ({"capacity": {"solo": 1, "duo": 2}}, "capacity.duo", "unknown field (solo | pair)"),
        ({"goal": "forall o. at(o, G9)"}, "goal", "unknown site 'G9'"),
        ({"colour": "red"}, "colour", "unknown field"),
        ({"pairs": [["r1", "r2"]]}, "pairs", "robots r1 and r2 are docked at the start but do not share a position"),
    ],
)
def test_rule_messages(patch: dict, field: str, message: str) -> None:
    """Tests that each broken rule names its field and states the rule."""
    data = {
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": [9, 9]}],
        "objects": [{"id": "o1", "at": [3, 4]}],
        "goal": "forall o. at(o, G1)",
    }
    data.update(patch)
    with pytest.raises(InstanceError) as info:
        Instance.from_dict(data, source="t.yaml")
    assert info.value.field == field
    assert message in info.value.message


def test_hull_perimeter_degenerate_and_interior() -> None:
    """Tests the hull perimeter: one point, two points (twice the distance), collinear, interior points."""
    assert hull_perimeter([(1, 1)]) == 0
    assert hull_perimeter([(0, 0), (3, 4)]) == 10
    assert hull_perimeter([(0, 0), (1, 0), (2, 0)]) == 4
    assert hull_perimeter([(0, 0), (4, 0), (4, 3), (0, 3), (2, 1)]) == 14


@pytest.mark.parametrize("path", sorted(DOMAINS.rglob("*.yaml")), ids=lambda p: p.name)
def test_shipped_domains_load(path) -> None:
    """Tests that every instance shipped in domains/ loads."""
    inst = load_instance(path)
    assert inst.n_objects >= 1


def test_json_with_tabs_and_its_duplicate_keys(tmp_path: Path) -> None:
    """Tests that a tab-indented JSON instance (which YAML refuses) loads as JSON, and that a key given twice there is refused too."""
    body = '{\n\t"goals": [{"id": "G1", "at": [0, 0]}],\n\t"robots": [{"id": "r1", "at": "G1"}],\n\t"objects": [{"id": "o1", "at": [10, 0]}],\n\t"goal": "forall o. at(o, G1)"%s\n}\n'
    good = tmp_path / "tabs.json"
    good.write_text(body % "")
    assert load_instance(good).n_sites == 2
    bad = tmp_path / "dup.json"
    bad.write_text(body % ',\n\t"goal": "num(G1) == 1"')
    with pytest.raises(InstanceError, match="goal: given twice"):
        load_instance(bad)


def test_recursive_alias_is_one_error(tmp_path: Path) -> None:
    """Tests that a YAML alias that contains itself is a one-line error, not a RecursionError."""
    path = tmp_path / "rec.yaml"
    path.write_text("objects: &a [*a]\n")
    with pytest.raises(InstanceError, match="malformed YAML: an alias refers to itself"):
        load_instance(path)
