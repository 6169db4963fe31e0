"""SMT-LIB 2 export of the encoding, through pysmt, for re-checking by any solver.

The file asks one question: "is there a plan of at most ``N`` steps reaching
the goal, of scaled cost at most ``B``?" (``B`` omitted: of any cost). With
``B`` the ``smt`` engine's scaled optimum the answer must be ``sat``; with
``B - 1`` it must be ``unsat`` — the optimality proof, checked by a second
solver.

The commands are a :class:`pysmt.smtlib.script.SmtLibScript` (options, the
logic, the declarations in the order the encoding made its variables, the
assertions, ``check-sat``); the comment lines above them, which SMT-LIB has
no command for, say what the file asks. A subterm an assertion uses more
than once is written once, as a ``let`` (pysmt's DAG printer): the
encoding shares its terms (a site's mass, a robot's path), and printed as
trees they were written at every use (Figure 5 at n = 6: 4.9 MB as trees,
1.3 MB with ``let``; ``domains/paper/f3.yaml``: 27.7 MB and 3.8 MB).
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from math import floor
from typing import Any

from ..errors import InstanceError
from ..limits import MAX_SMT_HORIZON, MAX_SMT_SIZE
from ..model import Instance
from .encoding import DEFAULT_SCALE, Encoding
from .terms import PysmtTerms

__all__ = ["BOUNDS", "HINTS", "export_smtlib", "hint_lines", "scaled_bound"]


def scaled_bound(cost: float, scale: int = DEFAULT_SCALE) -> int:
    """A cost in distance units as an encoding bound: every plan costing at most ``cost`` fits."""
    # scaled plan costs round down, so floor keeps every plan of true cost <= cost
    return floor(cost * scale + 1e-9 * max(1.0, abs(cost) * scale))


#: the ``bounds`` of :func:`export_smtlib`: implied bounds stated in the file, or none
BOUNDS = ("static", "none")

#: the ``hints`` of :func:`export_smtlib`: a solver's own options, written at the top of the file.
#:
#: ``cvc5``: for ``QF_LIA`` cvc5 picks its SAT decisions by activity alone
#: (``decision=internal``); ``justification`` decides what the file's
#: assertions still need, so the goal and the frame axioms lead it to the
#: actions. On the Figure 5 n = 6 ``.below`` questions cvc5 decided 6/10
#: with it, 2/10 without (``bench/export_decide.py --solvers cvc5
#: cvc5-hints``). Other solvers do not know the option: SMT-LIB lets them
#: answer ``unsupported``; z3 prints an error (with the list of its
#: parameters), answers the question all the same and exits 1. So the hint
#: is asked for, never the default: the default file is for every solver.
#:
#: ``z3``: ``sat.smt`` answers the file with z3's SAT-based SMT core (its
#: SAT solver with the arithmetic and pseudo-Boolean theories inside it)
#: instead of the classic core. On the Figure 5 n = 6 ``.below`` questions
#: it was faster on the three seeds the classic core is slow on (seed 1:
#: 15 s against 39 s; seeds 6 and 9: 16 s against 26 s), within two seconds
#: on the others, slower on seed 0, and left seed 4 open at 60 s as the
#: classic core does (``bench/export_decide.py --solvers z3 z3-hints``). On
#: the physical scenarios' ``.below`` it was 4–9× slower
#: (``encodings/README.md``). It is no general gain, and it
#: is opt-in also because that core is the newer one: a z3 bug report
#: (Z3Prover/z3#7990, an incremental script; closed as fixed in a later z3)
#: tells of a wrong ``sat`` from it, and nothing here shows either way that
#: a file with one ``check-sat`` is safe from such bugs. The engine keeps the
#: classic core. cvc5 answers ``unsupported`` to the line and goes on.
HINTS: dict[str, tuple[tuple[str, str], ...]] = {
    "cvc5": ((":decision", "justification"),),
    "z3": ((":sat.smt", "true"),),
}

#: the names of the ``let`` terms the export writes (free variables are never renamed: a name taken is skipped)
LET_NAMES = "t%d"


def _option_commands(hints: str | None) -> Iterator[Any]:
    from pysmt.smtlib import commands
    from pysmt.smtlib.script import SmtLibCommand

    for option, value in HINTS[hints] if hints is not None else ():
        yield SmtLibCommand(commands.SET_OPTION, [option, value])


def hint_lines(hints: str | None) -> str:
    """The option lines :func:`export_smtlib` writes for ``hints`` (a key of :data:`HINTS`, or None: none)."""
    return "".join(cmd.serialize_to_string() + "\n" for cmd in _option_commands(hints))


def export_smtlib(
    inst: Instance, horizon: int, bound: int | None = None, *, scale: int = DEFAULT_SCALE, bounds: str = "static",
    hints: str | None = None,
) -> str:
    """The encoding of ``inst`` over ``horizon`` steps as an SMT-LIB 2 script.

    Parameters
    ----------
    inst
        The instance.
    horizon
        Number of steps (plans may use fewer: idle steps come last).
    bound
        Upper bound on the scaled plan cost (see :func:`scaled_bound`), or
        ``None`` for a pure reachability question.
    scale
        Scaled units per distance unit.
    bounds
        ``"static"`` (the default): the file also states the encoding's
        admissible lower bounds on step costs and on the remaining cost
        (:meth:`~mocct_smt.encode.Encoding.remaining_bounds`), implied
        constraints that leave the answer unchanged and give every solver's
        arithmetic something to prune with; ``"none"``: the encoding alone.
    hints
        ``None`` (the default): a file for every solver; a key of
        :data:`HINTS` (``"cvc5"``, ``"z3"``): that solver's options are set at the top
        of the file. They change how it searches, never the question.

    Returns
    -------
    str
        The script, ending in ``(check-sat)`` and ``(exit)``.

    Raises
    ------
    InstanceError
        When the horizon exceeds :data:`~mocct_smt.limits.MAX_SMT_HORIZON`, or
        horizon × actions exceeds :data:`~mocct_smt.limits.MAX_SMT_SIZE`: such
        a file cannot be built in memory.
    """
    if horizon > MAX_SMT_HORIZON:
        raise InstanceError(
            inst.source, "horizon",
            f"the SMT-LIB export unrolls at most {MAX_SMT_HORIZON} steps, got {horizon} "
            "(give a smaller horizon, or --horizon)",
        )
    if bounds not in BOUNDS:
        raise ValueError(f"bounds must be one of {', '.join(BOUNDS)}, got {bounds!r}")
    if hints is not None and hints not in HINTS:
        raise ValueError(f"hints must be one of {', '.join(HINTS)}, got {hints!r}")
    terms = PysmtTerms()
    enc = Encoding(inst, terms, scale, static_bounds=bounds == "static", earliest=bounds == "static")
    size = horizon * max(1, len(enc.actions))
    if size > MAX_SMT_SIZE:
        raise InstanceError(
            inst.source, "horizon",
            f"the SMT-LIB export would write {horizon} steps x {len(enc.actions)} actions = {size} "
            f"action terms, more than its limit {MAX_SMT_SIZE} (give a smaller horizon, or --horizon)",
        )
    for _ in range(horizon):
        enc.add_step()
    goal = terms.lit(enc.goal(horizon))
    if bounds == "static":
        enc.remaining_bounds(True)  # the goal is asserted: the bounds need no literal
    out = io.StringIO()
    out.write(_header(inst, horizon, bound, scale, bounds, hints))
    _serialize(_script(terms, enc.assertions + [goal] + _budget(terms, enc, bound), _logic(inst), hints), terms.env, out)
    return out.getvalue()


def _logic(inst: Instance) -> str:
    return "QF_LIRA" if inst.goal_uses_mass else "QF_LIA"


def _budget(terms: PysmtTerms, enc: Encoding, bound: int | None) -> list[Any]:
    """The question's budget, ``total <= bound`` (none without a bound)."""
    return [] if bound is None else [terms.mgr.LE(enc.total(), terms.mgr.Int(bound))]


