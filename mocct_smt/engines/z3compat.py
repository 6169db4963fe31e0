"""Every use of z3's internals by the ``smt`` engine, in one place.

Written for **z3-solver 5.4.1.0** (the version pinned in ``pyproject.toml``;
``z3.get_version_string()`` says ``"5.4.1"``: :data:`WRITTEN_FOR`). Each helper
here relies on something z3's Python API does not promise:

* the module-global table of user propagators (``z3.z3._prop_closures``, a
  ``PropClosures`` whose ``bases`` maps a propagator's number to it, numbered
  ``len(bases) + 3`` on insertion) that nothing ever empties
  (:func:`release_propagators`);
* the callback handle that ``UserPropagateBase`` keeps in its attribute
  ``cb`` while z3 is inside a callback (:func:`add_raw_fixed`,
  :class:`Justification`);
* raw C-API calls through ``z3.z3core`` in place of the wrapper's Python
  objects: the ``fixed`` callback's ctypes type ``Z3_fixed_eh``,
  ``Z3_solver_propagate_fixed``, ``Z3_solver_propagate_consequence``,
  ``Z3_mk_not``, ``Z3_model_eval`` and ``Z3_interrupt``, and a term's
  address (``as_ast().value``) as its identity (z3 hash-conses terms);
* ``Context.__del__`` reading the attribute ``owner``, which ``__init__``
  sets only after it made the context (:class:`Context`);
* the addresses of ``Z3_solver_propagate_fixed``, ``Z3_solver_propagate_decide``,
  ``Z3_solver_next_split`` and ``Z3_solver_propagate_consequence`` (the ctypes functions ``z3.z3core``'s wrappers
  keep as the ``f`` of their ``_elems`` default argument), for the
  compiled trail's C callbacks (:func:`c_callbacks`), and the propagator's
  number ``UserPropagateBase.id`` as the ``user_ctx`` z3 calls them with.

:func:`missing` lists what of this is gone from the installed z3, and
``tests/engines/test_z3compat.py`` fails when it is not empty or when the
installed version is not :data:`WRITTEN_FOR`: an upgrade of z3 is noticed,
and this module (and only this module) is checked against the new version.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable, Sequence
from typing import Any

import z3

__all__ = [
    "WRITTEN_FOR",
    "Context",
    "Justification",
    "add_raw_fixed",
    "ast_key",
    "c_callbacks",
    "interrupt_from_callback",
    "missing",
    "model_truth",
    "negation",
    "release_propagators",
]

#: The z3 version (``z3.get_version_string()``) these workarounds were written for.
WRITTEN_FOR = "5.4.1"

_core = z3.z3core

#: The raw C-API functions used here.
_C_FUNCTIONS = (
    "Z3_fixed_eh",
    "Z3_solver_propagate_fixed",
    "Z3_solver_propagate_consequence",
    "Z3_mk_not",
    "Z3_model_eval",
    "Z3_interrupt",
    "Z3_solver_propagate_decide",
    "Z3_solver_next_split",
)


class Context(z3.Context):
    """z3's context, whose construction a Ctrl-C may cut short without noise.

    ``z3.Context.__init__`` sets ``owner`` only after it made the C context;
    a :class:`KeyboardInterrupt` landing before that leaves an object whose
    ``__del__`` then fails on the missing attribute, and Python prints
    "Exception ignored in: <function Context.__del__ ...>" on the solve's
    stderr. Here ``owner`` is ``False`` until ``__init__`` says otherwise:
    such a half-made context is dropped quietly (a C context made just before
    the interrupt leaks, once).
    """

    owner = False


def missing() -> list[str]:
    """What this module relies on that the installed z3 no longer has (empty: all there).

    Builds one propagator on a fresh solver to check the global table's
    shape and numbering and the ``cb`` attribute, then releases it.
    """
    gone = [f"z3.z3core.{name}" for name in _C_FUNCTIONS if not hasattr(_core, name)]
    for name in ("Z3_solver_propagate_fixed", "Z3_solver_propagate_decide", "Z3_solver_next_split",
                 "Z3_solver_propagate_consequence"):
        try:
            _c_function(name)
        except (AttributeError, IndexError, TypeError):
            gone.append(f"z3.z3core.{name}'s ctypes function (its _elems.f)")
    if not hasattr(z3.z3, "_prop_closures"):
        return [*gone, "z3.z3._prop_closures"]
    solver = z3.Solver(ctx=z3.Context())
    probe = _Probe(solver)
    table = getattr(z3.z3, "_prop_closures", None)
    bases = getattr(table, "bases", None)
    if not isinstance(bases, dict):
        gone.append("z3.z3._prop_closures.bases (a dict)")
    else:
        if bases.get(getattr(probe, "id", None)) is not probe:
            gone.append("UserPropagateBase.id as the key of z3.z3._prop_closures.bases")
        elif probe.id != len(bases) + 2:
            gone.append("the numbering of z3.z3._prop_closures (len(bases) + 3 on insertion)")
    if "owner" not in z3.Context.__del__.__code__.co_names:
        gone.append("z3.Context.__del__ reading self.owner")
    if "cb" not in vars(probe):
        gone.append("UserPropagateBase.cb")
    if not hasattr(probe, "solver"):
        gone.append("UserPropagateBase.solver")
    release_propagators(solver)
    return gone


class _Probe(z3.UserPropagateBase):
    """The smallest propagator (for :func:`missing`)."""

    def push(self) -> None:
        pass

    def pop(self, num_scopes: int) -> None:
        pass

    def fresh(self, new_ctx: Any) -> Any:
        return _Probe(None, new_ctx)


def ast_key(term: Any) -> int:
    """``term``'s identity: the address of its z3 term (z3 hash-conses terms; keep ``term`` alive)."""
    return int(term.as_ast().value)


