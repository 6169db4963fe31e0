"""Tests of the instance reader on hostile and unusual input (issue 10, items 5, 7, 8, 11-15).

Through the command line where the issue speaks of it: exit code 1 (2 for a
command-line option), one line on stderr, nothing written.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt.api import solve
from mocct_smt.cli import main
from mocct_smt.errors import InstanceError, MocctError
from mocct_smt.goals import GoalError, GoalVocabulary, parse_goal
from mocct_smt.goals.suggest import closest_name, edit_distance
from mocct_smt.limits import (
    MAX_LENGTH,
    MAX_NESTING,
    MAX_OBJECTS,
    MAX_ROBOTS,
    MAX_SITES,
    MAX_SMT_HORIZON,
)
from mocct_smt.loader import load_instance, read_instance_text
from mocct_smt.model import Instance

from .conftest import SPEC_EXAMPLES

BASE = """\
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: [5, 5]}, {id: r2, at: G1}]
objects:
  - {id: o1, at: [10, 0], mass: 1}
  - {id: o2, at: [20, 0], mass: 1}
goal: forall o. at(o, G1)
"""


def cli_refuses(args: list[str], capsys: pytest.CaptureFixture[str], code: int = 1) -> str:
    """Run the CLI; it must exit with ``code`` and one line on stderr (argparse adds its usage for code 2)."""
    try:
        got = main(args)
    except SystemExit as exc:  # argparse's usage errors
        got = int(exc.code or 0)
    out, err = capsys.readouterr()
    assert got == code, err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.startswith("mocct-smt")]
    assert len(lines) == 1, err
    return lines[0]


def write(tmp_path: Path, text: str, name: str = "inst.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# ---------------------------------------------------------------------- item 5: overflow


def test_overflowing_coordinates_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a coordinate whose path lengths could overflow (1e308) is refused at load time, naming file, field, line and limit, and nothing is written (issue 10 item 5)."""
    inst = write(tmp_path, BASE.replace("at: [10, 0]", "at: [1.0e+308, 1.0e+308]"))
    plan = tmp_path / "plan.json"
    line = cli_refuses(["solve", str(inst), "--engine", "smt", "--time-limit", "10", "-o", str(plan)], capsys)
    assert line == (
        f"mocct-smt: {inst}:4: objects[0].at: coordinate 1.0E+308 is out of range (at most 1e+15 "
        "in absolute value, so that no path length can overflow)"
    )
    assert not plan.exists()


def test_overflowing_distances_are_refused(tmp_path: Path) -> None:
    """Tests that a travel cost, tail length or overhead beyond the limit is refused with its field."""
    text = (
        "goals: [{id: G1}]\nrobots: [{id: r1, at: G1}]\nobjects: [{id: o1}]\n"
        "distances: {sites: [G1, o1], matrix: [[0, 1.0e+300], [1, 0]]}\ngoal: at(o1, G1)\n"
    )
    with pytest.raises(MocctError, match=r"distances.matrix\[0\]: is out of range: 1.0E\+300 exceeds the limit 1e\+15"):
        load_instance(write(tmp_path, text))
    with pytest.raises(MocctError, match=r"costs.hook: is out of range"):
        load_instance(write(tmp_path, BASE + "costs: {hook: 1.0e+200}\n"))


def test_largest_allowed_coordinates_solve_without_overflow(tmp_path: Path) -> None:
    """Tests that coordinates at the limit solve in every engine that can, smt included, with no OverflowError and equal optima."""
    big = MAX_LENGTH // 2
    inst = load_instance(write(tmp_path, BASE.replace("at: [10, 0]", f"at: [{big}, 0]").replace("at: [20, 0]", f"at: [-{big}, 0]")))
    ref = solve(inst, "exact", time_limit=60)
    assert ref.status.value == "optimal"
    for engine in ("astar", "smt"):
        got = solve(inst, engine, time_limit=60)
        assert got.status.value == "optimal"
        assert got.cost == pytest.approx(ref.cost, rel=1e-6)


