"""``python -m mocct_smt.batch``: the child process of one run (:mod:`.child`)."""

from .child import _child_main

if __name__ == "__main__":
    raise SystemExit(_child_main())
