"""Tests that docs/SPEC.md is the whole SPEC: equal to the shared one where that is at hand."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "SPEC.md"
SPEC = ROOT / "docs" / "SPEC.md"


def test_docs_spec_has_every_section() -> None:
    """Tests that docs/SPEC.md holds the SPEC's seven sections, in order, each with a body."""
    text = SPEC.read_text()
    heads = re.findall(r"^## (\d)\. ", text, flags=re.M)
    assert heads == [str(i) for i in range(1, 8)]
    assert len(text) > 5000


if SHARED.exists():
    # only next to the shared folder (the project's workspace, not a bare clone)

    def test_docs_spec_is_the_shared_spec() -> None:
        """Tests that docs/SPEC.md equals ../shared/SPEC.md (copy it again when the SPEC changes)."""
        assert SPEC.read_text() == SHARED.read_text()


# ----------------------------------------------------------------- the documents' links and paths

#: Every document of the repository a reader follows (docs/SPEC.md aside: it is the shared copy).
DOCUMENTS = sorted(
    {ROOT / "README.md", ROOT / "docs" / "ARCHITECTURE.md", ROOT / "encodings" / "README.md"}
    | {ROOT / "bench" / "README.md", *(ROOT / "bench" / "results" / "notes").glob("*.md")}
    | set((ROOT / "domains").rglob("*.md"))
    | set((ROOT / "tests" / "data").rglob("*.md"))
)

#: Paths the documents name that a run writes and the repository does not hold.
WRITTEN_BY_A_RUN = {
    "bench/results/runs/",  # bench/paper.py's per-run files, not committed
    "bench/results/smt_vs_exact.md",  # make bench's smt table
}

_PATH = re.compile(r"(?<![\w./-])((?:mocct_smt|tests|bench|domains|docs|encodings)/[\w./{},*-]*[\w/}*])")


def _expand(path: str) -> list[str]:
    """``a.{csv,md}`` -> ``a.csv``, ``a.md`` (braces one level deep, as the documents write them)."""
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [q for alt in m.group(1).split(",") for q in _expand(path[: m.start()] + alt + path[m.end() :])]


def _cited_paths(doc: Path) -> list[str]:
    """The repository paths a document names (placeholders such as NAME or TAG left out)."""
    found = set(_PATH.findall(doc.read_text(encoding="utf-8")))
    return sorted(p for p in found if not re.search(r"[A-Z]{3,}", p) and p not in WRITTEN_BY_A_RUN)


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


