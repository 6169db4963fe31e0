"""The plan readers on hostile input (issue 10, item 7 and "Done means").

``verify`` reads a JSON plan (:func:`mocct_smt.plan.plan_from_text`) or a
planner's PDDL plan (:func:`mocct_smt.pddl.read_pddl_plan`) and validates it.
On any text at all — huge numbers, deep nesting, odd unicode, truncated
files, random action sequences — it must end in a result (exit 0) or in one
of the project's own errors (exit 1, or 2 for a usage error), with one line on
stderr: never a traceback.
"""

from __future__ import annotations

import contextlib
import io
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt import load_instance
from mocct_smt.cli import main
from mocct_smt.pddl import build_task

from .conftest import DOMAINS
from .test_cli_verify_pddl import _hand_plan

INST = DOMAINS / "tiny" / "two-solos-sum.yaml"
HOSTILE = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("hostile")


@pytest.fixture(scope="module")
def valid_json() -> dict[str, Any]:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["solve", str(INST), "--engine", "exact", "--json"]) == 0
    doc: dict[str, Any] = json.loads(out.getvalue())
    return doc


def verify(folder: Path, text: str | bytes) -> tuple[int, str]:
    """``mocct-smt verify`` of the text as a plan file: its exit code and stderr (any other exception fails)."""
    plan = folder / "plan"
    plan.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass"))
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(["verify", str(INST), str(plan)])
    assert code in (0, 1, 2)
    lines = err.getvalue().splitlines()
    if code:
        assert len(lines) == 1 and lines[0].startswith("mocct-smt: "), lines
    return code, err.getvalue()


# odd unicode: every plane, surrogates excluded (a file holds UTF-8), controls and RTL marks included
odd_text = st.text(st.characters(exclude_categories=("Cs",)), max_size=40) | st.sampled_from(
    ["\u202e", "\ufeff", "\x00", "\u2028", "r1\u0301", "Ｒ１", "G1\n", "💥" * 10]
)
huge_int = st.integers(min_value=1, max_value=6000).map(lambda n: "9" * n)
json_scalar = (
    st.none()
    | st.booleans()
    | st.integers()
    | st.floats(allow_nan=True, allow_infinity=True)
    | odd_text
)
json_value = st.recursive(
    json_scalar,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(odd_text, inner, max_size=4),
    max_leaves=20,
)
FIELDS = ["instance", "engine", "status", "cost", "lower_bound", "horizon", "steps", "stats"]
OP_FIELDS = ["robots", "from", "anchor", "to", "dock", "split", "lengths"]


@HOSTILE
@given(doc=json_value)
def test_any_json_value_is_a_result_or_one_line(folder: Path, doc: Any) -> None:
    """Tests that any JSON document (including NaN and Infinity) ends in exit 0/1 with one line."""
    verify(folder, json.dumps(doc))


@HOSTILE
@given(field=st.sampled_from(FIELDS), value=json_value)
def test_a_hostile_top_field_is_one_line(folder: Path, valid_json: dict[str, Any], field: str, value: Any) -> None:
    """Tests that any value in any top-level field of a valid plan ends in exit 0/1 with one line."""
    verify(folder, json.dumps({**valid_json, field: value}))


@HOSTILE
@given(field=st.sampled_from(OP_FIELDS), value=json_value, drop=st.booleans())
def test_a_hostile_operation_field_is_one_line(
    folder: Path, valid_json: dict[str, Any], field: str, value: Any, drop: bool
) -> None:
    """Tests that any value (or none) in any field of an operation ends in exit 0/1 with one line."""
    doc = json.loads(json.dumps(valid_json))
    op = doc["steps"][0][0]
    if drop:
        op.pop(field, None)
    else:
        op[field] = value
    verify(folder, json.dumps(doc))


@HOSTILE
@given(field=st.sampled_from(["cost", "lower_bound", "horizon"]), digits=huge_int, frac=st.booleans())
def test_huge_numbers_are_one_line(folder: Path, valid_json: dict[str, Any], field: str, digits: str, frac: bool) -> None:
    """Tests that numbers of up to 6000 digits (beyond int and float) in any numeric field give one line."""
    number = digits + (".5e308" if frac else "")
    text = json.dumps({**valid_json, field: "@"}).replace('"@"', number)
    verify(folder, text)


@HOSTILE
@given(depth=st.integers(min_value=1, max_value=200_000), opener=st.sampled_from(["[", '{"a": ', '{"steps": ']))
def test_deep_nesting_is_one_line(folder: Path, depth: int, opener: str) -> None:
    """Tests that JSON nested up to 200 000 deep gives one line, never a RecursionError."""
    closer = "]" if opener == "[" else "}"
    verify(folder, opener * depth + "0" + closer * depth)


@HOSTILE
@given(cut=st.integers(min_value=0, max_value=10_000), junk=st.binary(max_size=8))
def test_a_truncated_or_corrupted_plan_is_one_line(folder: Path, valid_json: dict[str, Any], cut: int, junk: bytes) -> None:
    """Tests that a valid JSON plan cut anywhere (and followed by stray bytes) gives exit 0/1, one line."""
    data = json.dumps(valid_json, indent=1).encode()
    verify(folder, data[: cut % (len(data) + 1)] + junk)


# ------------------------------------------------------------------ PDDL plans


