"""Tests that the README's checkable claims hold: counts, the layout table, option values, the files it cites."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from mocct_smt.engines import smt

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _layout_paths() -> list[str]:
    section = README[README.index("## Layout") : README.index("## Choices where the SPEC is silent")]
    return re.findall(r"^\| `([^`]+)` \|", section, flags=re.M)


def test_the_benchmark_problem_count_is_the_number_of_problems() -> None:
    """Tests the README's count of PDDL benchmark problems against domains/pddl/benchmarks/ (a .yaml and a .pddl each)."""
    folder = ROOT / "domains" / "pddl" / "benchmarks"
    problems = sorted(p.stem for p in folder.glob("*.yaml"))
    assert problems == sorted(p.stem for p in folder.glob("*.pddl") if not p.stem.startswith("domain"))
    (said,) = re.findall(r"`domains/pddl/benchmarks/` holds (\d+) problems", README)
    assert int(said) == len(problems)
    table = (folder / "README.md").read_text(encoding="utf-8")
    assert sorted(re.findall(r"^\| (p\d\d[\w-]*) \|", table, flags=re.M)) == problems


def test_every_path_of_the_layout_table_exists() -> None:
    """Tests that each path the README's layout table names exists."""
    paths = _layout_paths()
    assert len(paths) > 20
    assert [p for p in paths if not (ROOT / p.rstrip("/")).exists()] == []


def test_every_module_of_the_package_is_in_the_layout_table() -> None:
    """Tests that every top-level module and subpackage of mocct_smt has a row (``__init__``/``__main__`` aside)."""
    listed = set(_layout_paths())
    package = ROOT / "mocct_smt"
    modules = [f"mocct_smt/{p.name}" for p in package.glob("*.py") if p.name not in ("__init__.py", "__main__.py")]
    packages = [f"mocct_smt/{p.name}/" for p in package.iterdir() if (p / "__init__.py").exists()]
    assert sorted(m for m in modules + packages if m not in listed) == []


def test_the_first_plan_fallback_time_is_the_engines() -> None:
    """Tests the README's seconds before smt's single check falls back to the horizon loop against FIRST_PLAN_SECONDS."""
    (said,) = re.findall(r"when it has no plan after (\d+(?:\.\d+)?) s\s+\(`FIRST_PLAN_SECONDS`\)", README)
    assert float(said) == smt.FIRST_PLAN_SECONDS


def test_the_readme_says_the_default_is_one_check_at_the_horizon_bound() -> None:
    """Tests that the README describes smt's default (one check at the horizon bound), as SmtOptions' incremental=False does."""
    assert smt.SmtOptions().incremental is False
    assert "checked once there" in README and "grows step by step" not in README


