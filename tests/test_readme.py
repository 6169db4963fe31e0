"""Tests that the README's checkable claims hold: counts, the layout table, option values, the files it cites."""

from __future__ import annotations

import re
from pathlib import Path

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
    """Tests that the README describes smt's default (one check at the horizon bound), as smt.solve_smt's incremental=False does."""
    import inspect

    assert inspect.signature(smt.solve_smt).parameters["incremental"].default is False
    assert "checked once there" in README and "grows step by step" not in README


def test_every_test_file_cited_exists() -> None:
    """Tests that every tests/...py path cited in the package, the README and the docs exists."""
    texts = [p.read_text(encoding="utf-8") for p in (ROOT / "mocct_smt").rglob("*.py")]
    texts += [README, (ROOT / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")]
    texts += [(ROOT / "encodings" / "README.md").read_text(encoding="utf-8")]
    cited = {m for t in texts for m in re.findall(r"\btests/[\w/]+\.py", t)}
    assert cited and sorted(c for c in cited if "NAME" not in c and not (ROOT / c).exists()) == []