def test_generate_refuses_overflowing_sides(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """Tests that generate --side 1e308 is a usage error stating the limit, and writes nothing."""
    out = tmp_path / "g.yaml"
    line = cli_refuses(["generate", "--objects", "2", "--side", "1e308", "-o", str(out)], capsys, code=2)
    assert line == "mocct-smt generate: error: argument --side: must be at most 1e+15, got '1e308'" or line.endswith(
        "argument --side: must be at most 1e+15, got '1e308'"
    )
    assert not out.exists()


# ---------------------------------------------------------------------- item 7: tracebacks


def test_huge_integer_in_a_goal_is_one_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a 5000-digit integer in a goal is refused in one line with the limit, exit 1 (issue 10 item 7)."""
    inst = write(tmp_path, BASE.replace("goal: forall o. at(o, G1)", f'goal: "num(G1) >= 1{"0" * 5000}"'))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line == (
        f"mocct-smt: {inst}:6: goal: line 1, column 12: integer of 5001 digits is out of range (at most 30 digits)"
    )


def test_huge_integer_mass_is_one_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a 5000-digit mass (Python's int() refuses 4300) is refused in one line, exit 1."""
    inst = write(tmp_path, BASE.replace("mass: 1}", f"mass: 1{'0' * 5000}}}", 1))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line == (
        f"mocct-smt: {inst}:4: objects[0].mass: is out of range: a number of 5001 digits "
        "(at most 1e+15 in absolute value)"
    )


def test_400_digit_coordinate_is_one_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a 400-digit coordinate (float() overflows) is refused in one line, exit 1."""
    inst = write(tmp_path, BASE.replace("at: [10, 0]", f"at: [1{'0' * 400}, 0]"))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line.startswith(f"mocct-smt: {inst}:4: objects[0].at: coordinate ")
    assert "out of range (at most 1e+15" in line


@pytest.mark.parametrize(
    ("name", "text", "kind"),
    [
        ("deep.yaml", "[" * 100_000 + "]" * 100_000, "YAML"),
        ("deep.json", '{"a": ' * 100_000 + "1" + "}" * 100_000, "JSON"),
        ("deep-block.yaml", "".join("  " * i + "- \n" for i in range(2000)), "YAML"),
        ("tabs.json", '{\t"goals":' + "[" * 100_000 + "]" * 100_000 + "}", "JSON"),
    ],
)
def test_deep_nesting_is_one_error(
    name: str, text: str, kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an instance nested 100 000 deep (YAML or JSON) is one line, exit 1, not a RecursionError."""
    inst = write(tmp_path, text, name)
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line.startswith(f"mocct-smt: {inst}")
    assert line.endswith(f"malformed {kind}: nested more than {MAX_NESTING} levels deep, or an alias refers to itself")


def test_alias_bomb_is_read_in_linear_time(tmp_path: Path) -> None:
    """Tests that aliases sharing nodes (a 'billion laughs' file) are walked once each, then refused by the rules."""
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    with pytest.raises(MocctError, match="unknown field"):
        load_instance(write(tmp_path, "\n".join(lines) + "\n"))


# ---------------------------------------------------------------------- item 8: sizes


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--objects", "100000000000"], f"argument --objects: must be a whole number from 1 to {MAX_OBJECTS}, got '100000000000'"),
        (["--objects", "2", "--robots", "1e11"], f"argument --robots: must be a whole number from 1 to {MAX_ROBOTS}, got '1e11'"),
        (["--objects", "2", "--goals", "0"], f"argument --goals: must be a whole number from 1 to {MAX_OBJECTS}, got '0'"),
    ],
)
def test_generate_refuses_unbuildable_sizes(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Tests that generate refuses sizes it cannot build, stating the limit, and writes nothing (issue 10 item 8)."""
    out = tmp_path / "g.yaml"
    line = cli_refuses(["generate", *args, "-o", str(out)], capsys, code=2)
    assert line.endswith(message)
    assert not out.exists()


def test_too_many_sites_are_refused_before_the_distance_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an instance with more sites than MAX_SITES is refused in one line, before its n² distance table is built."""
    n = MAX_SITES + 1
    objects = "".join(f"  - {{id: o{i}, at: [{i}, 0]}}\n" for i in range(n))
    inst = write(tmp_path, "goals: [{id: G1, at: [0, 0]}]\nrobots: [{id: r1, at: G1}]\nobjects:\n" + objects + "goal: at(o1, G1)\n")
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line == (
        f"mocct-smt: {inst}:3: objects: the instance has {n + 1} sites (objects, goals, robot starts), more "
        f"than the limit {MAX_SITES}: its distance table of {n + 1}² entries cannot be built"
    )


def test_export_smt_refuses_a_huge_horizon(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that export-smt refuses horizon 100000000000 in one line stating the limit, and writes nothing (issue 10 item 8)."""
    inst = write(tmp_path, "horizon: 100000000000\n" + BASE)
    out = tmp_path / "x.smt2"
    line = cli_refuses(["export-smt", str(inst), "-o", str(out)], capsys)
    assert line == (
        f"mocct-smt: {inst}: horizon: the SMT-LIB export unrolls at most {MAX_SMT_HORIZON} steps, "
        "got 100000000000 (give a smaller horizon, or --horizon)"
    )
    assert not out.exists()


# ---------------------------------------------------------------------- items 11-15


@pytest.mark.parametrize(
    ("goal", "message"),
    [
        ("num(G2) == 0", "unknown site 'G2'; did you mean 'G1'?"),
        ("at(o3, G1)", "unknown object 'o3'; did you mean 'o1'?"),
    ],
)
def test_two_character_names_get_a_suggestion(
    goal: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that unknown two-character names get the closest name by edit distance (issue 10 item 11)."""
    inst = write(tmp_path, BASE.replace("forall o. at(o, G1)", f'"{goal}"'))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line.endswith(message)


def test_instance_names_get_edit_distance_suggestions(tmp_path: Path) -> None:
    """Tests that an unknown robot start site of two characters in the instance also gets a suggestion."""
    with pytest.raises(MocctError, match=r"robots\[1\].at: unknown site 'G2'; did you mean 'G1'\?"):
        load_instance(write(tmp_path, BASE.replace("at: G1}", "at: G2}")))


def test_edit_distance_and_closest_name() -> None:
    """Tests the edit distance and its suggestion rule: distance at most 2 and at most half the name, ties to the longer shared prefix."""
    assert edit_distance("kitten", "sitting") == 3
    assert edit_distance("G2", "G1") == 1
    assert edit_distance("", "ab") == 2
    assert closest_name("G2", ["o1", "o2", "G1"]) == "G1"
    assert closest_name("x", ["G1", "o1"]) is None
    assert closest_name("zz", ["G1", "o1"]) is None
    assert closest_name("box", ["o1", "G1"]) is None
    assert closest_name("g1", ["o1", "G1"]) == "G1"  # case decides the tie
    assert closest_name("pnk", ["yellow", "pink"]) == "pink"
    assert closest_name("pinkk", ["pink", "yellow"]) == "pink"


def test_robot_start_site_in_a_goal_is_explained(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that num(r1) naming a robot's start site says that goals name object and goal sites (issue 10 item 12)."""
    inst = write(tmp_path, BASE.replace("forall o. at(o, G1)", '"num(r1) == 0"'))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line == (
        f"mocct-smt: {inst}:6: goal: line 1, column 5: 'r1' is a robot start site; goals name object "
        "and goal sites (bundles never rest on a robot's start site)"
    )


@pytest.mark.parametrize(
    ("goal", "column", "message"),
    [
        # r2 starts on G1 (a site given by id): it has no start site of its own
        ("num(r2) == 0", 5, "'r2' is a robot, not a site; goals name object and goal sites "
         "(this robot starts on a site given by id)"),
        ("at(r1, G1)", 4, "'r1' is a robot; goals speak of objects (at(OBJECT, SITE)) and of sites, not robots"),
        ("count(o. at(r2, G1)) >= 1", 13,
         "'r2' is a robot; goals speak of objects (at(OBJECT, SITE)) and of sites, not robots"),
    ],
)
def test_a_robot_named_in_a_goal_is_explained(
    goal: str, column: int, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that a robot id where a goal wants an object or a site says it is a robot (no did-you-mean 'o1')."""
    inst = write(tmp_path, BASE.replace("forall o. at(o, G1)", f'"{goal}"'))
    line = cli_refuses(["solve", str(inst)], capsys)
    assert line == f"mocct-smt: {inst}:6: goal: line 1, column {column}: {message}"


def test_single_only_skim_radius_without_coordinates_is_accepted() -> None:
    """Tests that single-only mode accepts skim_radius without coordinates (nobody skims), and still solves (issue 10 item 13)."""
    data = {
        "mode": "single-only",
        "skim_radius": 50,
        "goals": [{"id": "G1"}],
        "robots": [{"id": "r1", "at": "G1"}],
        "objects": [{"id": "o1"}],
        "distances": {"sites": ["G1", "o1"], "matrix": [[0, 10], [10, 0]]},
        "goal": "at(o1, G1)",
    }
    inst = Instance.from_dict(data)
    assert solve(inst, "exact", time_limit=30).cost == pytest.approx(20.0)
    with pytest.raises(MocctError, match="skimming .* needs coordinates"):
        Instance.from_dict({**data, "mode": "both"})
    with pytest.raises(MocctError, match="skimming .* needs coordinates"):
        inst.with_overrides(mode="both")


def test_long_goal_caret_shows_a_window(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a goal error under a long goal shows about 60 characters around the column, not the whole goal (issue 10 item 14)."""
    goal = " & ".join(["at(o1, G1)"] * 30) + " & at(o2 G1) & " + " & ".join(["at(o2, G1)"] * 30)
    inst = write(tmp_path, BASE.replace("forall o. at(o, G1)", f'"{goal}"'))
    code = main(["solve", str(inst)])
    _, err = capsys.readouterr()
    assert code == 1
    head, excerpt, caret = err.rstrip("\n").split("\n")
    column = goal.index("o2 G1") + 4  # the G of G1, where ',' was expected
    assert head.startswith(f"mocct-smt: {inst}:6: goal: line 1, column {column}: ")
    assert excerpt.startswith("  ...") and excerpt.endswith("...")
    assert len(excerpt) <= 2 + 60 + 6
    # the caret stands under the column's character, with its neighbours around it
    k = caret.index("^")
    assert excerpt[k - 3 : k + 2] == goal[column - 4 : column + 1] == "o2 G1"


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1e400", "objects[0].mass: is out of range: 1E+400 exceeds the limit 1e+15 in absolute value"),
        ("'1e400'", "objects[0].mass: must be a number, got '1e400' (a number in quotes is text; write it without quotes)"),
        ("1e-3", None),
    ],
)
def test_yaml_exponent_numbers(value: str, message: str | None, tmp_path: Path) -> None:
    """Tests that 1e400 (a string to YAML 1.1) says it is out of range, a quoted number says it is text, and 1e-3 is read as 0.001 (issue 10 item 15)."""
    path = write(tmp_path, BASE.replace("mass: 1}", f"mass: {value}}}", 1))
    if message is None:
        assert load_instance(path).objects[0].mass == 0.001
        return
    with pytest.raises(MocctError) as info:
        load_instance(path)
    assert str(info.value) == f"{path}:4: {message}"


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1e-999999999", "has more than 30 decimal places, got 1E-999999999"),
        ("0.0000000000000000000000000000001", "has more than 30 decimal places, got 1E-31"),
        ("1e+999999999", "is out of range: 1E+999999999 exceeds the limit 1e+15 in absolute value"),
    ],
)
def test_extreme_exponents_are_refused_without_arithmetic(value: str, message: str, tmp_path: Path) -> None:
    """Tests that a mass with a huge exponent is refused at once (no 10**999999999 is ever built)."""
    path = write(tmp_path, BASE.replace("mass: 1}", f"mass: {value}}}", 1))
    with pytest.raises(MocctError) as info:
        load_instance(path)
    assert str(info.value) == f"{path}:4: objects[0].mass: {message}"
    ok = write(tmp_path, BASE.replace("mass: 1}", "mass: 0.500000000000000000000000000000000000000}", 1), "ok.yaml")
    assert load_instance(ok).mass_units[0] * 2 == load_instance(ok).mass_scale