@pytest.mark.parametrize("doc", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_path_a_document_cites_exists(doc: Path) -> None:
    """Tests that each mocct_smt/, tests/, bench/, domains/, docs/, encodings/ path a document names exists."""
    missing = []
    for cited in _cited_paths(doc):
        for path in _expand(cited.rstrip(".")):
            # a glob names some file; an output prefix (``--out bench/results/time_limits``) its files PREFIX.*
            hits = list(ROOT.glob(path.rstrip("/"))) if "*" in path else [ROOT / path, *ROOT.glob(path + ".*")]
            if not any(h.exists() for h in hits):
                missing.append(path)
    assert missing == []


@pytest.mark.parametrize("doc", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_of_a_document_resolves(doc: Path) -> None:
    """Tests that each relative markdown link of a document names a file, and each #anchor one of the target's headings."""
    broken = []
    for target, anchor in re.findall(r"\]\(([^)#\s]*)(?:#([^)\s]*))?\)", doc.read_text(encoding="utf-8")):
        if target.startswith(("http://", "https://", "mailto:")):
            continue
        path = (doc.parent / target) if target else doc
        if not path.exists():
            broken.append(target)
        elif anchor and path.suffix == ".md":
            heads = re.findall(r"^#+ (.+)$", path.read_text(encoding="utf-8"), flags=re.M)
            if anchor not in {_slug(h) for h in heads}:
                broken.append(f"{target}#{anchor}")
    assert broken == []


def test_the_path_checker_sees_a_missing_file(tmp_path: Path) -> None:
    """Tests the checkers on a document that names a missing module, a missing results file and a broken anchor."""
    doc = tmp_path / "doc.md"
    doc.write_text("See `mocct_smt/nothing.py`, bench/results/routing.{csv,nope} and [x](#no-such-heading).\n# A head\n")
    assert _cited_paths(doc) == ["bench/results/routing.{csv,nope}", "mocct_smt/nothing.py"]
    assert _expand("bench/results/routing.{csv,nope}") == ["bench/results/routing.csv", "bench/results/routing.nope"]
    assert _slug("Routing: CVRPLIB and TSPLIB (`routing.py`)") == "routing-cvrplib-and-tsplib-routingpy"
    with pytest.raises(AssertionError):
        test_every_path_a_document_cites_exists(doc)
    with pytest.raises(AssertionError):
        test_every_relative_link_of_a_document_resolves(doc)


# ----------------------------------------------------------------- bench/README.md: the benchmarks' manual

BENCH = ROOT / "bench"
BENCH_README = (BENCH / "README.md").read_text(encoding="utf-8")


def test_every_benchmark_script_has_a_section() -> None:
    """Tests that every bench/*.py script has a heading of bench/README.md naming it, and a row of its index table."""
    heads = re.findall(r"^## .*\(`(\w+\.py)`\)", BENCH_README, flags=re.M)
    rows = re.findall(r"^\| \[`(\w+\.py)`\]", BENCH_README, flags=re.M)
    scripts = sorted(p.name for p in BENCH.glob("*.py"))
    assert sorted(set(heads) | {"run_all.py"}) == scripts
    assert sorted(rows) == scripts


def test_every_option_bench_readme_shows_is_the_scripts() -> None:
    """Tests that each --option on a command line of bench/README.md is one the script named on that line defines."""
    unknown = []
    for script, rest in re.findall(r"bench/(\w+\.py)((?:[^\n]*\\\n)*[^\n]*)", BENCH_README):
        source = (BENCH / script).read_text(encoding="utf-8")
        for option in re.findall(r"(?<![\w-])(--[a-z][\w-]*)", rest):
            if script == "run_all.py":
                continue  # run_all passes every option but --only on to bench/paper.py
            if f'"{option}"' not in source:
                unknown.append(f"{script} {option}")
    assert unknown == []


def test_bench_readme_and_notes_name_no_issue_numbers() -> None:
    """Tests that the benchmarks' manual and notes describe things in words, not by issue numbers a reader cannot look up."""
    texts = {"bench/README.md": BENCH_README}
    texts |= {f"notes/{p.name}": p.read_text(encoding="utf-8") for p in (BENCH / "results" / "notes").glob("*.md")}
    assert sorted(name for name, t in texts.items() if re.search(r"\bissues? \d|\bissue-\d", t, flags=re.I)) == []


def test_make_bench_gives_each_benchmark_only_options_its_script_has() -> None:
    """Tests that each --option of bench/run_all.py's argument lists is defined by the script it goes to (a stale one ends make bench)."""
    tree = ast.parse((BENCH / "run_all.py").read_text(encoding="utf-8"))
    (table,) = [n.value for n in ast.walk(tree) if isinstance(n, ast.AnnAssign) and ast.unparse(n.target) == "BENCHMARKS"]
    assert isinstance(table, ast.Dict) and len(table.keys) >= 5
    unknown = []
    for entry in table.values:
        assert isinstance(entry, ast.Tuple)
        script = ast.unparse(entry.elts[0]).split(".")[0]
        source = (BENCH / f"{script}.py").read_text(encoding="utf-8")
        options = [c.value for c in ast.walk(entry.elts[1]) if isinstance(c, ast.Constant) and isinstance(c.value, str) and c.value.startswith("-")]
        unknown += [f"{script} {o}" for o in options if f'"{o}"' not in source]
    assert unknown == []


def test_every_module_has_its_line_in_the_architecture() -> None:
    """Tests that docs/ARCHITECTURE.md names every module: top-level ones in its table, a subpackage's in that package's paragraph."""
    arch = (ROOT / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")
    table = arch[arch.index("Top level (`mocct_smt/`)") :]
    table = table[: table.index("\n\n", table.index("| module |"))]
    missing = []
    for path in sorted((ROOT / "mocct_smt").rglob("*.py")):
        rel = path.relative_to(ROOT / "mocct_smt")
        if len(rel.parts) == 1:
            if f"| `{rel.name}` |" not in table:
                missing.append(str(rel))
        elif rel.name != "__init__.py" or rel.parts[0] == "engines":  # engines/__init__.py is the registry
            start = arch.index(f"`mocct_smt/{rel.parts[0]}/`")
            paragraph = arch[start : arch.index("\n\n", start)]
            if f"`{rel.name}`" not in paragraph:
                missing.append(str(rel))
    assert missing == []


def test_the_architecture_names_every_public_name() -> None:
    """Tests that docs/ARCHITECTURE.md's row for mocct_smt/__init__.py names every name of mocct_smt.__all__."""
    import mocct_smt

    arch = (ROOT / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")
    (row,) = [line for line in arch.splitlines() if line.startswith("| `__init__.py` | the public API")]
    assert sorted(n for n in mocct_smt.__all__ if f"`{n}`" not in row) == []


def test_every_make_target_a_document_names_is_the_makefiles() -> None:
    """Tests that each ``make TARGET`` a document gives (``make bench``, ``make pddl``, ...) is a target of the Makefile."""
    targets = set(re.findall(r"^([a-z][\w-]*):", (ROOT / "Makefile").read_text(encoding="utf-8"), flags=re.M))
    named = {m for doc in DOCUMENTS for m in re.findall(r"(?:^|`|\$ )make ([a-z][\w-]*)", doc.read_text(encoding="utf-8"), flags=re.M)}
    assert named and sorted(named - targets) == []


#: ``name=value`` in the documents that are not this package's options (dask-jobqueue, open()).
NOT_OUR_OPTIONS = {"jobs", "newline"}


def test_every_engine_option_the_documents_name_is_an_option() -> None:
    """Tests that each ``name=value`` option the documents give (``incremental=True``, ``close_gap=False``, ``step_budget=N``) is a parameter or an extra the package reads."""
    source = "".join(p.read_text(encoding="utf-8") for p in (ROOT / "mocct_smt").rglob("*.py"))
    docs = [ROOT / "README.md", ROOT / "encodings" / "README.md", ROOT / "docs" / "ARCHITECTURE.md", BENCH / "README.md"]
    named = {
        n for d in docs for n in re.findall(r"[`(, ](\w+)=(?:True|False|None|\"|'|\d|[A-Z]|k\b)", d.read_text(encoding="utf-8"))
    }
    assert {"incremental", "close_gap", "step_budget", "decompose"} <= named
    unknown = sorted(
        n for n in named - NOT_OUR_OPTIONS if not re.search(rf"\b{n}\s*:[^=\n]*=|\b{n}\s*=|[\"']{n}[\"']", source)
    )
    assert unknown == []
