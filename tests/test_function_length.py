"""No function or method of ``mocct_smt`` is longer than 120 lines (none is listed as an exception now).

A function's length is its ``def`` line to its last line, nested functions
included (decorators not). Nested functions and methods are checked on their
own too, under their qualified names (``Class.method``, ``outer.inner``).
"""

from __future__ import annotations

import ast
import functools
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "mocct_smt"

#: Most lines of a function.
LIMIT = 120

#: Exceptions while a long function is being split (none now): "path::qualified name" -> its length when listed.
#: An entry fails once its function is at most LIMIT lines (or gone): then delete it, so the list only
#: shrinks. It also fails if its function grows past the length listed.
ALLOWED: dict[str, int] = {}


def _functions(node: ast.AST, prefix: str = "") -> Iterator[tuple[str, int]]:
    """Every function and method under ``node``: (qualified name, length in lines)."""
    for child in ast.iter_child_nodes(node):
        if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
            name = prefix + child.name
            assert child.end_lineno is not None
            yield name, child.end_lineno - child.lineno + 1
            yield from _functions(child, name + ".")
        elif isinstance(child, ast.ClassDef):
            yield from _functions(child, prefix + child.name + ".")
        else:
            yield from _functions(child, prefix)


@functools.cache
def function_lengths() -> dict[str, int]:
    """"path::qualified name" -> length, for every function and method of the package."""
    out: dict[str, int] = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for name, length in _functions(tree):
            key = f"{rel}::{name}"
            # two definitions of one name (a property's setter, a redefinition): the longer one
            out[key] = max(length, out.get(key, 0))
    return out


def test_no_function_is_longer_than_the_limit() -> None:
    """Tests that every function and method of mocct_smt has at most LIMIT lines, but the allow-listed ones."""
    long = {k: n for k, n in function_lengths().items() if n > LIMIT and k not in ALLOWED}
    assert not long, (
        f"functions longer than {LIMIT} lines (split them into named helpers, issue 21):\n"
        + "\n".join(f"  {k}: {n} lines" for k, n in sorted(long.items()))
    )


def test_the_allow_list_only_shrinks() -> None:
    """Tests that every allow-listed function still exists, is still over LIMIT lines and has not grown."""
    lengths = function_lengths()
    problems = []
    for key, listed in sorted(ALLOWED.items()):
        now = lengths.get(key)
        if now is None:
            problems.append(f"  {key}: no such function any more; delete its entry from ALLOWED")
        elif now <= LIMIT:
            problems.append(f"  {key}: now {now} lines, within the limit of {LIMIT}; delete its entry from ALLOWED")
        elif now > listed:
            problems.append(f"  {key}: grew from {listed} to {now} lines; split it rather than raise its entry")
    assert not problems, "tests/test_function_length.py ALLOWED is out of date:\n" + "\n".join(problems)


def test_the_length_counts_nested_functions_and_methods() -> None:
    """Tests the measure on a small module: a method, a nested function and the outer one that holds it."""
    tree = ast.parse("class C:\n    def m(self):\n        def inner():\n            pass\n        return 1\n\n\ndef f():\n    return 2\n")
    assert dict(_functions(tree)) == {"C.m": 4, "C.m.inner": 2, "f": 2}
