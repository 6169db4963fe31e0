# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""The compiled step builder of operator decomposition: the loops of
:class:`mocct_smt.engines.decompose.StepDecomposition` on C arrays.

It generates the same partial steps in the same order as the Python class
(its reference: tests/core/test_compiled.py requires equal children on random
states and equal optima and expansion counts in search), so a search with
either makes the same expansions. What differs is only the representation:

* each unit's operations are rows of C arrays (cost, source and destination
  site bitmasks as ``uint64``, label code), sorted by cost once per state;
* a twin group's label ``(0,)``, ``(1, i)``, ``(2, g, i)`` is an ``int64``
  code with the same order (``kind << 60 | (g + 1) << 40 | i``), so the
  label test is one integer comparison;
* the rules between units are bitmask tests on ``uint64``, which is why the
  builder needs at most 64 sites and 64 robots
  (:func:`mocct_smt.core.compiled_applies`; larger instances keep the Python
  builder).

The units' options themselves still come from
:func:`mocct_smt.steps.unit_options` (Python), once per expanded state.
"""

from libc.stdint cimport int64_t, uint64_t
from libc.stdlib cimport free, malloc

from ..deadline import current
from ..steps import State, unit_options
from .partial import PartialStep

cdef double INF = float("inf")
cdef int64_t IDLE_CODE = 0

cdef object _tuple_new = tuple.__new__


cdef class _Rows:
    """The operations of one unit in one state, cheapest first, on C arrays."""

    cdef Py_ssize_t count
    cdef double* cost
    cdef uint64_t* src
    cdef uint64_t* dst
    cdef int64_t* label
    cdef int* dest
    cdef int* r0
    cdef int* r1
    cdef list ops      # the Operation of each row
    cdef list moved    # the objects each row moves (a tuple)
    cdef list dest_obj  # the destination as a Python int (shared by the new tuples)

    def __cinit__(self, Py_ssize_t count):
        self.count = count
        n = count if count > 0 else 1
        self.cost = <double*> malloc(n * sizeof(double))
        self.src = <uint64_t*> malloc(n * sizeof(uint64_t))
        self.dst = <uint64_t*> malloc(n * sizeof(uint64_t))
        self.label = <int64_t*> malloc(n * sizeof(int64_t))
        self.dest = <int*> malloc(n * sizeof(int))
        self.r0 = <int*> malloc(n * sizeof(int))
        self.r1 = <int*> malloc(n * sizeof(int))
        if (not self.cost or not self.src or not self.dst or not self.label or not self.dest
                or not self.r0 or not self.r1):
            raise MemoryError()
        self.ops = []
        self.moved = []
        self.dest_obj = []

    def __dealloc__(self):
        free(self.cost)
        free(self.src)
        free(self.dst)
        free(self.label)
        free(self.dest)
        free(self.r0)
        free(self.r1)


cdef inline int64_t _code(int kind, int group, Py_ssize_t rank):
    """The order-preserving code of the label ``(kind, rank)`` or ``(kind, group, rank)``."""
    return (<int64_t> kind << 60) | (<int64_t> (group + 1) << 40) | <int64_t> rank


cdef class CStepDecomposition:
    """The steps leaving one state, generated robot by robot: the compiled
    :class:`~mocct_smt.engines.decompose.StepDecomposition` (same arguments,
    same children in the same order; twin labels as integer codes).
    """

    cdef readonly object state
    cdef readonly int n
    cdef readonly int n_groups
    cdef bint combine_max
    cdef int slot[64]
    cdef list solo        # per robot: its solo _Rows
    cdef list pair_q      # per robot r: the partners q > r of its pair units
    cdef list pair_rows   # per robot r: the _Rows of each of those pair units
    cdef uint64_t full

    def __init__(self, inst, state, classes=None, bint symmetry=True):
        cdef int n = inst.n_robots
        cdef int r, i
        if n > 64 or inst.n_sites > 64:
            raise ValueError("the compiled step builder takes at most 64 sites and 64 robots")
        self.state = state
        self.n = n
        self.combine_max = inst.combine.value == "max"
        self.full = (<uint64_t> 1 << n) - 1 if n < 64 else <uint64_t> 0xFFFFFFFFFFFFFFFF
        objs_at = {}
        for o, site in enumerate(state.obj_site):
            objs_at.setdefault(site, []).append(o)
        for r in range(64):
            self.slot[r] = -1
        self.n_groups = 0
        if symmetry and classes is not None:
            members = {}
            for r in range(n):
                if state.partner[r] == r:
                    members.setdefault((classes[r], state.robot_pos[r]), []).append(r)
            i = 0
            for g in members.values():
                if len(g) > 1:
                    for r in g:
                        self.slot[r] = i
                    i += 1
            self.n_groups = i
        guard = current()  # the search's deadline (best_first makes it active)
        options = unit_options(inst, state)
        self.solo = [self._rows(options.get((r,), []), 1, -1, objs_at, guard) for r in range(n)]
        self.pair_q = [[] for _ in range(n)]
        self.pair_rows = [[] for _ in range(n)]
        for unit, opts in sorted(options.items()):
            if len(unit) == 2:
                r, q = unit
                self.pair_q[r].append(q)
                self.pair_rows[r].append(self._rows(opts, 2, self.slot[q], objs_at, guard))

    cdef _Rows _rows(self, list opts, int kind, int group, dict objs_at, object guard):
        """The rows of one unit's options, cheapest first (stable, as the Python builder's sort)."""
        cdef Py_ssize_t k = len(opts), i, j
        cdef list costs = []
        cdef double c, x
        for i in range(k):
            if not i & 1023:
                guard.check()
            lengths = opts[i].lengths
            if self.combine_max:
                c = -INF
                for x in lengths:
                    if x > c:
                        c = x
            else:
                c = 0.0
                for x in lengths:
                    c += x
            costs.append(c)
        order = sorted(range(k), key=costs.__getitem__)
        guard.check()
        cdef _Rows rows = _Rows(k)
        cdef uint64_t src
        for j in range(k):
            i = order[j]
            opt = opts[i]
            op = opt.op
            src = 0
            moved = []
            for site in op.sources:
                src |= <uint64_t> 1 << <int> site
                moved.extend(objs_at[site])
            rows.cost[j] = costs[i]
            rows.src[j] = src
            rows.dst[j] = <uint64_t> 1 << <int> op.dest
            rows.label[j] = _code(kind, group, j)
            rows.dest[j] = op.dest
            robots = op.robots
            rows.r0[j] = robots[0]
            rows.r1[j] = robots[1] if len(robots) == 2 else -1
            rows.ops.append(op)
            rows.moved.append(tuple(moved))
            rows.dest_obj.append(op.dest)
        return rows

    def root(self):
        """The empty partial step: nobody decided yet."""
        return _tuple_new(PartialStep, (0, 0, 0, 0.0, (), (IDLE_CODE,) * self.n_groups, self.state))

    cdef object _join(self, tuple p, uint64_t decided, _Rows rows, Py_ssize_t j, tuple labels):
        """``p`` with row ``j`` of ``rows`` committed (its robots now decided)."""
        cdef tuple s = <tuple> p[6]
        cdef list obj = list(<tuple> s[0])
        cdef list pos = list(<tuple> s[1])
        cdef list partner = list(<tuple> s[2])
        dest = rows.dest_obj[j]
        for o in <tuple> rows.moved[j]:
            obj[o] = dest
        cdef int r = rows.r0[j]
        cdef int q = rows.r1[j]
        cdef int mate
        if q < 0:
            pos[r] = dest
            mate = partner[r]
            if mate != r:
                # the pair splits; the partner stays where it is, solo
                partner[mate] = mate
                partner[r] = r
        else:
            pos[r] = dest
            pos[q] = dest
            partner[r] = q
            partner[q] = r
        cdef double pc = p[3]
        cdef double rc = rows.cost[j]
        cdef double cost
        if self.combine_max:
            cost = rc if rc > pc else pc
        else:
            cost = pc + rc
        nxt = _tuple_new(State, (tuple(obj), tuple(pos), tuple(partner)))
        cdef uint64_t psrc = p[1]
        cdef uint64_t pdst = p[2]
        return _tuple_new(PartialStep, (
            decided, psrc | rows.src[j], pdst | rows.dst[j], cost,
            (<tuple> p[4]) + (rows.ops[j],), labels, nxt,
        ))

    cdef void _extend(self, list out, tuple pt, uint64_t decided, _Rows rows, double max_unit_cost,
                      int g, int64_t last):
        """Append to ``out`` the partial steps of ``pt`` through each row of ``rows`` (one unit's options,
        cheapest first) that fits: under ``max_unit_cost``, no site clash, and, for a twin in group ``g``, a
        label no smaller than the group's ``last``."""
        cdef uint64_t src = pt[1]
        cdef uint64_t blocked = src | <uint64_t> pt[2]
        cdef tuple plabels = pt[5]
        cdef tuple labels
        cdef int64_t lab
        cdef Py_ssize_t j
        for j in range(rows.count):
            if rows.cost[j] >= max_unit_cost:
                break
            if rows.dst[j] & src or rows.src[j] & blocked:
                continue
            lab = rows.label[j]
            if g >= 0 and lab < last:
                continue
            labels = plabels if g < 0 else plabels[:g] + (lab,) + plabels[g + 1:]
            out.append(self._join(pt, decided, rows, j, labels))

    def children(self, p, double max_unit_cost=INF):
        """The partial steps one decision after ``p``, in the Python builder's order (a list).

        See :meth:`mocct_smt.engines.decompose.StepDecomposition.children`.
        """
        cdef tuple pt = <tuple> p
        cdef list out = []
        cdef int n = self.n
        cdef uint64_t decided = pt[0]
        cdef uint64_t src = pt[1]
        cdef uint64_t dst = pt[2]
        cdef uint64_t mine, picked
        cdef tuple plabels = pt[5]
        cdef int r = 0, g, gq, q
        cdef int64_t last
        cdef Py_ssize_t u
        cdef list qs, prs
        while r < n:
            if decided >> r & 1:
                r += 1
                continue
            g = self.slot[r]
            last = plabels[g] if g >= 0 else IDLE_CODE
            mine = decided | (<uint64_t> 1 << r)
            self._extend(out, pt, mine, self.solo[r], max_unit_cost, g, last)
            picked = 0
            qs = self.pair_q[r]
            prs = self.pair_rows[r]
            for u in range(len(qs)):
                q = qs[u]
                if decided >> q & 1:
                    continue
                gq = self.slot[q]
                if gq >= 0:
                    # a partner from a twin group: its smallest undecided member
                    if picked >> gq & 1:
                        continue
                    picked |= <uint64_t> 1 << gq
                self._extend(out, pt, mine | (<uint64_t> 1 << q), prs[u], max_unit_cost, g, last)
            if last != IDLE_CODE:
                return out  # a twin idles only before its group's first operation
            decided = mine  # r idles
            r += 1
        if decided == self.full and len(<tuple> pt[4]):
            out.append(_tuple_new(PartialStep, (decided, src, dst, pt[3], pt[4], plabels, pt[6])))
        return out

    def complete(self, p):
        """Whether every robot of ``p`` is decided (its state is a successor)."""
        cdef uint64_t decided = (<tuple> p)[0]
        return decided == self.full
