"""Tests of the typed engine options and the registry's capabilities, over every registered engine."""

from __future__ import annotations

import dataclasses
import enum
import typing
from pathlib import Path

import pytest

from mocct_smt import Instance, solve
from mocct_smt.engines import (
    ENGINE_SPECS,
    NEVER_OPTIMAL,
    NEVER_PROVE,
    Options,
    engine_names,
    engine_options,
    engine_spec,
)
from mocct_smt.engines.smt import Bounds, WarmStart
from mocct_smt.errors import EngineOptionError, UsageError

ROOT = Path(__file__).resolve().parents[2]
ONE_SOLO = ROOT / "domains" / "tiny" / "one-solo.yaml"

#: a goal no state satisfies: api.solve answers at once, without running the engine
NO_GOAL = {
    "goals": [{"id": "G1", "at": [0, 0]}, {"id": "G2", "at": [10, 0]}],
    "robots": [{"id": "r1", "at": "G1"}],
    "objects": [{"id": "o1", "at": [30, 40]}],
    "goal": "at(o1, G1) and at(o1, G2)",
}


def _fields(name: str) -> list[tuple[str, typing.Any]]:
    cls = engine_spec(name).options_class()
    hints = typing.get_type_hints(cls)
    return [(f.name, hints[f.name]) for f in dataclasses.fields(cls)]


@pytest.mark.parametrize("name", engine_names())
def test_every_engine_has_an_options_class_whose_defaults_parse(name: str) -> None:
    """Tests that each engine's options class is an Options subclass, names its engine, and parses nothing to its defaults."""
    cls = engine_spec(name).options_class()
    assert issubclass(cls, Options)
    assert cls.engine == name or (name.startswith("pddl:") and cls.engine == "pddl:PLANNER")
    assert engine_options(name, {}) == cls()
    assert cls().changed() == {}


@pytest.mark.parametrize("name", engine_names())
def test_an_unknown_option_is_a_usage_error_before_any_work(name: str) -> None:
    """Tests that every engine refuses a misspelt option through the API, naming engine and option, even where no engine would run."""
    for inst in (Instance.from_dict(NO_GOAL), None):
        target = inst if inst is not None else _one_solo()
        with pytest.raises(EngineOptionError, match=r"engine '[^']+' has no option 'no_such_option'"):
            solve(target, name, time_limit=5, no_such_option=1)


def _one_solo() -> Instance:
    from mocct_smt import load_instance

    return load_instance(ONE_SOLO)


def _wrong_values(hint: typing.Any) -> list[typing.Any]:
    """Values of the wrong kind for a field of type ``hint`` (none for ``Any``)."""
    if hint is typing.Any:
        return []
    arms = set(typing.get_args(hint)) or {hint}
    wrong: list[typing.Any] = []
    if not arms & {str}:
        wrong.append("maybe")
    if not arms & {bool, str}:
        wrong.append(True)
    if not arms & {int, float, str}:
        wrong.append(3)
    return wrong


CASES = [
    (name, field, hint) for name in engine_names() for field, hint in _fields(name) if _wrong_values(hint)
]


@pytest.mark.parametrize(("name", "field", "hint"), CASES, ids=[f"{n}.{f}" for n, f, _ in CASES])
def test_a_value_of_the_wrong_kind_is_a_usage_error_naming_the_option(name: str, field: str, hint: typing.Any) -> None:
    """Tests, for every typed option of every engine, that a value of another kind is refused with the option's name."""
    for value in _wrong_values(hint):
        with pytest.raises(EngineOptionError, match=rf"option {field} must be .*, not {value!r}"):
            engine_options(name, {field: value})


def test_options_are_read_from_command_line_text() -> None:
    """Tests the text a CSV cell or a command line gives: booleans, numbers, none and comma-separated lists."""
    smt = engine_options("smt", {"symmetry": "false", "scale": "10", "upper_bound": "none", "bounds": "static"})
    assert (smt.symmetry, smt.scale, smt.upper_bound, smt.bounds) == (False, 10, None, Bounds.STATIC)  # type: ignore[attr-defined]
    assert engine_options("smt", {"warm_start": "OFF"}).warm_start is WarmStart.OFF  # type: ignore[attr-defined]
    assert engine_options("smt", {"bounds": Bounds.BOTH}).bounds is Bounds.BOTH  # type: ignore[attr-defined]
    auto = engine_options("auto", {"race": "astar, smt", "quick": "0.5", "cores": 1})
    assert (auto.race, auto.quick, auto.cores) == (("astar", "smt"), 0.5, 1)  # type: ignore[attr-defined]
    assert engine_options("lns", {"max_iterations": 4.0}).max_iterations == 4  # type: ignore[attr-defined]
    with pytest.raises(EngineOptionError, match=r"option max_iterations must be a whole number or none, not 4.5"):
        engine_options("lns", {"max_iterations": 4.5})