def negation(term: Any) -> Any:
    """``Not(term)`` by one C call (no Python-side checks)."""
    return z3.BoolRef(_core.Z3_mk_not(term.ctx.ref(), term.ast), term.ctx)


def add_raw_fixed(prop: Any, solver: Any, fixed: Callable[[int, bool], None]) -> Any:
    """Register ``fixed(key, value)`` as ``prop``'s ``fixed`` callback, without the wrapper's objects.

    z3's Python wrapper builds two expression objects per fixed literal; with
    hundreds of thousands of them that overhead dominated. The raw callback
    gets the literal's and the value's addresses: ``key`` is the literal's
    :func:`ast_key`, ``value`` whether it is ``true``. While ``fixed`` runs,
    ``prop.cb`` is z3's callback handle, as in the wrapper's own callbacks
    (``propagate``, ``conflict`` and ``next_split`` need it). ``fixed`` must
    not raise (ctypes would print and drop the exception).

    Returns the handle to keep alive as long as the solver (ctypes frees a
    callback whose object is collected).
    """
    true = z3.BoolVal(True, solver.ctx)
    true_ptr = true.as_ast().value

    def raw(_ctx: Any, cb: Any, key: int, value: int) -> None:
        old = prop.cb
        prop.cb = cb
        try:
            fixed(key, value == true_ptr)
        finally:
            prop.cb = old

    handle = _core.Z3_fixed_eh(raw)
    _core.Z3_solver_propagate_fixed(prop.ctx_ref(), solver.solver, handle)
    return (handle, true)


def c_callbacks(prop: Any, solver: Any) -> tuple[dict[str, int], Any]:
    """What the compiled trail (:mod:`mocct_smt.core._trail`) needs to register C callbacks for ``prop``.

    Returns the addresses (``prop_id``: the number z3 passes the callbacks,
    ``ctx``, ``solver``, ``true_ptr`` and the three C-API functions), and a
    handle to keep alive as long as the solver (z3's ``true``).
    """
    true = z3.BoolVal(True, solver.ctx)

    def address(name: str) -> int:
        return int(ctypes.cast(_c_function(name), ctypes.c_void_p).value or 0)

    return {
        "prop_id": int(prop.id),
        "ctx": int(prop.ctx_ref().value),
        "solver": int(solver.solver.value),
        "true_ptr": int(true.as_ast().value),
        "set_fixed": address("Z3_solver_propagate_fixed"),
        "set_decide": address("Z3_solver_propagate_decide"),
        "next_split": address("Z3_solver_next_split"),
        "consequence": address("Z3_solver_propagate_consequence"),
    }, true


