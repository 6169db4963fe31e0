"""The size limits of mocct-smt, defined once.

Every number an instance gives, and every size the toolkit builds, is bounded
here, so that no computation can overflow a float or grow without end. The
readers (:func:`mocct_smt.io.read_input`), the loader
(:mod:`mocct_smt.loader`), the goal parser, ``generate`` and the SMT export
refuse what is larger, with a message that states the limit.

Why these bounds make overflow impossible: every length an instance gives
(coordinate, travel cost, tail length, skim radius, overhead) is at most
``MAX_LENGTH`` = 1e15 in absolute value. A Euclidean distance is then at most
``2·√2·MAX_LENGTH`` and a hull perimeter at most ``8·MAX_LENGTH``; a shortest
path through a travel-cost matrix of ``n`` sites is at most ``(n − 1)·MAX_LENGTH``.
One robot's path in one step is at most three such terms plus three overheads,
and a plan's cost sums at most ``horizon × robots`` of them. Even with a
million sites, robots and steps that is below 1e40, far from the float maximum
(1.8e308); scaled by the SMT encoding's integer scale (1e6) it stays an exact
Python integer. Masses are at most ``MAX_MASS`` and a sum over a million
objects stays below 1e22.
"""

from __future__ import annotations

__all__ = [
    "MAX_DIGITS",
    "MAX_INPUT_BYTES",
    "MAX_GOAL_DIGITS",
    "MAX_LENGTH",
    "MAX_MASS",
    "MAX_MASS_DECIMALS",
    "MAX_NESTING",
    "MAX_OBJECTS",
    "MAX_ROBOTS",
    "MAX_SITES",
    "MAX_SMT_HORIZON",
    "MAX_SMT_SIZE",
]

#: Largest input file (instance, JSON plan, PDDL plan) any reader accepts; a
#: reader never reads more than this plus one byte, so ``/dev/zero`` or a huge
#: file is refused at once. Measured: a 4000-site (MAX_SITES) distances matrix
#: written in YAML flow style is 72 MiB with integer costs and 132 MiB with
#: three decimals (a 17-digit ``repr`` of every float would be 298 MiB).
MAX_INPUT_BYTES = 256 * 2**20
#: Largest absolute value of a coordinate, travel cost, tail length, skim radius or overhead.
MAX_LENGTH = 10**15
#: Largest mass or capacity.
MAX_MASS = 10**15
#: Masses and capacities are exact decimals with at most this many decimal
#: places (their common integer grid is then at most 10**MAX_MASS_DECIMALS).
MAX_MASS_DECIMALS = 30
#: Longest number (in digits) the readers convert at all; longer ones are refused unread.
MAX_DIGITS = 60
#: Longest integer literal (in digits) in a goal formula.
MAX_GOAL_DIGITS = 30
#: Deepest nesting of lists and mappings in an instance file (a valid one nests 4 deep).
MAX_NESTING = 32
#: Most sites (objects, goals, robot start sites) an instance may have: the
#: distance table holds MAX_SITES² entries (16 million: 128 MiB of ``array('d')`` rows).
MAX_SITES = 4_000
#: Most objects (and goals) and robots ``generate`` builds (its robots start at G1: no new sites).
MAX_OBJECTS = 2_000
MAX_ROBOTS = 1_000
#: Most steps the SMT-LIB export unrolls, and most step × action terms it writes.
#: Measured: 9 steps × 1218 actions (11 000 terms) take about 20 s and a 14 MB
#: file through pysmt, so 100 000 terms are minutes and over 100 MB: beyond
#: that an export does not finish in any reasonable time.
MAX_SMT_HORIZON = 10_000
MAX_SMT_SIZE = 100_000