def test_json_numbers_are_read_exactly(tmp_path: Path) -> None:
    """Tests that JSON read by the JSON reader (tabs) keeps masses as written and refuses NaN."""
    data = {
        "capacity": {"solo": 0.1, "pair": 0.3},
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
        "objects": [{"id": "o1", "at": [10, 0], "mass": 0.1}, {"id": "o2", "at": [10, 0], "mass": 0.2}],
        "horizon": 1,
        "goal": "forall o. at(o, G1)",
    }
    path = write(tmp_path, json.dumps(data, indent="\t"), "inst.json")
    inst = load_instance(path)
    assert inst.mass_units == (1, 2) and inst.pair_capacity_units == 3
    assert solve(inst, "exact", time_limit=30).cost == pytest.approx(20.0)
    path.write_text(json.dumps(data, indent="\t").replace('"mass": 0.1', '"mass": NaN'))
    with pytest.raises(MocctError, match=r"objects\[0\].mass: must be finite, got nan"):
        load_instance(path)


# ---------------------------------------------------------------------- hostile input

_VALID = [p.read_text() for p in sorted(SPEC_EXAMPLES.glob("*.yaml"))]
_HOSTILE_PIECES = [
    "1" * 5000, "1e400", "-1e400", "1e-999999999", "1e+999999999", "1.5e-40", ".inf", ".nan", "0x" + "f" * 80, "1_000", "1:30", "~", "null",
    "[" * 300, "{" * 300, "]", "}", "&a [*a]", "*a", "!!python/object:os.system", "!!binary aGVsbG8=",
    "\u202e", "\u00e9", "\U0001f600", "\x00", "\ufeff", "\t", "'", '"', ": ", "- ", "\n", "#",
    "mass: ", "at: ", "goal: ", "num(", "G1", "o1", "r1",
]


