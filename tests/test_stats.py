"""Tests of the typed statistics (mocct_smt/stats.py): a mapping of the fields that are set, with SPEC Section 5's names."""

from __future__ import annotations

import json

import pytest

from mocct_smt import Instance, solve
from mocct_smt.plan import result_to_json
from mocct_smt.stats import Stats, with_stats

from .engines.test_options import NO_GOAL


def test_stats_are_a_mapping_of_the_fields_that_are_set() -> None:
    """Tests that unset (None) fields are absent, set ones read as in a dict, and equality is a dict's."""
    stats = Stats(time_s=0.5, stopped="time limit")
    assert dict(stats) == {"time_s": 0.5, "stopped": "time limit"}
    assert stats == {"time_s": 0.5, "stopped": "time limit"}
    assert "proof" not in stats and stats.get("proof") is None and len(stats) == 2
    stats["proof"] = "no goal state"
    assert stats.proof == "no goal state" and list(stats) == ["time_s", "stopped", "proof"]
    del stats["stopped"]
    assert "stopped" not in stats and stats.stopped is None
    with pytest.raises(KeyError):
        del stats["stopped"]


def test_a_misspelt_statistic_is_refused() -> None:
    """Tests that writing a field the family does not declare is a KeyError naming it, and reading one is absent."""
    stats = Stats(time_s=1.0)
    with pytest.raises(KeyError, match="Stats has no statistic 'time'"):
        stats["time"] = 2.0
    with pytest.raises(KeyError):
        stats["time"]  # noqa: B018 (the lookup is the test)
    assert "time" not in stats


def test_updated_copies_and_keeps_the_family() -> None:
    """Tests that updated() leaves the original as it was, and with_stats() works on typed stats and plain dicts."""
    stats = Stats(time_s=1.0)
    other = stats.updated(stopped="gap")
    assert type(other) is Stats and other == {"time_s": 1.0, "stopped": "gap"} and stats == {"time_s": 1.0}
    assert with_stats({"time_s": 1.0, "tier": 2}, stopped="gap") == {"time_s": 1.0, "tier": 2, "stopped": "gap"}
    assert isinstance(with_stats(stats, signal="SIGTERM"), Stats)


def test_a_results_typed_stats_write_as_a_json_mapping() -> None:
    """Tests that the JSON plan of an engine's result (typed stats) has its stats as a JSON object of the set fields."""
    inst = Instance.from_dict(NO_GOAL)
    result = solve(inst, "exact")
    assert isinstance(result.stats, Stats)
    doc = json.loads(json.dumps(result_to_json(inst, result)))
    assert doc["stats"] == dict(result.stats) and doc["stats"]["proof"] == "no goal state"


#: The statistics family each engine reports (mocct_smt/stats.py's blocks).
FAMILY = {
    "exact": "SearchStats",
    "astar": "SearchStats",
    "basic": "PaperStats",
    "ons": "PaperStats",
    "lns": "LnsStats",
    "trips": "TripsStats",
    "auto": "AutoStats",
    "smt": "SmtStats",
    "pddl:symk-opt": "PddlStats",
    "pddl:fast-downward": "PddlStats",
    "pddl:fast-downward-opt": "PddlStats",
    "pddl:enhsp": "PddlStats",
}


@pytest.mark.parametrize("engine", sorted(FAMILY))
def test_every_engine_reports_its_typed_family(engine: str) -> None:
    """Tests that each registered engine's result on a tiny instance carries its family's typed statistics, with a
    time, and that the result's JSON has the same fields."""
    from pathlib import Path

    from mocct_smt import load_instance
    from mocct_smt.engines import engine_names

    assert set(FAMILY) == set(engine_names())
    inst = load_instance(Path(__file__).resolve().parent.parent / "domains" / "tiny" / "one-solo.yaml")
    got = solve(inst, engine, time_limit=120)
    assert type(got.stats).__name__ == FAMILY[engine]
    assert got.stats.get("time_s") is not None
    assert set(json.loads(json.dumps(result_to_json(inst, got)))["stats"]) == set(got.stats)


def _families() -> list[type[Stats]]:
    """Every statistics class of mocct_smt/stats.py: the base and each family."""
    import mocct_smt.stats as module

    return [c for c in vars(module).values() if isinstance(c, type) and issubclass(c, Stats) and not c.__name__.startswith("_")]


@pytest.mark.parametrize("family", _families(), ids=lambda c: c.__name__)
def test_of_types_a_plain_mapping_as_it_reads(family: type[Stats]) -> None:
    """Tests, for every family and every one of its fields, that ``family.of`` of the plain mapping of a typed value
    reads back the same fields in the same (JSON) order, the attribute typed; a typed value is kept as it is (auto's
    is copied: auto sets its own fields on the copy of a child's)."""
    typed = family()
    for k, name in enumerate(family.field_names()):
        typed[name] = k + 1  # a distinct value per field, every field set
    back = family.of(dict(typed))
    assert list(back.items()) == list(typed.items()) and type(back) is family
    assert back.time_s == typed.time_s == family.field_names().index("time_s") + 1
    assert (family.of(typed) is typed) is (family.__name__ != "AutoStats")


def test_a_result_types_a_plain_mapping_and_refuses_an_unknown_name() -> None:
    """Tests that SolveResult's stats given as a plain mapping become Stats (its shared fields typed attributes), and
    a name no field declares is a KeyError naming it, at the boundary instead of a silent new field."""
    from mocct_smt.plan import SolveResult, Status

    res = SolveResult(Status.UNKNOWN, None, None, None, "x", 1, {"stopped": "memory limit", "time_s": 2.0})
    assert isinstance(res.stats, Stats) and res.stats.stopped == "memory limit" and res.stats.time_s == 2.0
    assert isinstance(SolveResult(Status.UNKNOWN, None, None, None, "x", 1).stats, Stats)
    with pytest.raises(KeyError, match="Stats has no statistic 'stoped'"):
        SolveResult(Status.UNKNOWN, None, None, None, "x", 1, {"stoped": "gap"})


def test_of_family_narrows_to_the_engines_family_or_says_it_is_another() -> None:
    """Tests that of_family gives the stats themselves as their family (its fields typed), and a TypeError naming both
    families for another."""
    from mocct_smt.stats import PaperStats, SearchStats

    search = SearchStats(expanded=3)
    assert search.of_family(SearchStats) is search and search.of_family(Stats) is search
    with pytest.raises(TypeError, match="SearchStats statistics are not PaperStats"):
        search.of_family(PaperStats)
