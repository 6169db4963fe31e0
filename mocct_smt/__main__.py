"""``python -m mocct_smt``: the command line, as ``mocct-smt``."""

from .cli import console

console()