@st.composite
def _hostile_text(draw: st.DrawFn) -> str:
    base = draw(st.sampled_from(_VALID))
    how = draw(st.sampled_from(["truncate", "insert", "replace", "random"]))
    if how == "random":
        return draw(st.text(max_size=300))
    cut = draw(st.integers(min_value=0, max_value=len(base)))
    if how == "truncate":
        return base[:cut]
    piece = draw(st.sampled_from(_HOSTILE_PIECES)) if draw(st.booleans()) else draw(st.text(max_size=20))
    if how == "insert":
        return base[:cut] + piece + base[cut:]
    end = draw(st.integers(min_value=cut, max_value=min(len(base), cut + 20)))
    return base[:cut] + piece + base[end:]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(text=_hostile_text(), suffix=st.sampled_from([".yaml", ".json"]))
def test_hostile_instance_text_ends_in_a_result_or_our_error(text: str, suffix: str, tmp_path_factory: pytest.TempPathFactory) -> None:
    """Tests that truncated, spliced, deeply nested, huge-numbered and odd-unicode instance files end in an Instance or an InstanceError, never another exception."""
    path = tmp_path_factory.mktemp("hostile") / f"x{suffix}"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        inst = load_instance(path)
    except MocctError as exc:
        assert "\n" not in str(exc)
        return
    assert isinstance(inst, Instance)
    # a loaded instance's exact grid is consistent
    assert all(u > 0 for u in inst.mass_units)


