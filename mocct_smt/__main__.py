"""``python -m mocct_smt``: the command line, as ``mocct-smt``."""

import sys

from .cli import main

sys.exit(main())