def test_every_test_file_cited_exists() -> None:
    """Tests that every tests/...py path cited in the package, the README and the docs exists."""
    texts = [p.read_text(encoding="utf-8") for p in (ROOT / "mocct_smt").rglob("*.py")]
    texts += [README, (ROOT / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")]
    texts += [(ROOT / "encodings" / "README.md").read_text(encoding="utf-8")]
    cited = {m for t in texts for m in re.findall(r"\btests/[\w/]+\.py", t)}
    assert cited and sorted(c for c in cited if "NAME" not in c and not (ROOT / c).exists()) == []


# ----------------------------------------------------------------- numbers the README gives, against the code


def _number(text: str) -> float:
    """``4 000``, ``10⁶``, ``10⁵``, ``60 %`` -> the number."""
    text = text.replace("\u202f", "").replace(" ", "").replace("%", "")
    powers = {"⁵": 5, "⁶": 6}
    if text.startswith("10") and text[2:] in powers:
        return float(10 ** powers[text[2:]])
    return float(text)


def _said(pattern: str) -> list[float]:
    """The numbers the README's one sentence matching ``pattern`` gives (its groups), whitespace-insensitive."""
    flat = re.sub(r"\s+", " ", README)
    found = re.findall(pattern, flat)
    assert len(found) == 1, (pattern, found)
    groups = found[0] if isinstance(found[0], tuple) else (found[0],)
    return [_number(g) for g in groups]


def test_the_engines_shares_and_thresholds_are_the_readmes() -> None:
    """Tests the README's times, shares and sizes for auto, lns and ons against the engines' constants."""
    from mocct_smt.engines import auto, lns, paper

    assert _said(r"smt joins after (\d+) s in a child process") == [auto.QUICK_SECONDS]
    assert _said(r"lns, improving the first plan, on instances of more than (\d+) objects") == [auto.SMT_OBJECTS]
    assert _said(r"a route view of more than (\d+) customers: half the limit") == [auto.SMALL_ROUTING]
    assert auto.ROUTE_SHARE_PURE == 0.5
    assert _said(r"at most (\d+) s elsewhere\) and an `--initial` plan") == [auto.ROUTE_SECONDS_MIXED]
    pure, mixed, cap = _said(r"\((\d+) % of the time limit on a pure routing instance, (\d+) % and at most (\d+) s elsewhere\)")
    assert (pure / 100, mixed / 100, cap) == (lns.ROUTE_SHARE_PURE, lns.ROUTE_SHARE_MIXED, lns.ROUTE_SECONDS_MIXED)
    assert _said(r"ons's plan \((\d+) % of the limit beside PyVRP's routes, half of it beside") == [lns.ONS_SHARE * 100]
    assert lns.ONS_SHARE_NO_ROUTES == 0.5
    assert _said(r"repeats until `--time-limit` \(default (\d+) s\)") == [lns.DEFAULT_TIME_LIMIT]
    assert _said(r"shared objects, at most (\d+) robots\)") == [lns.MAX_FREE]
    assert _said(r"with at most (\d+) robots or at most (\d+) loose sites left, astar") == [lns.ASTAR_ROBOTS, lns.ASTAR_SITES]
    assert _said(r"`solve\(\.\.\., step_budget=N\)`, default (\d+)\)") == [paper.STEP_BUDGET]


def test_the_limits_the_readme_gives_are_the_limits() -> None:
    """Tests the README's size limits against mocct_smt.limits, the PDDL export's caps and the SMT scale."""
    from mocct_smt import limits
    from mocct_smt.encode.encoding import DEFAULT_SCALE
    from mocct_smt.pddl import goal, problem

    assert _said(r"refuses a file larger than (\d+) MiB") == [limits.MAX_INPUT_BYTES / 2**20]
    assert _said(r"at most (1e15) in absolute value") == [limits.MAX_LENGTH]
    assert _said(r"masses and capacities at most (1e15) with at most (\d+) decimal places") == [limits.MAX_MASS, limits.MAX_MASS_DECIMALS]
    assert _said(r"numbers of more than (\d+) digits are refused unread") == [limits.MAX_DIGITS]
    assert _said(r"files nest at most (\d+) levels") == [limits.MAX_NESTING]
    assert _said(r"goal integers have at most (\d+) digits") == [limits.MAX_GOAL_DIGITS]
    assert _said(r"an instance has at most (\d[\d ]*\d) sites") == [limits.MAX_SITES]
    assert _said(r"builds at most (\d[\d ]*\d) objects and goals and (\d[\d ]*\d) robots") == [limits.MAX_OBJECTS, limits.MAX_ROBOTS]
    assert _said(r"`export-smt` unrolls at most (\d[\d ]*\d) steps and (10⁵) \(") == [limits.MAX_SMT_HORIZON, limits.MAX_SMT_SIZE]
    assert _said(r"distances are scaled by (10⁶)") == [DEFAULT_SCALE]
    assert _said(r"plus \"heavy\"; capped at (\d+)\)") == [problem.MAX_LEVELS]
    assert _said(r"\(capped at (\d+) terms per comparison") == [goal.MAX_COMPARISON_ATOMS]
    assert _said(r"at most `horizon` steps, refused above (\d[\d ]*\d)\)") == [problem.MAX_STEPS]


def test_the_batch_limits_the_readme_gives_are_batchs() -> None:
    """Tests the README's kill margin, memory factor and address-space headroom of a batch run against mocct_smt.batch."""
    from mocct_smt import batch

    assert _said(r"its resident memory \(what it started included\) passes (\d+(?:\.\d+)?) times the limit") == [batch.MEMORY_KILL_FACTOR]
    assert _said(r"its address space is capped at the limit \+ (\d+) GB") == [batch.ADDRESS_SPACE_HEADROOM_MB / 1024]
    (grace, share) = _said(r"the child is killed (\d+) s \+ (\d+) % after it")
    assert [batch.kill_deadline(t) for t in (0.0, 100.0)] == [grace, 100.0 + grace + share]


def _command_block() -> str:
    """The README's usage block, with the sentence that gives verify's and plot's overrides as their lines."""
    block = README[README.index("## Command line") : README.index("`verify` and `plot` take")]
    overrides = re.search(r"`verify` and `plot` take the same overrides of the instance file as\s+`solve`: `([^`]+)`", README)
    assert overrides is not None
    return block + "".join(f"\nmocct-smt {c} {overrides.group(1)}" for c in ("verify", "plot"))


def _subcommand_options() -> dict[str, dict[str, object]]:
    """Each subcommand of the command line: its option strings and their defaults."""
    import argparse

    from mocct_smt.cli import build_parser

    (sub,) = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    return {name: {o: a.default for a in p._actions for o in a.option_strings} for name, p in sub.choices.items()}


def test_the_command_lines_the_readme_shows_are_the_parsers() -> None:
    """Tests every --option of the README's command-line block against its subcommand's parser, and every option of a parser against the block."""
    options = _subcommand_options()
    shown: dict[str, set[str]] = {}
    command = ""
    for line in _command_block().splitlines():
        m = re.match(r"mocct-smt ([a-z-]+)", line)
        command = m.group(1) if m else command
        shown.setdefault(command, set()).update(re.findall(r"(?<![\w-])(--[a-z][\w-]*)", line.split("#")[0]))
    unknown = sorted(f"{c} {o}" for c, os_ in shown.items() if c in options for o in os_ if o not in options[c])
    assert unknown == []
    missing = sorted(
        f"{c} {o}" for c, os_ in options.items() for o in os_
        if o.startswith("--") and o not in ("--help", "--output", "--resume") and o not in shown.get(c, set())
    )
    assert missing == []


def test_the_defaults_the_readme_shows_are_the_parsers() -> None:
    """Tests each ``[--option VALUE]`` of the README's command-line block whose VALUE is a literal against the parser's default."""
    options = _subcommand_options()
    command, checked = "", 0
    for line in _command_block().splitlines():
        m = re.match(r"mocct-smt ([a-z-]+)", line)
        command = m.group(1) if m else command
        for option, value in re.findall(r"\[(--[a-z][\w-]*) ([a-z0-9.]+)\]", line):
            default = options[command][option]
            if default is None:
                continue  # an example value (--tags pink,yellow), not a default
            assert str(value) in (str(default), f"{default:g}" if isinstance(default, float | int) else ""), (command, option)
            checked += 1
    assert checked >= 7


def test_the_test_count_is_the_suites(request: pytest.FixtureRequest) -> None:
    """Tests the README's numbers of tests collected and marked slow, within 5 %, when the whole suite is collected."""
    items = request.session.items
    files = {Path(str(i.fspath)).resolve() for i in items}
    every = {p.resolve() for p in (ROOT / "tests").rglob("test_*.py")}
    if files != every or request.config.getoption("markexpr") or request.config.getoption("keyword"):
        pytest.skip("the count is checked only when the whole suite is collected (make test)")
    (collected,) = _said(r"\((\d[\d ]*\d) collected; the ~\d+ marked `slow`")
    (slow,) = _said(r"collected; the ~(\d+) marked `slow`")
    assert abs(len(items) - collected) <= 0.05 * collected
    assert abs(sum("slow" in i.keywords for i in items) - slow) <= 0.05 * slow
    (run,) = _said(r"about (\d[\d ]*\d) tests \(")
    assert abs(len(items) - slow - run) <= 0.05 * run


def test_the_suites_backstops_are_the_readmes() -> None:
    """Tests the README's per-test timeout (pyproject's pytest-timeout setting) and per-solve limit (tests/conftest.py)."""
    import tomllib

    from tests import conftest

    ini = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["pytest"]["ini_options"]
    assert _said(r"every test has pytest-timeout's (\d+) s limit") == [float(ini["timeout"])]
    assert ini["timeout_method"] == "thread" and "s limit (the thread method" in re.sub(r"\s+", " ", README)
    assert _said(r"has a (\d+) s time limit unless it sets its own \(`tests/conftest.py`\)") == [conftest.SOLVE_BACKSTOP_S]


def test_the_routing_file_counts_are_the_folders() -> None:
    """Tests the README's count of shipped CVRPLIB and TSPLIB files, each with its instance and a SOURCES.md row."""
    folder = ROOT / "domains" / "routing"
    cvrp, tsp = sorted(folder.glob("cvrp/*.vrp")), sorted(folder.glob("tsp/*.tsp"))
    assert _said(r"`domains/routing/` holds (\d+) CVRPLIB and (\d+) TSPLIB files") == [len(cvrp), len(tsp)]
    sources = (folder / "SOURCES.md").read_text(encoding="utf-8")
    assert [p.stem for p in cvrp + tsp if not p.with_suffix(".yaml").exists() or p.stem not in sources] == []


def test_every_exit_code_of_batch_is_in_the_table() -> None:
    """Tests that the README's exit-code table gives batch's codes: 0, 1 (a failed row) and 4 (interrupted, which
    cmd_batch returns and test_batch's interrupted batch sees), and its Sweeps section says so too (issue 34, item 13)."""
    import inspect

    from mocct_smt import cli

    text = README
    rows = {line.split("|")[1].strip(): line for line in text.splitlines() if re.match(r"^\| [0-4] \|", line)}
    for code in ("0", "1", "4"):
        assert "`batch`" in rows[code], code
    assert "return EXIT_NO_PLAN" in inspect.getsource(cli.cmd_batch)
    assert "4 if Ctrl-C, SIGTERM or SIGHUP stopped it" in " ".join(text.split())


def test_the_pddl_example_runs_and_writes_nothing_in_the_repository() -> None:
    """Tests that the README's example of running a planner on the export runs as written, from the repository's root,
    ends with a valid plan, and leaves no file in the repository (it once left out/ and plan.json; issue 34, item 14)."""
    import subprocess

    block = README.split("```sh\nout=$(mktemp -d)\n", 1)[1].split("```", 1)[0]
    script = "set -e\nout=$(mktemp -d)\n" + block + 'echo "$out"\n'
    before = sorted(p.name for p in ROOT.iterdir())
    proc = subprocess.run(["bash", "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = Path(proc.stdout.strip().splitlines()[-1])
    try:
        assert "valid plan: cost 220.000" in proc.stdout
        assert (out / "plan.json").is_file()
        assert sorted(p.name for p in ROOT.iterdir()) == before
    finally:
        import shutil

        shutil.rmtree(out, ignore_errors=True)