@settings(max_examples=200, deadline=None)
@given(text=st.text(max_size=200))
def test_hostile_text_in_the_reader(text: str) -> None:
    """Tests that read_instance_text ends in data with a line for every field, or a one-line InstanceError naming the source, for any text."""
    try:
        _, lines = read_instance_text(text, "<hostile>")
    except InstanceError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("<hostile>")
        return
    assert isinstance(lines, dict)
    assert all(isinstance(field, str) and isinstance(line, int) and line >= 1 for field, line in lines.items())


_GOAL_PIECES = [
    "forall", "exists", "o", ".", "at(", "o1", ",", "G1", ")", "num(", "mass(", "count(", "&", "|", "->",
    "!", "not", "==", "<=", "<", "+", "-", "*", "(", "true", "false", "pink(", "1" * 5000, "99", "0",
    "\u00e9", "\U0001f600", "\x00", " ", "\n", "r1", "G9", "(" * 2000, ")" * 2000,
]
_VOCAB = GoalVocabulary(objects=["o1", "o2"], sites=["o1", "o2", "G1"], tags=["pink"], robot_sites=["r1"])


@settings(max_examples=400, deadline=None)
@given(pieces=st.lists(st.one_of(st.sampled_from(_GOAL_PIECES), st.text(max_size=5)), max_size=30))
def test_hostile_goal_ends_in_a_formula_or_a_goal_error(pieces: list[str]) -> None:
    """Tests that the goal parser ends in a formula or a GoalError on huge numbers, deep nesting and odd unicode."""
    text = " ".join(pieces)
    try:
        parse_goal(text, _VOCAB)
    except GoalError as exc:
        assert exc.short.count("\n") == 0


