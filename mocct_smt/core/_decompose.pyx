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
  builder);
* a partial step is a fixed-width record of bytes (its masks, its cost,
  its operations as row numbers, its twin labels and its state, a byte a
  site: :c:type:`Layout` in ``_decompose.pxd``): the compiled search
  (``_search.pyx``) asks :meth:`CStepDecomposition.kids` for the children
  of a record and gets records, without a Python object per child; only
  :meth:`CStepDecomposition.children` (the Python interface, for tests and
  the dive's callers) turns them into :class:`PartialStep` tuples.

The units' options themselves still come from
:func:`mocct_smt.steps.unit_options` (Python), once per expanded state.
"""

from cpython.ref cimport Py_INCREF
from cpython.tuple cimport PyTuple_New, PyTuple_SET_ITEM
from libc.stdint cimport int32_t, int64_t, uint64_t
from libc.stdlib cimport free, malloc, qsort, realloc
from libc.string cimport memcpy, memset
from ._sorting cimport insertion_sort

from ..deadline import current
from ..steps import Operation, State, unit_options
from .partial import PartialStep

cdef double INF = float("inf")
cdef int64_t IDLE_CODE = 0

cdef object _tuple_new = tuple.__new__


cdef Layout layout_of(int n_obj, int n_rob) noexcept:
    """The record layout of a partial step on ``n_obj`` objects and ``n_rob`` robots (see the .pxd)."""
    cdef Layout L
    L.n_obj = n_obj
    L.n_rob = n_rob
    L.ng_max = n_rob // 2
    L.o_ops = 36
    L.o_lab = (36 + 4 * n_rob + 7) // 8 * 8
    L.o_state = L.o_lab + 8 * L.ng_max
    L.state_len = n_obj + 2 * n_rob
    L.width = (L.o_state + L.state_len + 7) // 8 * 8
    return L


cdef class KidBuf:
    """A growable array of partial-step records of one width (a builder's children)."""

    def __cinit__(self, int width):
        self.width = width
        self.n = 0
        self.cap = 64
        self.data = <unsigned char*> malloc(self.cap * width)
        if not self.data:
            raise MemoryError()

    def __dealloc__(self):
        free(self.data)

    cdef unsigned char* slot(self) except NULL:
        """The next record (appended; its bytes uninitialised)."""
        cdef unsigned char* grown
        if self.n == self.cap:
            grown = <unsigned char*> realloc(self.data, 2 * self.cap * self.width)
            if not grown:
                raise MemoryError()
            self.data = grown
            self.cap *= 2
        self.n += 1
        return self.data + (self.n - 1) * self.width


cdef struct _Key:
    double cost
    Py_ssize_t idx


cdef int _cmp_key(const void* x, const void* y) noexcept nogil:
    """By cost, then by position: a stable sort through qsort."""
    cdef const _Key* a = <const _Key*> x
    cdef const _Key* b = <const _Key*> y
    if a.cost < b.cost:
        return -1
    if a.cost > b.cost:
        return 1
    return -1 if a.idx < b.idx else (1 if a.idx > b.idx else 0)


cdef void* _grown(void* p, size_t size) except NULL:
    cdef void* q = realloc(p, size if size > 0 else 1)
    if not q:
        raise MemoryError()
    return q


ctypedef fused _Column:
    double
    uint64_t
    int


cdef int _permute(_Column* a, _Key* keys, Py_ssize_t k) except -1:
    """``a[:k]`` reordered by ``keys`` (the rows' stable sort), one column of the unit's rows."""
    cdef _Column* tmp = <_Column*> malloc(k * sizeof(_Column))
    cdef Py_ssize_t i
    if not tmp:
        raise MemoryError()
    for i in range(k):
        tmp[i] = a[keys[i].idx]
    memcpy(a, tmp, k * sizeof(_Column))
    free(tmp)
    return 0


#: Masses and capacities of the C enumeration are int64 (larger grids keep unit_options).
cdef int64_t _INT64_ROOM = 2 ** 62


cdef class _UnitCtx:
    """What the C enumeration of a state's unit options reads of the instance, copied once."""

    def __cinit__(self, *args):
        self.d = NULL
        self.dests = NULL
        self.solo_cap = NULL
        self.reach = NULL
        self.mass = NULL

    def __dealloc__(self):
        free(self.d)
        free(self.dests)
        free(self.solo_cap)
        free(self.reach)
        free(self.mass)

    def __init__(self, inst):
        cdef int x, y, r, q
        self.inst = inst
        self.ns = inst.n_sites
        self.nr = inst.n_robots
        self.n_obj = inst.n_objects
        dests = inst.bundle_sites
        self.nd = len(dests)
        self.perim = {}
        masses = inst.mass_units
        caps = inst.solo_capacity_units
        pcap = inst.pair_capacity_units
        self.ok = (self.ns <= 64 and self.nr <= 64
                   and sum(masses) + max([abs(c) for c in caps] + [abs(pcap)]) < _INT64_ROOM)
        if not self.ok:
            return
        self.d = <double*> malloc(max(1, self.ns * self.ns) * sizeof(double))
        self.dests = <int*> malloc(max(1, self.nd) * sizeof(int))
        self.solo_cap = <int64_t*> malloc(max(1, self.nr) * sizeof(int64_t))
        self.reach = <double*> malloc(max(1, self.nr * self.nr) * sizeof(double))
        self.mass = <int64_t*> malloc(max(1, self.n_obj) * sizeof(int64_t))
        if not self.d or not self.dests or not self.solo_cap or not self.reach or not self.mass:
            raise MemoryError()
        dist = inst.dist
        for x in range(self.ns):
            row = dist[x]
            for y in range(self.ns):
                self.d[x * self.ns + y] = float(row[y])
        for x in range(self.nd):
            self.dests[x] = dests[x]
        for x in range(self.n_obj):
            self.mass[x] = masses[x]
        for r in range(self.nr):
            self.solo_cap[r] = caps[r]
            for q in range(self.nr):
                self.reach[r * self.nr + q] = float(inst.reach(r, q)) if r != q else 0.0
        self.pair_cap = pcap
        self.solo = inst.mode.allows_solo
        self.pairs = inst.mode.allows_pairs
        self.skim = inst.can_skim
        self.hook = float(inst.costs.hook)
        self.split = float(inst.costs.split)
        self.dock = float(inst.costs.dock)

    cdef double perimeter(self, uint64_t mask) except? -1.0:
        """g(S) of the sites of ``mask`` (the instance's hull perimeter, cached by mask)."""
        got = self.perim.get(mask)
        if got is not None:
            return <double> got
        cdef double v = self.inst.perimeter(tuple([x for x in range(64) if mask >> x & 1]))
        self.perim[mask] = v
        return v


#: The context of the last instance a builder was made for (the context holds the instance: one is kept alive).
_last_ctx = [None]


cdef _UnitCtx _ctx_of(inst):
    """The enumeration context of ``inst`` (kept for the last instance asked: one search's, whose builders
    are made state after state)."""
    cdef _UnitCtx ctx = <_UnitCtx> _last_ctx[0] if _last_ctx[0] is not None else None
    if ctx is not None and ctx.inst is inst:
        return ctx
    ctx = _UnitCtx(inst)
    _last_ctx[0] = ctx
    return ctx


cdef inline int64_t _code(int kind, int group, Py_ssize_t rank):
    """The order-preserving code of the label ``(kind, rank)`` or ``(kind, group, rank)``."""
    return (<int64_t> kind << 60) | (<int64_t> (group + 1) << 40) | <int64_t> rank


cdef inline uint64_t* _u64(const unsigned char* rec, int off) noexcept:
    return <uint64_t*> (rec + off)


cdef class CStepDecomposition:
    """The steps leaving one state, generated robot by robot: the compiled
    :class:`~mocct_smt.engines.decompose.StepDecomposition` (same arguments,
    same children in the same order; twin labels as integer codes).
    """

    def __cinit__(self, *args, **kwargs):
        self.cost = NULL
        self.src = NULL
        self.dst = NULL
        self.label = NULL
        self.dest = NULL
        self.anchor = NULL
        self.r0 = NULL
        self.r1 = NULL
        self.pair_q = NULL
        self.pair_lo = NULL
        self.pair_hi = NULL
        self.n_pair_units = 0
        self.cap_rows = 0

    def __dealloc__(self):
        free(self.cost)
        free(self.src)
        free(self.dst)
        free(self.label)
        free(self.dest)
        free(self.anchor)
        free(self.r0)
        free(self.r1)
        free(self.pair_q)
        free(self.pair_lo)
        free(self.pair_hi)

    def __init__(self, inst, state, classes=None, bint symmetry=True):
        cdef int n = inst.n_robots
        cdef int r, i, u
        if n > 64 or inst.n_sites > 64:
            raise ValueError("the compiled step builder takes at most 64 sites and 64 robots")
        self.state = state
        self.n = n
        self.lay = layout_of(inst.n_objects, n)
        self.combine_max = inst.combine.value == "max"
        self.full = (<uint64_t> 1 << n) - 1 if n < 64 else <uint64_t> 0xFFFFFFFFFFFFFFFF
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
        for r in range(n + 1):
            self.pair_first[r] = 0
        self.n_rows = 0
        self.cap_rows = 0
        self.ops = []
        cdef _UnitCtx ctx = _ctx_of(inst)
        if ctx.ok:
            self._c_options(ctx, state, guard)
        else:
            self._py_options(inst, state, guard)
        for r in range(1, n + 1):
            if self.pair_first[r] < self.pair_first[r - 1]:
                self.pair_first[r] = self.pair_first[r - 1]

    cdef int _reserve(self, Py_ssize_t need) except -1:
        """Room for ``need`` rows in all."""
        cdef Py_ssize_t cap = self.cap_rows if self.cap_rows > 0 else 64
        if need <= self.cap_rows:
            return 0
        while cap < need:
            cap *= 2
        self.cost = <double*> _grown(self.cost, cap * sizeof(double))
        self.src = <uint64_t*> _grown(self.src, cap * sizeof(uint64_t))
        self.dst = <uint64_t*> _grown(self.dst, cap * sizeof(uint64_t))
        self.label = <int64_t*> _grown(self.label, cap * sizeof(int64_t))
        self.dest = <int*> _grown(self.dest, cap * sizeof(int))
        self.anchor = <int*> _grown(self.anchor, cap * sizeof(int))
        self.r0 = <int*> _grown(self.r0, cap * sizeof(int))
        self.r1 = <int*> _grown(self.r1, cap * sizeof(int))
        self.cap_rows = cap
        return 0

    cdef int _add_pair_unit(self, int r, int q, int lo) except -1:
        """Register the pair unit ``(r, q)`` whose rows are ``lo ..`` the last (units without rows are left out)."""
        cdef int u = self.n_pair_units
        self.pair_q = <int*> _grown(self.pair_q, (u + 1) * sizeof(int))
        self.pair_lo = <int*> _grown(self.pair_lo, (u + 1) * sizeof(int))
        self.pair_hi = <int*> _grown(self.pair_hi, (u + 1) * sizeof(int))
        self.pair_q[u] = q
        self.pair_lo[u] = lo
        self.pair_hi[u] = <int> self.n_rows
        self.n_pair_units = u + 1
        # the pair units of robot r (partners q > r, ascending) are pair_first[r] .. pair_first[r + 1] - 1
        self.pair_first[r + 1] = u + 1
        return 0

    cdef int _py_options(self, inst, state, guard) except -1:
        """The rows from :func:`mocct_smt.steps.unit_options` (where the C enumeration does not apply)."""
        cdef int r, q, lo
        options = unit_options(inst, state)
        for r in range(self.n):
            self.solo_lo[r] = <int> self.n_rows
            self._rows(options.get((r,), []), 1, -1, guard)
            self.solo_hi[r] = <int> self.n_rows
        for unit, opts in sorted(options.items()):
            if len(unit) == 2:
                r, q = unit
                lo = <int> self.n_rows
                self._rows(opts, 2, self.slot[q], guard)
                self._add_pair_unit(r, q, lo)
        return 0

    cdef int _c_options(self, _UnitCtx ctx, state, guard) except -1:
        """The rows of :func:`mocct_smt.steps.unit_options`, enumerated here in its order with its arithmetic."""
        cdef int n = self.n, no = ctx.n_obj, ns = ctx.ns, nd = ctx.nd
        cdef int pos[64]
        cdef int partner[64]
        cdef int64_t load[64]
        cdef char present[64]
        cdef int ne[64]
        cdef int nne = 0, o, x, r, q, i, j, s, t, a, lo, n_near, k
        cdef int near[64]
        cdef int64_t small[64]
        cdef int64_t cap, acc
        cdef double over, l, reach
        cdef tuple obj_t = <tuple> state[0]
        cdef tuple pos_t = <tuple> state[1]
        cdef tuple par_t = <tuple> state[2]
        cdef const double* d = ctx.d
        for x in range(ns):
            load[x] = 0
            present[x] = 0
        for o in range(no):
            x = obj_t[o]
            load[x] += ctx.mass[o]
            present[x] = 1
        for x in range(ns):
            if present[x]:
                ne[nne] = x
                nne += 1
        for r in range(n):
            pos[r] = pos_t[r]
            partner[r] = par_t[r]
        self.seen = 0
        for r in range(n):
            self.solo_lo[r] = <int> self.n_rows
            if ctx.solo:
                cap = ctx.solo_cap[r]
                over = ctx.hook + (ctx.split if partner[r] != r else 0.0)
                for i in range(nne):
                    s = ne[i]
                    if load[s] > cap:
                        continue
                    for j in range(nd):
                        # the deadline every 64 rows (a Python call each), not every object
                        self.seen += 1
                        if self.seen >= 64:
                            self.seen = 0
                            guard.check()
                        t = ctx.dests[j]
                        if t == s or d[s * ns + t] == INF:
                            continue
                        l = d[pos[r] * ns + s] + d[s * ns + t] + over
                        if l != INF:
                            self._row(l, <uint64_t> 1 << s, s, t, r, -1)
                self._sort_unit(self.solo_lo[r], 1, -1, guard)
            self.solo_hi[r] = <int> self.n_rows
        if not ctx.pairs:
            return 0
        self.seen = 0
        for r in range(n):
            for q in range(r + 1, n):
                if partner[r] != r:
                    if partner[r] != q:
                        continue
                elif partner[q] != q:
                    continue
                lo = <int> self.n_rows
                reach = ctx.reach[r * n + q]
                for i in range(nne):
                    a = ne[i]
                    if load[a] > ctx.pair_cap:
                        continue
                    if not ctx.skim:
                        self._emit(ctx, pos, partner, r, q, a, <uint64_t> 1 << a, guard)
                        continue
                    n_near = 0
                    for j in range(nne):
                        s = ne[j]
                        if s != a and d[a * ns + s] <= reach and load[s] + load[a] <= ctx.pair_cap:
                            near[n_near] = s
                            small[n_near] = load[s]
                            n_near += 1
                    insertion_sort(small, n_near)
                    acc = load[a]
                    for k in range(n_near + 1):
                        if k > 0:
                            acc += small[k - 1]
                        if acc > ctx.pair_cap:
                            break  # no k sites fit, nor more
                        self._combos(ctx, pos, partner, r, q, a, near, n_near, load, k, 0,
                                     ctx.pair_cap - load[a], <uint64_t> 1 << a, guard)
                if self.n_rows > lo:
                    self._sort_unit(lo, 2, self.slot[q], guard)
                    self._add_pair_unit(r, q, lo)
        return 0

    cdef int _combos(self, _UnitCtx ctx, int* pos, int* partner, int r, int q, int a, int* near, int n_near,
                     int64_t* load, int left_k, int start, int64_t room, uint64_t mask, object guard) except -1:
        """The ``left_k``-subsets of ``near[start:]`` within ``room``, in combinations order (steps.py's
        ``_combinations_within``), each emitted with the sites of ``mask``."""
        cdef int i
        cdef int64_t m
        if left_k == 0:
            self._emit(ctx, pos, partner, r, q, a, mask, guard)
            return 0
        for i in range(start, n_near - left_k + 1):
            m = load[near[i]]
            if m > room:
                continue
            self._combos(ctx, pos, partner, r, q, a, near, n_near, load, left_k - 1, i + 1, room - m,
                         mask | (<uint64_t> 1 << near[i]), guard)
        return 0

    cdef int _emit(self, _UnitCtx ctx, int* pos, int* partner, int r, int q, int a, uint64_t S,
                   object guard) except -1:
        """The rows of the pair ``(r, q)`` gathering the skim set ``S`` from anchor ``a``, to every destination."""
        cdef int j, t, ns = ctx.ns
        cdef double g, over, transfer, lr, lq, c
        cdef const double* d = ctx.d
        # one skim set has a move to every destination: about 100 per check
        self.seen += ctx.nd
        if self.seen > 100:
            self.seen = 0
            guard.check()
        g = ctx.perimeter(S)
        over = ctx.dock if partner[r] != q else 0.0
        for j in range(ctx.nd):
            t = ctx.dests[j]
            if S >> t & 1 or d[a * ns + t] == INF:
                continue
            transfer = d[a * ns + t]
            lr = d[pos[r] * ns + a] + g + transfer + over
            lq = d[pos[q] * ns + a] + g + transfer + over
            c = lr if lr >= lq else lq
            if c == INF:
                continue
            if not self.combine_max:
                c = 0.0 + lr + lq
            self._row(c, S, a, t, r, q)
        return 0

    cdef int _row(self, double cost, uint64_t src, int anchor, int dest, int r, int q) except -1:
        """Append one row (its label set when its unit is sorted)."""
        cdef Py_ssize_t at = self.n_rows
        self._reserve(at + 1)
        self.cost[at] = cost
        self.src[at] = src
        self.dst[at] = <uint64_t> 1 << dest
        self.anchor[at] = anchor
        self.dest[at] = dest
        self.r0[at] = r
        self.r1[at] = q
        self.ops.append(None)  # the Operation, made when a plan or a test asks for it
        self.n_rows = at + 1
        return 0

    cdef int _sort_unit(self, int lo, int kind, int group, object guard) except -1:
        """Sort the rows ``lo ..`` the last by cost, stably (as the Python builder's sort), and label them."""
        cdef Py_ssize_t k = self.n_rows - lo, i, j
        cdef _Key* keys
        if k > 1:
            keys = <_Key*> malloc(k * sizeof(_Key))
            if not keys:
                raise MemoryError()
            try:
                for i in range(k):
                    keys[i].cost = self.cost[lo + i]
                    keys[i].idx = i
                qsort(keys, k, sizeof(_Key), _cmp_key)
                _permute(self.cost + lo, keys, k)
                _permute(self.src + lo, keys, k)
                _permute(self.dst + lo, keys, k)
                _permute(self.anchor + lo, keys, k)
                _permute(self.dest + lo, keys, k)
                _permute(self.r0 + lo, keys, k)
                _permute(self.r1 + lo, keys, k)
            finally:
                free(keys)
        guard.check()
        for j in range(k):
            self.label[lo + j] = _code(kind, group, j)
        return 0

    cdef int _rows(self, list opts, int kind, int group, object guard) except -1:
        """Append the rows of one unit's options, cheapest first (stable, as the Python builder's sort)."""
        cdef Py_ssize_t k = len(opts), i, j, at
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
        cdef uint64_t src
        self._reserve(self.n_rows + k)
        for j in range(k):
            i = order[j]
            op = opts[i].op
            src = 0
            for site in op.sources:
                src |= <uint64_t> 1 << <int> site
            at = self.n_rows
            self.anchor[at] = op.anchor
            self.cost[at] = costs[i]
            self.src[at] = src
            self.dst[at] = <uint64_t> 1 << <int> op.dest
            self.label[at] = _code(kind, group, j)
            self.dest[at] = op.dest
            robots = op.robots
            self.r0[at] = robots[0]
            self.r1[at] = robots[1] if len(robots) == 2 else -1
            self.ops.append(op)
            self.n_rows = at + 1
        return 0

    # --- the C interface (records) ----------------------------------------------------

    cdef int root_into(self, unsigned char* rec) except -1:
        """Write the empty partial step (nobody decided yet) into ``rec``."""
        cdef Layout L = self.lay
        cdef tuple s = <tuple> self.state
        cdef tuple obj = <tuple> s[0]
        cdef tuple pos = <tuple> s[1]
        cdef tuple partner = <tuple> s[2]
        cdef int i
        memset(rec, 0, L.width)
        cdef unsigned char* st = rec + L.o_state
        for i in range(L.n_obj):
            st[i] = <unsigned char> <int> obj[i]
        for i in range(L.n_rob):
            st[L.n_obj + i] = <unsigned char> <int> pos[i]
            st[L.n_obj + L.n_rob + i] = <unsigned char> <int> partner[i]
        return 0

    cdef tuple ops_of(self, const unsigned char* rec):
        """The operations of record ``rec`` (a tuple of :class:`~mocct_smt.steps.Operation`)."""
        cdef int nops = (<const int32_t*> (rec + 32))[0]
        cdef const int32_t* rows = <const int32_t*> (rec + self.lay.o_ops)
        cdef tuple out = PyTuple_New(nops)  # filled in place: no list per child
        cdef int i
        for i in range(nops):
            op = self._op(rows[i])
            Py_INCREF(op)
            PyTuple_SET_ITEM(out, i, op)
        return out

    cdef object _op(self, int j):
        """The :class:`~mocct_smt.steps.Operation` of row ``j`` (made once, when first asked)."""
        op = self.ops[j]
        if op is None:
            if self.r1[j] < 0:
                robots = (self.r0[j],)
            else:
                robots = (self.r0[j], self.r1[j])
            sources = tuple([x for x in range(64) if self.src[j] >> x & 1])
            op = _tuple_new(Operation, (robots, sources, self.anchor[j], self.dest[j]))
            self.ops[j] = op
        return op

    cdef int _extend(self, KidBuf out, const unsigned char* p, uint64_t decided, int lo, int hi,
                     double max_unit_cost, int g, int64_t last) except -1:
        """Append to ``out`` the partial steps of ``p`` through each row ``lo .. hi - 1`` (one unit's options,
        cheapest first) that fits: under ``max_unit_cost``, no site clash, and, for a twin in group ``g``, a
        label no smaller than the group's ``last``."""
        cdef Layout L = self.lay
        cdef uint64_t psrc = _u64(p, 8)[0]
        cdef uint64_t blocked = psrc | _u64(p, 16)[0]
        cdef double pc = (<const double*> (p + 24))[0]
        cdef int64_t lab
        cdef int j, o, r, q, mate, dest, nops
        cdef double rc, cost
        cdef unsigned char* rec
        cdef unsigned char* obj
        cdef unsigned char* pos
        cdef unsigned char* partner
        cdef uint64_t rs
        for j in range(lo, hi):
            rc = self.cost[j]
            if rc >= max_unit_cost:
                break
            if self.dst[j] & psrc or self.src[j] & blocked:
                continue
            lab = self.label[j]
            if g >= 0 and lab < last:
                continue
            rec = out.slot()
            memcpy(rec, p, L.width)
            _u64(rec, 0)[0] = decided
            _u64(rec, 8)[0] = psrc | self.src[j]
            _u64(rec, 16)[0] = _u64(p, 16)[0] | self.dst[j]
            if self.combine_max:
                cost = rc if rc > pc else pc
            else:
                cost = pc + rc
            (<double*> (rec + 24))[0] = cost
            nops = (<int32_t*> (rec + 32))[0]
            (<int32_t*> (rec + L.o_ops))[nops] = j
            (<int32_t*> (rec + 32))[0] = nops + 1
            if g >= 0:
                (<int64_t*> (rec + L.o_lab))[g] = lab
            # the state with the row applied (the objects at its sources move to its destination)
            obj = rec + L.o_state
            pos = obj + L.n_obj
            partner = pos + L.n_rob
            dest = self.dest[j]
            rs = self.src[j]
            for o in range(L.n_obj):
                if rs >> obj[o] & 1:
                    obj[o] = <unsigned char> dest
            r = self.r0[j]
            q = self.r1[j]
            if q < 0:
                pos[r] = <unsigned char> dest
                mate = partner[r]
                if mate != r:
                    # the pair splits; the partner stays where it is, solo
                    partner[mate] = <unsigned char> mate
                    partner[r] = <unsigned char> r
            else:
                pos[r] = <unsigned char> dest
                pos[q] = <unsigned char> dest
                partner[r] = <unsigned char> q
                partner[q] = <unsigned char> r
        return 0

    cdef int kids(self, const unsigned char* p, double max_unit_cost, KidBuf out) except -1:
        """Write the partial steps one decision after record ``p`` into ``out`` (emptied first), in the
        Python builder's order (see :meth:`children`)."""
        cdef int n = self.n
        cdef uint64_t decided = _u64(p, 0)[0]
        cdef uint64_t mine, picked
        cdef const int64_t* plabels = <const int64_t*> (p + self.lay.o_lab)
        cdef int r = 0, g, gq, q, u
        cdef int64_t last
        cdef unsigned char* rec
        out.n = 0
        while r < n:
            if decided >> r & 1:
                r += 1
                continue
            g = self.slot[r]
            last = plabels[g] if g >= 0 else IDLE_CODE
            mine = decided | (<uint64_t> 1 << r)
            self._extend(out, p, mine, self.solo_lo[r], self.solo_hi[r], max_unit_cost, g, last)
            picked = 0
            for u in range(self.pair_first[r], self.pair_first[r + 1]):
                q = self.pair_q[u]
                if decided >> q & 1:
                    continue
                gq = self.slot[q]
                if gq >= 0:
                    # a partner from a twin group: its smallest undecided member
                    if picked >> gq & 1:
                        continue
                    picked |= <uint64_t> 1 << gq
                self._extend(out, p, mine | (<uint64_t> 1 << q), self.pair_lo[u], self.pair_hi[u],
                             max_unit_cost, g, last)
            if last != IDLE_CODE:
                return 0  # a twin idles only before its group's first operation
            decided = mine  # r idles
            r += 1
        if decided == self.full and (<const int32_t*> (p + 32))[0] > 0:
            rec = out.slot()
            memcpy(rec, p, self.lay.width)
            _u64(rec, 0)[0] = decided
        return 0

    # --- the Python interface (PartialStep tuples), for tests and the Python search loop ------

    def root(self):
        """The empty partial step: nobody decided yet."""
        return _tuple_new(PartialStep, (0, 0, 0, 0.0, (), (IDLE_CODE,) * self.n_groups, self.state))

    def children(self, p, double max_unit_cost=INF):
        """The partial steps one decision after ``p``, in the Python builder's order (a list).

        See :meth:`mocct_smt.engines.decompose.StepDecomposition.children`.
        """
        cdef Layout L = self.lay
        cdef tuple pt = <tuple> p
        cdef unsigned char* rec = <unsigned char*> malloc(L.width)
        if not rec:
            raise MemoryError()
        cdef KidBuf buf = KidBuf(L.width)
        cdef tuple s = <tuple> pt[6]
        cdef tuple labels = <tuple> pt[5]
        cdef tuple obj = <tuple> s[0]
        cdef tuple pos = <tuple> s[1]
        cdef tuple partner = <tuple> s[2]
        cdef int i
        cdef Py_ssize_t k
        cdef list out = []
        try:
            memset(rec, 0, L.width)
            _u64(rec, 0)[0] = <uint64_t> pt[0]
            _u64(rec, 8)[0] = <uint64_t> pt[1]
            _u64(rec, 16)[0] = <uint64_t> pt[2]
            (<double*> (rec + 24))[0] = <double> pt[3]
            # the operations so far stay pt[4] (their rows unread here: -1); a child adds at most one
            (<int32_t*> (rec + 32))[0] = <int32_t> len(<tuple> pt[4])
            for i in range(len(<tuple> pt[4])):
                (<int32_t*> (rec + L.o_ops))[i] = -1
            for i in range(len(labels)):
                (<int64_t*> (rec + L.o_lab))[i] = <int64_t> labels[i]
            st = rec + L.o_state
            for i in range(L.n_obj):
                st[i] = <unsigned char> <int> obj[i]
            for i in range(L.n_rob):
                st[L.n_obj + i] = <unsigned char> <int> pos[i]
                st[L.n_obj + L.n_rob + i] = <unsigned char> <int> partner[i]
            self.kids(rec, max_unit_cost, buf)
            for k in range(buf.n):
                out.append(self._partial_of(buf.data + k * L.width, <tuple> pt[4]))
        finally:
            free(rec)
        return out

    cdef object _partial_of(self, const unsigned char* rec, tuple ops):
        """The :class:`PartialStep` of a record whose first operations are ``ops`` (the rest are its rows')."""
        cdef Layout L = self.lay
        cdef int nops = (<const int32_t*> (rec + 32))[0]
        cdef const int32_t* rows = <const int32_t*> (rec + L.o_ops)
        cdef tuple mine = tuple([self._op(rows[i]) for i in range(len(ops), nops)])
        cdef const unsigned char* st = rec + L.o_state
        cdef const int64_t* lab = <const int64_t*> (rec + L.o_lab)
        labels = tuple([lab[i] for i in range(self.n_groups)])
        state = _tuple_new(State, (
            tuple([st[i] for i in range(L.n_obj)]),
            tuple([st[L.n_obj + i] for i in range(L.n_rob)]),
            tuple([st[L.n_obj + L.n_rob + i] for i in range(L.n_rob)]),
        ))
        return _tuple_new(PartialStep, (
            _u64(rec, 0)[0], _u64(rec, 8)[0], _u64(rec, 16)[0], (<const double*> (rec + 24))[0],
            ops + mine, labels, state,
        ))

    def complete(self, p):
        """Whether every robot of ``p`` is decided (its state is a successor)."""
        cdef uint64_t decided = (<tuple> p)[0]
        return decided == self.full
