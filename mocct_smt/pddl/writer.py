"""Writing the UP problem as PDDL (``domain.pddl``, ``problem.pddl``).

UP's :class:`~unified_planning.io.PDDLWriter` writes the problem; the names
are the deterministic ones of :mod:`mocct_smt.pddl.names`, so the same
instance gives the same bytes on every run. The classical variant uses
``:conditional-effects`` and ``:action-costs`` and no numeric fluents (for
Fast Downward and SymK); the numeric variant (for ENHSP) keeps masses and
counts as numeric fluents.
"""

from __future__ import annotations

from typing import Any

from .problem import PddlTask

__all__ = ["lifted_texts", "pddl_texts"]


def pddl_texts(task: PddlTask) -> tuple[str, str]:
    """The domain and problem texts of a task.

    Parameters
    ----------
    task
        The task from :func:`~mocct_smt.pddl.problem.build_task`.

    Returns
    -------
    tuple of str
        ``(domain, problem)``.
    """
    writer = _writer_class()(task.problem)
    return writer.get_domain(), writer.get_problem()


def lifted_texts(problem: Any, numeric: bool) -> tuple[str, str]:
    """The domain and problem texts of a lifted UP problem (:mod:`~mocct_smt.pddl.lifted`).

    UP's ``PDDLWriter`` writes both; the domain is named ``mocct`` (or
    ``mocct-numeric``) whatever the problem's name, so that every
    instance's problem names one and the same domain file.

    Parameters
    ----------
    problem
        The :class:`unified_planning.model.Problem` of
        :func:`~mocct_smt.pddl.lifted.lifted_problem`.
    numeric
        Which variant it is.

    Returns
    -------
    tuple of str
        ``(domain, problem)``.
    """
    from .domains import DOMAIN_NAMES

    writer = _writer_class(lifted=True)(problem)
    auto = writer.auto_name()
    name = DOMAIN_NAMES[numeric]
    domain = writer.get_domain().replace(f"(domain {auto}-domain)", f"(domain {name})", 1)
    text = writer.get_problem().replace(f" (:domain {auto}-domain)", f" (:domain {name})", 1)
    return domain, text.replace(f"(problem {auto}-problem)", f"(problem {auto})", 1)


class _ExplicitValues:
    """The problem as the writer sees it, with ``initial_values`` being only
    the values set explicitly.

    UP's ``Problem.initial_values`` grounds every fluent over every tuple of
    objects to fill in the defaults, and the writer prints only the true and
    the numeric ones. The lifted export sets every numeric value and every
    true atom explicitly (the defaults are only ``false``), so the explicit
    values print the same text, without grounding ``nextmember`` over
    skim sets × sites² (millions of tuples on the larger instances)."""

    def __init__(self, problem: Any) -> None:
        self._problem = problem

    def __getattr__(self, name: str) -> Any:
        return getattr(self._problem, name)

    @property
    def initial_values(self) -> Any:
        return self._problem.explicit_initial_values


def _writer_class(lifted: bool = False) -> type:
    from unified_planning.io import PDDLWriter
    from unified_planning.io.pddl_writer import _get_pddl_name

    class _OrderedWriter(PDDLWriter):
        """UP's writer keeps the domain constants in sets, whose order changes
        from run to run (string hashing is salted); list them in the
        problem's object order instead, so the bytes are reproducible."""

        def _populate_domain_objects(self, obe: Any) -> None:
            super()._populate_domain_objects(obe)
            used: Any = getattr(self, "domain_objects")  # noqa: B009 - UP sets it untyped
            ordered: dict[Any, list[Any]] = {}
            for ut in sorted(used, key=lambda t: str(t.name)):
                members = used[ut]
                ordered[ut] = [o for o in self.problem.all_objects if o in members]
            self.domain_objects = ordered

        def auto_name(self) -> str:
            """The name UP's writer gives the problem (``NAME-problem``, ``NAME-domain``)."""
            return str(_get_pddl_name(self.problem, self.pddl_keywords))

    class _LiftedWriter(_OrderedWriter):
        def _write_problem(self, out: Any) -> None:
            real: Any = getattr(self, "problem")  # noqa: B009 - UP sets it untyped
            setattr(self, "problem", _ExplicitValues(real))  # noqa: B010
            try:
                super()._write_problem(out)
            finally:
                setattr(self, "problem", real)  # noqa: B010

    return _LiftedWriter if lifted else _OrderedWriter