@pytest.fixture(scope="module", autouse=True)
def one_export() -> Iterator[None]:
    """verify builds the PDDL export of the instance for each PDDL plan; here each is built once."""
    import mocct_smt.pddl.lifted as lifted
    import mocct_smt.pddl.problem as problem

    inst = load_instance(INST)
    ground, lifted_task = problem.build_task(inst, numeric=False), lifted.build_lifted(inst, numeric=False)

    def cached_ground(inst: Any, numeric: bool = False) -> Any:
        assert inst.name == ground.inst.name and not numeric
        return ground

    def cached_lifted(inst: Any, numeric: bool = False) -> Any:
        assert inst.name == lifted_task.inst.name and not numeric
        return lifted_task

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(problem, "build_task", cached_ground)
        mp.setattr(lifted, "build_lifted", cached_lifted)
        yield


@pytest.fixture(scope="module")
def action_names() -> list[str]:
    return sorted(build_task(load_instance(INST), numeric=False).actions)


@pytest.fixture(scope="module")
def lifted_vocabulary() -> tuple[list[str], list[str]]:
    """The lifted domain's action names and the problem's object names."""
    import re

    from mocct_smt.pddl.lifted import build_lifted

    task = build_lifted(load_instance(INST), numeric=False)
    actions = re.findall(r"\(:action (\S+)", task.domain)
    objects_block = re.search(r"\(:objects(.*?)\)", task.problem, re.S)
    assert actions and objects_block is not None
    objects = [w for w in objects_block.group(1).split() if w != "-"]
    return actions, objects


def _pddl_line(name: str, prefix: str, suffix: str) -> str:
    return f"{prefix}({name}){suffix}"


pddl_prefix = st.sampled_from(["", "0.000: ", "12: ", "1.5 : "]) | huge_int.map(lambda d: d + ": ")
pddl_suffix = st.sampled_from(["", " [1]", " ; note", " [" + "9" * 500 + "]"])


@HOSTILE
@given(data=st.data())
def test_any_sequence_of_export_actions_is_a_result_or_one_line(folder: Path, action_names: list[str], data: Any) -> None:
    """Tests that random sequences of the export's own actions end in a valid plan or one line."""
    names = data.draw(st.lists(st.sampled_from(action_names), max_size=12))
    lines = [
        _pddl_line(data.draw(st.sampled_from([n, n.upper()])), data.draw(pddl_prefix), data.draw(pddl_suffix))
        for n in names
    ]
    text = "\n".join(lines) + "\n; cost = 1 (general cost)\n"
    if not names:
        text = "; " + text  # still a PDDL plan, with no actions
    verify(folder, text)


@HOSTILE
@given(data=st.data())
def test_any_lifted_action_sequence_is_a_result_or_one_line(
    folder: Path, lifted_vocabulary: tuple[list[str], list[str]], data: Any
) -> None:
    """Tests that random lifted actions with random arguments (the default export's plans) give a result or one line."""
    actions, objects = lifted_vocabulary
    words = st.sampled_from(objects) | st.sampled_from(actions) | odd_text.filter(lambda t: t.strip() and "(" not in t and ")" not in t and ";" not in t and "\n" not in t and "\r" not in t)
    lines = []
    for _ in range(data.draw(st.integers(min_value=1, max_value=10))):
        name = data.draw(st.sampled_from(actions))
        args = data.draw(st.lists(words, min_size=1, max_size=7))
        lines.append(_pddl_line(" ".join([name, *args]), data.draw(pddl_prefix), data.draw(pddl_suffix)))
    verify(folder, "\n".join(lines) + "\n")


@HOSTILE
@given(lines=st.lists(odd_text | st.sampled_from(["(", ")", "()", "(a b)", "(( x ))", ";", "0:"]), max_size=8))
def test_odd_pddl_lines_are_one_line(folder: Path, lines: list[str]) -> None:
    """Tests that lines of odd unicode and stray parentheses after a PDDL first line give one line."""
    verify(folder, "(" + "\n".join(lines))


@pytest.fixture(scope="module")
def sas_plan() -> str:
    return _hand_plan(False)


@HOSTILE
@given(cut=st.integers(min_value=0, max_value=2_000), junk=odd_text)
def test_a_truncated_pddl_plan_is_one_line(folder: Path, sas_plan: str, cut: int, junk: str) -> None:
    """Tests that a valid sas_plan cut anywhere, with junk appended, gives exit 0/1 and one line."""
    verify(folder, sas_plan[: cut % (len(sas_plan) + 1)] + junk)


def test_the_untouched_plans_are_valid(folder: Path, valid_json: dict[str, Any], sas_plan: str) -> None:
    """Tests the premise: the plans the strategies start from verify (exit 0, nothing on stderr)."""
    assert verify(folder, json.dumps(valid_json)) == (0, "")
    assert verify(folder, sas_plan) == (0, "")


@pytest.mark.parametrize("bad", ["G\n1", "o\x1b[2J", "r\r1", "x\u2028y"])
def test_control_characters_in_a_name_stay_on_one_line(
    bad: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an unknown name holding control characters is quoted escaped, on one line."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"steps": [[{"robots": ["r1"], "from": [bad], "anchor": bad, "to": "G1"}]]}))
    assert main(["verify", str(INST), str(plan)]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("mocct-smt: ") and err[:-1].isprintable(), err
