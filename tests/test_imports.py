"""The package's import graph: no loops, and the layers of docs/ARCHITECTURE.md."""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "mocct_smt"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES: dict[str, Path] = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _import_nodes(tree: ast.Module, module_level: bool) -> Iterator[ast.Import | ast.ImportFrom]:
    """The imports that run: at module level (in ``if``/``try`` blocks too), or anywhere; never under TYPE_CHECKING."""
    stack: list[ast.AST] = list(tree.body)
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and _type_checking(node):
            stack.extend(node.orelse)
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        elif not module_level or isinstance(node, (ast.If, ast.Try, ast.With)):
            stack.extend(ast.iter_child_nodes(node))


def import_graph(module_level: bool = True) -> dict[str, set[str]]:
    """Module -> the package modules importing it runs.

    ``import a.b.c`` (or ``from a.b import c``) runs the packages ``a`` and
    ``a.b`` too, unless they hold the importer (a package's ``__init__`` has
    started before any of its modules).
    """
    graph: dict[str, set[str]] = {}
    for name, path in MODULES.items():
        is_package = path.name == "__init__.py"
        targets: set[str] = set()
        for node in _import_nodes(ast.parse(path.read_text(encoding="utf-8")), module_level):
            if isinstance(node, ast.Import):
                targets.update(a.name for a in node.names)
                continue
            if node.level:
                base = name.split(".")[: len(name.split(".")) - node.level + (1 if is_package else 0)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for a in node.names:
                sub = f"{target}.{a.name}"
                targets.add(sub if sub in MODULES else target)
        edges: set[str] = set()
        for target in targets:
            parts = target.split(".")
            for i in range(1, len(parts) + 1):
                prefix = ".".join(parts[:i])
                if prefix in MODULES and prefix != name and not name.startswith(prefix + "."):
                    edges.add(prefix)
        graph[name] = edges
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import loop of ``graph`` (its modules in order, the first repeated at the end), or None."""
    state: dict[str, int] = {}  # 1: on the path, 2: done
    path: list[str] = []

    def visit(v: str) -> list[str] | None:
        state[v] = 1
        path.append(v)
        for w in sorted(graph.get(v, ())):
            if state.get(w) == 1:
                return path[path.index(w):] + [w]
            if w not in state:
                found = visit(w)
                if found:
                    return found
        path.pop()
        state[v] = 2
        return None

    for v in sorted(graph):
        if v not in state:
            found = visit(v)
            if found:
                return found
    return None


@pytest.mark.parametrize("module_level", [True, False], ids=["module level", "every import"])
def test_the_package_has_no_import_loop(module_level: bool) -> None:
    """Tests that no module of mocct_smt imports itself through others, at module level or in a function."""
    assert find_cycle(import_graph(module_level)) is None


def test_the_cycle_finder_finds_a_loop() -> None:
    """Tests find_cycle on a graph with a loop and on one without."""
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None


def test_the_graph_sees_imports_in_functions_and_parent_packages() -> None:
    """Tests that the graph holds a known import made in a function, and the package a submodule import runs."""
    every = import_graph(module_level=False)
    assert "mocct_smt.api" in every["mocct_smt.cli"]  # cli imports api inside its commands
    assert "mocct_smt.engines" in every["mocct_smt.api"]
    assert "mocct_smt.goals" in import_graph()["mocct_smt.model"]  # `from .goals import ...`
    assert "mocct_smt.bounds" in every["mocct_smt.engines.astar"]  # `from ..bounds.heuristic import ...`


def test_bench_imports_nothing_from_tests() -> None:
    """Tests that no benchmark script imports the test suite (a benchmark must run without it)."""
    for path in sorted((PACKAGE.parent / "bench").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module:
                assert not node.module.startswith("tests"), f"{path.name} imports {node.module}"
            elif isinstance(node, ast.Import):
                assert not any(a.name.startswith("tests") for a in node.names), path.name


def _engine_modules() -> set[str]:
    """The modules that hold a registered engine (the registry's targets)."""
    from mocct_smt.engines import ENGINE_SPECS

    return {spec.target.split(":")[0] for spec in ENGINE_SPECS.values()}


def test_no_engine_imports_another_engine() -> None:
    """Tests that no engine module imports another engine's module, anywhere in it (engines compose through the
    registry, and share bounds/, search.py and decompose.py), so one engine's flaw cannot fool the engine that
    cross-checks it."""
    engines = _engine_modules()
    assert {"mocct_smt.engines.smt", "mocct_smt.engines.astar", "mocct_smt.engines.paper"} <= engines
    graph = import_graph(module_level=False)
    leaning = {m: sorted(graph[m] & (engines - {m})) for m in sorted(engines)}
    assert {m: deps for m, deps in leaning.items() if deps} == {}