def _c_function(name: str) -> Any:
    """The ctypes function of the C-API function ``name`` (z3core's wrapper keeps it as its ``_elems.f``)."""
    return getattr(_core, name).__defaults__[-1].f


def interrupt_from_callback(prop: Any) -> None:
    """Stop the check ``prop`` is called back from (its caller then sees ``unknown``)."""
    _core.Z3_interrupt(prop.ctx_ref())


_NO_ASTS = (z3.Ast * 0)()


class Justification:
    """Literals that justify several consequences, converted once (inside one ``fixed`` callback).

    ``prop.propagate(e, lits)`` converts ``lits`` on every call; a cut of
    many actions by the same literals paid that for each.
    """

    def __init__(self, prop: Any, lits: Sequence[Any]) -> None:
        self._ref = prop.ctx_ref()
        self._cb = ctypes.c_void_p(prop.cb)
        self._n = len(lits)
        self._arr = (z3.Ast * len(lits))(*[x.ast for x in lits])

    def propagate(self, consequence: Any) -> None:
        """``consequence`` holds, by these literals."""
        _core.Z3_solver_propagate_consequence(
            self._ref, self._cb, self._n, self._arr, 0, _NO_ASTS, _NO_ASTS, consequence.ast
        )


def model_truth(model: Any) -> Callable[[Any], bool]:
    """The truth test of ``model``, completed (an unassigned Boolean is false).

    Each term is evaluated by one call of z3's C API, without building Python
    expressions: ``model.eval`` on every action literal took a tenth of a
    proof's time. z3 hash-conses terms, so a true value is z3's ``true``.
    """
    ctx = model.ctx
    ref = ctx.ref()
    true = z3.BoolVal(True, ctx)  # kept alive while the test is
    true_ptr = true.as_ast().value
    m = model.model
    out = (z3.Ast * 1)()

    def holds(v: Any) -> bool:
        if not _core.Z3_model_eval(ref, m, v.as_ast(), True, out):
            raise z3.Z3Exception("failed to evaluate expression in the model")
        return bool(out[0].value == true_ptr)

    return holds


def release_propagators(solver: Any) -> None:
    """Let go of the user propagators z3's Python API holds for ``solver``, once it is done.

    ``z3.UserPropagateBase`` registers every propagator in a module-global
    table (``z3.z3._prop_closures``) that nothing ever empties, so each
    propagator, and through it the solver, its context and every term and
    memo table of a solve, stayed alive for the life of the process: about
    25 MB per small solve, gigabytes over a test session or a long-lived
    caller.

    The solver is reset first, while its propagator still answers z3's
    ``pop`` callbacks (z3 pops the search's scopes then, or when the solver
    is freed, possibly after an interrupted check); the table entry is then
    replaced by :class:`_Released`, which answers any late ``push``/``pop``.
    Entries are replaced rather than deleted: z3 numbers a new entry
    ``len(table) + 3``, so a deletion would hand a live propagator's number
    to the next one.

    Parameters
    ----------
    solver
        The z3 solver the propagators were made for; no check on it may be
        running (the caller joins the check's thread first). It is empty
        afterwards (read its statistics before).
    """
    table = getattr(z3.z3, "_prop_closures", None)
    if table is None:
        return
    keys = [k for k, p in list(table.bases.items()) if getattr(p, "solver", None) is solver]
    if not keys:
        return
    solver.reset()
    for key in keys:
        detach = getattr(table.bases[key], "detach", None)
        if detach is not None:
            detach()  # the compiled trail's C callbacks forget it
        table.bases[key] = _Released()


class _Released:
    """What z3's table of propagators holds for a finished solve: late ``push``/``pop`` do nothing."""

    solver = None
    cb: Any = None

    def push(self) -> None:
        pass

    def pop(self, num_scopes: int) -> None:
        pass
