"""The SMT encoding of the step model (see ``encodings/README.md``).

:class:`Encoding` builds the constraints of a bounded horizon, one step at a
time, through a :class:`Terms` builder: :class:`Z3Terms` for the ``smt``
engine, :class:`PysmtTerms` for the SMT-LIB 2 export
(:func:`~mocct_smt.encode.smtlib.export_smtlib`).
"""

from .encoding import DEFAULT_SCALE, Action, Encoding
from .terms import PysmtTerms, Terms, Z3Terms

__all__ = ["DEFAULT_SCALE", "Action", "Encoding", "PysmtTerms", "Terms", "Z3Terms"]