def test_export_smt_refuses_a_horizon_within_the_step_cap_but_too_large_to_build(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that horizon x actions over MAX_SMT_SIZE is refused at once, stating the limit (the review's 9 x 3 case at 10000 steps)."""
    from mocct_smt.generate import generate_instance
    from mocct_smt.limits import MAX_SMT_SIZE

    inst = tmp_path / "g.yaml"
    inst.write_text(__import__("json").dumps(generate_instance(9, 3, 5)))
    out = tmp_path / "x.smt2"
    line = cli_refuses(["export-smt", str(inst), "--horizon", "10000", "-o", str(out)], capsys)
    assert line.startswith(f"mocct-smt: {inst}: horizon: the SMT-LIB export would write 10000 steps x ")
    assert line.endswith(f"more than its limit {MAX_SMT_SIZE} (give a smaller horizon, or --horizon)")
    assert not out.exists()


# ---------------------------------------------------------------------- issue 23, items 9, 10 and 13


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1_000", "must be a number, got '1_000' (text in YAML 1.2, which mocct-smt follows; write 1000)"),
        ("0b11", "must be a number, got '0b11' (text in YAML 1.2, which mocct-smt follows; write a decimal number)"),
        ("1:30", "must be a number, got '1:30' (text in YAML 1.2, which mocct-smt follows; write a decimal number)"),
        ("'12'", "must be a number, got '12' (a number in quotes is text; write it without quotes)"),
    ],
)
def test_yaml_1_1_numbers_are_text(value: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a mass written as a YAML 1.1-only number (1_000, 0b11, 1:30) is text, as YAML 1.2 says, refused naming the field (issue 23 item 10)."""
    path = write(tmp_path, BASE.replace("mass: 1}", f"mass: {value}}}", 1))
    assert cli_refuses(["solve", str(path)], capsys) == f"mocct-smt: {path}:4: objects[0].mass: {message}"


@pytest.mark.parametrize(("value", "mass"), [("1000", 1000), ("0o17", 15), ("0x1F", 31), ("012", 12), ("+2", 2), ("1e1", 10)])
def test_yaml_1_2_numbers_are_numbers(value: str, mass: int, tmp_path: Path) -> None:
    """Tests that YAML 1.2 core integers (decimal with leading zeros, 0o, 0x) and exponents read as YAML 1.2 says: 012 is twelve, not octal."""
    path = write(tmp_path, BASE.replace("mass: 1}", f"mass: {value}}}", 1).replace("goals:", "capacity: {solo: 100, pair: 300}\ngoals:"))
    assert load_instance(path).objects[0].mass == mass


@pytest.mark.parametrize(
    ("raw", "shown", "char"),
    [("a\\x00b", "a\\x00b", "\\x00"), ("fig\\u202e1", "fig\\u202e1", "\\u202e"), ("x\\ty", "x\\ty", "\\t")],
)
def test_an_unprintable_name_is_refused(
    raw: str, shown: str, char: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an instance name holding NUL, a right-to-left override or a tab is refused at load time, as ids are, escaped in one line (issue 23 item 9)."""
    path = write(tmp_path, f'name: "{raw}"\n' + BASE)
    line = cli_refuses(["solve", str(path)], capsys)
    assert line == (
        f"mocct-smt: {path}:1: name: must be printable text (no control or format character such as NUL or a "
        f"right-to-left override), got '{shown}' with {char}"
    )
    assert line.isprintable()


def test_a_printable_name_with_spaces_and_accents_is_kept(tmp_path: Path) -> None:
    """Tests that a name of printable text (spaces, accents) is accepted as written."""
    path = write(tmp_path, 'name: "Fig. 1, café"\n' + BASE)
    assert load_instance(path).name == "Fig. 1, café"


def test_an_unprintable_file_stem_is_escaped_as_the_name(tmp_path: Path) -> None:
    """Tests that a file without a name whose stem holds an escape character gets the escaped stem as its name, not a refusal."""
    path = write(tmp_path, BASE, "x\x1by.yaml")
    assert load_instance(path).name == "x\\x1by"


def test_a_robot_starting_at_a_robot_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that robots: - {at: r2} with r2 a robot id says r2 is a robot, not "did you mean" a site (issue 23 item 13)."""
    path = write(tmp_path, BASE.replace("{id: r1, at: [5, 5]}", "{id: r1, at: r2}"))
    assert cli_refuses(["solve", str(path)], capsys) == (
        f"mocct-smt: {path}:2: robots[0].at: 'r2' is a robot, not a site: a robot starts at [x, y] or at the id "
        "of a goal or object site"
    )


def _nested_cases() -> list[tuple[str, str, str]]:
    """Every field of every nested mapping of an instance file, misspelt: (level, field, the misspelling)."""
    from mocct_smt.build import InstanceBuilder

    return [(level, f, f[:-1] + ("x" if len(f) < 4 else "")) for level, fields in InstanceBuilder.NESTED_FIELDS.items()
            for f in fields]


@pytest.mark.parametrize(("level", "field", "typo"), _nested_cases(), ids=[f"{a}.{b}" for a, b, _ in _nested_cases()])
def test_did_you_mean_at_every_level(level: str, field: str, typo: str, tmp_path: Path) -> None:
    """Tests that a misspelt field of every nested mapping (a robot's tail_lengt:) gets the closest known field, and
    the list of its fields, as the top level gets its suggestion (issue 34, item 12)."""
    from mocct_smt.build import InstanceBuilder

    data: dict[str, object] = {
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}],
        "objects": [{"id": "o1", "at": [1, 1]}],
        "goal": "at(o1, G1)",
    }
    if level == "distances":  # a matrix instead of coordinates
        data["goals"], data["objects"] = [{"id": "G1"}], [{"id": "o1"}]
    if level.endswith("[]"):
        item = data[level[:-2]]
        assert isinstance(item, list)
        item[0][typo] = 1
        where = f"{level[:-2]}[0].{typo}"
    else:
        data[level] = {typo: 1}
        where = f"{level}.{typo}"
    path = tmp_path / "inst.json"
    path.write_text(json.dumps(data))
    with pytest.raises(InstanceError) as info:
        load_instance(path)
    fields = " | ".join(InstanceBuilder.NESTED_FIELDS[level])
    assert (info.value.field, info.value.message) == (where, f"unknown field; did you mean '{field}'? ({fields})")


def test_did_you_mean_names_a_robots_tail_length(tmp_path: Path) -> None:
    """Tests the issue's example: a robot's tail_lengt: is answered with tail_length, on its line."""
    path = tmp_path / "inst.yaml"
    path.write_text("goals: [{id: G1, at: [0, 0]}]\nrobots:\n  - {id: r1, at: G1, tail_lengt: 3}\n"
                    "objects: [{id: o1, at: [1, 1]}]\ngoal: at(o1, G1)\n")
    with pytest.raises(InstanceError) as info:
        load_instance(path)
    assert str(info.value) == (f"{path}:3: robots[0].tail_lengt: unknown field; did you mean 'tail_length'? "
                               "(at | id | solo_capacity | tail_length)")
