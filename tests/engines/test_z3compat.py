"""The z3 workarounds of mocct_smt/engines/z3compat.py: still there, and for the installed z3 version."""

from __future__ import annotations

import gc
import re
import sys
import tomllib
from pathlib import Path

import pytest
import z3

from mocct_smt.engines import z3compat
from mocct_smt.engines.z3compat import Context

ROOT = Path(__file__).resolve().parents[2]


def _pinned() -> str:
    """The z3-solver version pinned in pyproject.toml (``z3-solver==X``)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    (pin,) = [d for d in project["dependencies"] if d.replace(" ", "").startswith("z3-solver==")]
    return pin.split("==", 1)[1].strip()


def test_the_installed_z3_is_the_one_the_workarounds_were_written_for() -> None:
    """Tests that the installed z3 is z3compat.WRITTEN_FOR, the pinned version, and the version its docstring names.

    On an upgrade of z3 this fails: check every helper of z3compat against
    the new version, then update WRITTEN_FOR, the docstring and the pin.
    """
    assert z3.get_version_string() == z3compat.WRITTEN_FOR
    assert _pinned().startswith(z3compat.WRITTEN_FOR + ".") or _pinned() == z3compat.WRITTEN_FOR
    assert z3compat.__doc__ is not None
    assert re.search(rf"z3-solver {re.escape(_pinned())}\b", z3compat.__doc__)
    assert f'"{z3compat.WRITTEN_FOR}"' in z3compat.__doc__


def test_what_the_workarounds_rely_on_is_still_in_z3() -> None:
    """Tests that z3's global table of propagators, its numbering, the callback handle and the raw C calls are there."""
    assert z3compat.missing() == []


def test_released_propagators_leave_the_table_numbered_as_z3_numbers_it() -> None:
    """Tests that a released propagator's entry is replaced, not deleted, so the next number is a new one."""
    solver = z3.Solver(ctx=z3.Context())
    first = z3compat._Probe(solver)
    table = z3.z3._prop_closures
    z3compat.release_propagators(solver)
    assert isinstance(table.bases[first.id], z3compat._Released)
    second = z3compat._Probe(z3.Solver(ctx=z3.Context()))
    assert second.id == first.id + 1 and table.bases[second.id] is second
    z3compat.release_propagators(second.solver)


def test_model_truth_reads_a_model_as_model_eval_does() -> None:
    """Tests the C-API truth test against z3's own evaluation (an unassigned Boolean is false)."""
    ctx = z3.Context()
    a, b, c = z3.Bools("a b c", ctx=ctx)
    solver = z3.Solver(ctx=ctx)
    solver.add(a, z3.Not(b))
    assert solver.check() == z3.sat
    holds = z3compat.model_truth(solver.model())
    assert (holds(a), holds(b), holds(c)) == (True, False, False)
    assert z3compat.ast_key(a) == z3compat.ast_key(z3.Bool("a", ctx=ctx))  # hash-consed: one term
    assert z3.simplify(z3compat.negation(a)).eq(z3.Not(a))


def _cut_short(context_class: type[z3.Context], monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """A context whose construction a Ctrl-C cuts short before it is made; what Python then reports as ignored."""
    ignored: list[str] = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: ignored.append(f"{u.exc_type.__name__} in {u.object}"))

    def interrupted(conf: object) -> object:
        raise KeyboardInterrupt

    monkeypatch.setattr(z3.z3, "Z3_mk_context_rc", interrupted)
    with pytest.raises(KeyboardInterrupt):
        context_class()
    gc.collect()
    return ignored


def test_a_context_cut_short_by_ctrl_c_fails_in_del_in_plain_z3(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests the premise of Context: plain z3's half-made context fails in ``__del__`` (reported as ignored)."""
    ignored = _cut_short(z3.Context, monkeypatch)
    assert len(ignored) == 1 and ignored[0].startswith("AttributeError in <function Context.__del__")


def test_a_context_cut_short_by_ctrl_c_is_dropped_quietly(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that z3compat.Context, cut short by a Ctrl-C, is dropped with nothing printed."""
    assert _cut_short(Context, monkeypatch) == []
    monkeypatch.undo()
    assert Context().owner is True  # made in full, it owns (and deletes) its C context