def _header(inst: Instance, horizon: int, bound: int | None, scale: int, bounds: str, hints: str | None) -> str:
    """The comment lines that say what the file asks (SMT-LIB has no command for them)."""
    lines = [f"; mocct-smt encoding of '{inst.name}', horizon {horizon}, scale {scale}"]
    if bound is not None:
        lines.append(f"; question: a plan of scaled cost <= {bound} (= {bound / scale:.6f} distance units)?")
    implied = " (implied lower bounds on step and remaining costs; actions as early as they can be)"
    lines.append(f"; bounds: {bounds}" + (implied if bounds == "static" else ""))
    if hints is not None:
        lines.append(f"; hints: {hints}'s own options (other solvers may answer unsupported, or print an error, and go on)")
    return "".join(line + "\n" for line in lines)


def _serialize(script: Any, env: Any, out: io.StringIO) -> None:
    """Write ``script`` with ``let`` terms (:class:`~pysmt.smtlib.printers.SmtDagPrinter`).

    A subterm used twice in one assertion is written once, as a ``let``,
    where the tree printer wrote it at every use. pysmt's printer walks
    through the *global* environment; the encoding's terms live in the
    private environment ``env``, which is made the global one while the
    script is written, so that the walkers' memo tables go with the encoding.
    """
    from pysmt.environment import pop_env, push_env
    from pysmt.smtlib.printers import quote

    push_env(env)
    try:
        printer = _dag_printer(out, {quote(s.symbol_name()) for s in script.get_declared_symbols()})
        for cmd in script:
            cmd.serialize(printer=printer)
            out.write("\n")
    finally:
        pop_env()


