"""``export-pddl``: an instance's ``domain.pddl`` and ``problem.pddl``, lifted (the default) or ground.

Above both exports: :mod:`~mocct_smt.pddl.lifted` and
:mod:`~mocct_smt.pddl.problem` build the problems, and
:mod:`~mocct_smt.pddl.writer` writes their texts.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path

from ..errors import OutputError
from ..io import write_atomic_many
from ..model import Instance
from .lifted import build_lifted
from .problem import build_task
from .writer import pddl_texts

__all__ = ["export_pddl"]


def export_pddl(
    inst: Instance,
    out_dir: str | Path,
    *,
    numeric: bool = False,
    ground: bool = False,
    warn: Callable[[str], None] | None = None,
) -> tuple[Path, Path]:
    """Write ``out_dir/domain.pddl`` and ``out_dir/problem.pddl``.

    By default the lifted export (:mod:`~mocct_smt.pddl.lifted`: the fixed
    domain, the instance in the problem); ``ground=True`` writes the ground
    export (:mod:`~mocct_smt.pddl.problem`). Under ``combine: max`` a
    :class:`UserWarning` says that the classical variants optimise the
    ``sum`` cost (the lifted numeric variant optimises ``max``).

    Parameters
    ----------
    inst
        The instance.
    out_dir
        The directory (created if missing).
    numeric
        Write the numeric-fluent variant (ENHSP) instead of the classical one.
    ground
        Write the ground export instead of the lifted one.
    warn
        Receives each warning; by default :func:`warnings.warn`.

    Returns
    -------
    tuple of Path
        The two files written.

    Raises
    ------
    GroundingCapError, PddlExportError
        When the instance cannot be written; nothing is written then.
    """
    if ground:
        task = build_task(inst, numeric=numeric)
        notes = task.warnings
        domain, problem = pddl_texts(task)
    else:
        lifted = build_lifted(inst, numeric=numeric)
        notes = lifted.warnings
        domain, problem = lifted.domain, lifted.problem
    for w in notes:
        if warn is None:
            warnings.warn(w, UserWarning, stacklevel=2)
        else:
            warn(w)
    out = Path(out_dir)

    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{out_dir}: cannot make the directory ({exc.strerror or exc.__class__.__name__})") from None
    paths = (out / "domain.pddl", out / "problem.pddl")
    # both staged before either is replaced: never a new domain with an old problem
    write_atomic_many([(paths[0], domain), (paths[1], problem)])
    return paths
