"""Usage errors of every command and option: one line naming the option, exit 2, nothing read or written (issue 34).

Items 10 (one line, never argparse's usage block), 11 (``generate``'s
options that build a broken instance are usage errors naming the options),
8 (``--against`` says what is true of the engine) and 14 (``generate -o``
says what it wrote).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from mocct_smt.cli import build_parser, main
from mocct_smt.loader import load_instance

from .conftest import DOMAINS

TINY = str(DOMAINS / "tiny" / "one-solo.yaml")
VRP = str(DOMAINS / "routing" / "cvrp" / "P-n16-k8.vrp")


def _exit(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """Run the command line; its exit code whether returned or raised (argparse), stdout and stderr."""
    try:
        code = main(argv)
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def _base(command: str, tmp: Path) -> list[str]:
    """A command line of ``command`` that parses, its required arguments given."""
    return {
        "solve": ["solve", TINY],
        "verify": ["verify", TINY, str(tmp / "plan.json")],
        "generate": ["generate", "--objects", "2"],
        "import": ["import", VRP],
        "export-smt": ["export-smt", TINY, "-o", str(tmp / "x.smt2")],
        "export-pddl": ["export-pddl", TINY, "-o", str(tmp / "pddl")],
        "plot": ["plot", TINY, "-o", str(tmp / "fig.png")],
        "batch": ["batch", TINY, "--engine", "astar", "-o", str(tmp / "out.csv")],
    }[command]


def _checked_options() -> list[tuple[str, str]]:
    """Every (command, option) whose value argparse checks: a type other than text, or choices."""
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    found = []
    for command, sp in sub.choices.items():
        for action in sp._actions:
            if action.option_strings and (action.choices is not None or action.type not in (None, str)):
                found.append((command, action.option_strings[-1]))
    return found


OPTIONS = _checked_options()


def test_the_class_covers_every_command() -> None:
    """Tests that the class below reaches every command (each has a checked option: -o at least)."""
    assert {c for c, _ in OPTIONS} == {"solve", "verify", "generate", "export-smt", "export-pddl", "plot", "batch", "import"}
    assert len(OPTIONS) > 25


@pytest.mark.parametrize(("command", "flag"), OPTIONS, ids=[f"{c} {f}" for c, f in OPTIONS])
def test_every_bad_option_value_is_one_line(
    command: str, flag: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an empty value for every checked option of every command is one line naming the option, exit 2."""
    code, out, err = _exit([*_base(command, tmp_path), flag, ""], capsys)
    assert (code, out) == (2, "")
    assert err.count("\n") == 1 and "usage:" not in err, err
    assert flag in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["solve", TINY, "--horizon", "0"], "--horizon"),
        (["solve", TINY, "--time-limit", "0"], "--time-limit"),
        (["solve", TINY, "--seed", "-1"], "--seed"),
        (["solve", TINY, "-o", ""], "--output"),
        (["solve", TINY, "--combine", "min"], "--combine"),
        (["solve", TINY, "--engine", "foo"], "--engine"),
        (["solve", "missing.yaml", "--engine", "foo"], "--engine"),  # before the instance is read
        (["solve", TINY, "-q", "--progress"], "--progress"),
        (["solve", TINY, "-q", "-v"], "--verbose"),
        (["solve", TINY, "--no-such-option"], "--no-such-option"),
        (["solve"], "instance"),
        (["verify", TINY, "missing.json", "--against", "lns"], "--against"),
        (["batch", TINY, "--engine", "astar,foo", "-o", "out.csv"], "--engine"),
        (["batch", TINY, "--engine", "astar", "--against", "ons", "-o", "out.csv"], "--against"),
        (["generate", "--objects", "3", "--robots", "1", "--mode", "pair-only", "-o", "gen.yaml"], "--mode"),
        (["generate", "--objects", "3", "--goal", "at(o1, G7)", "-o", "gen.yaml"], "--goal"),
        (["generate", "--objects", "3", "--goal", "at(o1, G1", "-o", "gen.yaml"], "--goal"),
        (["generate", "--objects", "3", "--goal", "yellow(o1)", "-o", "gen.yaml"], "--goal"),
    ],
)
def test_usage_errors_are_one_line_naming_the_option(
    args: list[str], flag: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests the issue's examples (items 10 and 11): exit 2, one line naming the option, nothing written."""
    monkeypatch.chdir(tmp_path)
    code, out, err = _exit(args, capsys)
    assert (code, out) == (2, ""), err
    assert err.count("\n") == 1 and "usage:" not in err, err
    assert flag in err
    assert "gen.yaml" not in err  # generate names its options, not a file it never wrote
    assert list(tmp_path.iterdir()) == []


def test_generate_names_the_options_and_their_values(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests generate's messages: the options behind the broken rule, with their values (item 11)."""
    out = tmp_path / "gen.yaml"
    code, _, err = _exit(["generate", "--objects", "3", "--robots", "1", "--mode", "pair-only", "-o", str(out)], capsys)
    assert (code, err) == (2, "mocct-smt: --mode pair-only --robots 1: robot r1 is in no pair; in pair-only mode "
                              "every robot starts in exactly one pair\n")
    code, _, err = _exit(["generate", "--objects", "3", "--goal", "at(o1, G7)", "-o", str(out)], capsys)
    assert (code, err) == (2, "mocct-smt: --goal 'at(o1, G7)': line 1, column 8: unknown site 'G7'; did you mean 'G1'?\n")
    assert not out.exists()


def test_generate_says_what_it_wrote(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that generate -o reports the file on stderr, as import and the exports do (item 14)."""
    out = tmp_path / "gen.yaml"
    code, stdout, err = _exit(["generate", "--objects", "3", "-o", str(out)], capsys)
    assert (code, stdout, err) == (0, "", f"wrote {out} (3 object(s), 2 robot(s))\n")
    load_instance(out)


@pytest.mark.parametrize(
    ("engine", "what"),
    [("lns", "may report an optimum, but is not guaranteed to prove one"), ("basic", "never proves an optimum")],
)
def test_verify_against_says_what_is_true(engine: str, what: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that verify --against lns does not claim lns never proves an optimum (it reports optimal on fig1; item 8)."""
    from mocct_smt.engines import engine_spec

    assert engine_spec("lns").capabilities.reports_optimal
    assert not engine_spec("basic").capabilities.reports_optimal
    code, _, err = _exit(["verify", TINY, "plan.json", "--against", engine], capsys)
    assert code == 2
    assert err.startswith(f"mocct-smt: --against {engine}: '{engine}' {what}, so it cannot measure a gap; ")