def _dag_printer(out: io.StringIO, names: set[str]) -> Any:
    """pysmt's DAG printer, naming only the subterms an assertion uses more than once.

    pysmt's :class:`~pysmt.smtlib.printers.SmtDagPrinter` names every
    compound subterm by a ``let``, used once or not: on the small files that
    made the text longer than the tree printer's (a third more on
    ``ex11-split``). Here a subterm used once is written in place, so the
    text is never longer than the tree's but by the ``let`` of a shared one.
    pysmt's ``printer`` also collects each assertion's free variables, so as
    to give no ``let`` a variable's name: a walk over the assertion that
    took a sixth of the printing. The script declares every variable its
    assertions use, so the declared names serve every assertion.
    """
    from pysmt.smtlib.printers import SmtDagPrinter

    class DagPrinter(SmtDagPrinter):
        uses: dict[Any, int]

        def printer(self, f: Any) -> None:
            # pysmt 0.9.6's SmtDagPrinter.printer, with the declared names and the uses of each subterm
            self.openings, self.name_seed, self.names, self.uses = 0, 0, names, _uses(f)
            self.write(self.walk(f))
            self.write(")" * self.openings)

        def walk_nary(self, formula: Any, args: Any, operator: str) -> str:
            if self.uses.get(formula, 0) > 1:
                return str(super().walk_nary(formula, args, operator))
            return f"({operator} {' '.join(args)})"

    return DagPrinter(out, template=LET_NAMES)


def _uses(root: Any) -> dict[Any, int]:
    """How many times each subterm of ``root`` is an argument of another (over distinct parents)."""
    uses: dict[Any, int] = {}
    seen = {root}
    stack = [root]
    while stack:
        for arg in stack.pop().args():
            uses[arg] = uses.get(arg, 0) + 1
            if arg not in seen:
                seen.add(arg)
                stack.append(arg)
    return uses


def _script(terms: PysmtTerms, assertions: list[Any], logic: str, hints: str | None) -> Any:
    """The commands: the solver's options (before ``set-logic``: some may be set in start mode only), the logic,
    the variables in the order they were made, the assertions, ``check-sat`` and ``exit``."""
    from pysmt.smtlib import commands
    from pysmt.smtlib.script import SmtLibCommand, SmtLibScript

    script = SmtLibScript()
    for cmd in _option_commands(hints):
        script.add_command(cmd)
    script.add(commands.SET_LOGIC, [logic])
    for name, _ in terms.declared:
        script.add(commands.DECLARE_FUN, [terms.mgr.get_symbol(name)])
    for f in assertions:
        script.add_command(SmtLibCommand(commands.ASSERT, [f]))
    script.add(commands.CHECK_SAT, [])
    script.add(commands.EXIT, [])
    return script