@pytest.mark.parametrize(
    ("name", "values", "message"),
    [
        ("smt", {"bounds": "linear"}, "engine 'smt': option bounds must be one of propagator, static, both, none, not 'linear'"),
        ("smt", {"bounds": True}, "engine 'smt': option bounds must be one of propagator, static, both, none, not True"),
        ("smt", {"warm_start": "maybe"}, "engine 'smt': option warm_start must be one of auto, on, off, not 'maybe'"),
        ("smt", {"scale": 0}, "engine 'smt': option scale must be a whole number >= 1, not 0"),
        ("auto", {"race": "astar,smtt"}, "engine 'auto': option race must be a list of "),
        ("auto", {"cores": 0}, "engine 'auto': option cores must be a whole number >= 1, not 0"),
        ("ons", {"heuristic": "bundles"}, "engine 'ons': option heuristic must be 'sites' or 'objects', not 'bundles'"),
        ("basic", {"step_budget": 0}, "engine 'basic': option step_budget must be a whole number >= 1, not 0"),
        ("lns", {"max_iterations": 0}, "engine 'lns': option max_iterations must be a whole number >= 1 or none, not 0"),
        ("lns", {"seeds": 1}, "engine 'lns' has no option 'seeds'; did you mean 'seed'? (its options: initial, max_iterations, seed)"),
        ("pddl:enhsp", {"timeout": 1}, "engine 'pddl:PLANNER' has no option 'timeout' (its options: none)"),
    ],
)
def test_each_engines_own_rules_give_one_line_naming_the_rule(name: str, values: dict[str, object], message: str) -> None:
    """Tests the rules beyond the types (ranges, names), each a usage error (exit code 2 on the command line) with one exact line."""
    with pytest.raises(EngineOptionError) as info:
        engine_options(name, values)
    assert str(info.value).startswith(message) and "\n" not in str(info.value)
    assert isinstance(info.value, UsageError) and isinstance(info.value, ValueError)


def test_capabilities_say_what_each_engine_promises() -> None:
    """Tests the registry's capabilities against what the engines do (SPEC Section 6), and the tuples derived from them."""
    caps = {name: spec.capabilities for name, spec in ENGINE_SPECS.items()}
    provers = {"auto", "exact", "smt", "astar", "pddl:symk-opt", "pddl:fast-downward-opt"}
    assert {n for n, c in caps.items() if c.proves_optimality} == provers
    assert set(NEVER_PROVE) == set(engine_names()) - provers
    # lns and trips say optimal when their plan meets their bound
    assert set(NEVER_OPTIMAL) == set(NEVER_PROVE) - {"lns", "trips"}
    assert {n for n, c in caps.items() if c.randomised} == {"auto", "lns", "trips"}
    assert {n for n, c in caps.items() if c.warm_start} == {"auto", "lns", "trips"}
    for name, c in caps.items():
        assert not c.proves_optimality or (c.reports_optimal and c.proves_infeasibility), name


def _enum_fields() -> list[tuple[str, str, type[enum.Enum]]]:
    """Every option of every engine whose type is an enum (or an optional one)."""
    out = []
    for name in engine_names():
        cls = engine_spec(name).options_class()
        for field, hint in typing.get_type_hints(cls).items():
            arms = [a for a in (typing.get_args(hint) or (hint,)) if a is not type(None)]
            for arm in arms:
                if isinstance(arm, type) and issubclass(arm, enum.Enum):
                    out.append((name, field, arm))
    return out


def test_some_options_are_enums() -> None:
    """Tests that the class below is not empty: smt's bounds and warm_start are enums."""
    assert {(n, f) for n, f, _ in _enum_fields()} >= {("smt", "bounds"), ("smt", "warm_start")}


@pytest.mark.parametrize(("name", "field", "kind"), _enum_fields())
def test_every_enum_option_reads_its_values_and_names_its_choices(name: str, field: str, kind: type[enum.Enum]) -> None:
    """Tests, for every enum-typed option of every engine, that each member is read from itself and from its text
    value in any case, and that any other text is one usage error naming the option and listing every choice."""
    for member in kind:
        assert getattr(engine_options(name, {field: member}), field) is member
        assert getattr(engine_options(name, {field: str(member.value).upper()}), field) is member
    choices = ", ".join(str(m.value) for m in kind)
    with pytest.raises(EngineOptionError) as info:
        engine_options(name, {field: "no-such-choice"})
    assert str(info.value) == f"engine '{name}': option {field} must be one of {choices}, not 'no-such-choice'"
