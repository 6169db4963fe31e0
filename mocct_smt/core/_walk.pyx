# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""The compiled robots' walks bound: Held-Karp walks and the robots' splits on C arrays.

The same recursion, in the same order, as ``WalkBound.path``, ``split`` and
``_walks`` of :mod:`mocct_smt.bounds.walk` (its reference, argued there;
tests/core/test_compiled.py compares the values on random states), with the
walks memoised in a dense C table over (site, subset, end) instead of a
dict: so it takes at most :data:`MAX_SITES` sites. The exact bound's trial
at its first state runs here too (:meth:`CWalks.trial`): the same entries
are spent in the same order, so the budget of entries runs out at the same
point as ``WalkBound._spend``'s. It asks the deadline every 1024 entries as
the Python code does.
"""

from libc.stdint cimport uint64_t
from libc.stdlib cimport free, malloc

cdef double INF = float("inf")
MAX_SITES = 16


cdef class CWalks:
    """``_walks(mask, shared, pos)`` of :class:`~mocct_smt.bounds.walk.WalkBound`."""

    def __cinit__(self, int n, *args):
        if n > MAX_SITES:
            raise ValueError(f"the compiled walks bound takes at most {MAX_SITES} sites")
        cdef Py_ssize_t s = n if n > 0 else 1
        self.size = s * (<Py_ssize_t> 1 << n) * 2
        self.d = <double*> malloc(s * s * sizeof(double))
        self.to_end = <double*> malloc(s * sizeof(double))
        self.memo = <double*> malloc(self.size * sizeof(double))
        if not self.d or not self.to_end or not self.memo:
            raise MemoryError()

    def __init__(self, int n, dist, to_end, bint combine_max, check):
        cdef int x, y
        cdef Py_ssize_t i
        self.n = n
        for x in range(n):
            row = dist[x]
            for y in range(n):
                self.d[x * n + y] = float(row[y])
            self.to_end[x] = float(to_end[x]) if to_end is not None else 0.0
        self.has_end = to_end is not None
        self.combine_max = combine_max
        self.check = check
        self.ticks = 0
        self.on_trial = False
        for i in range(self.size):
            self.memo[i] = -1.0

    cdef int spend(self) except -1:
        """One unit of work (``WalkBound._spend``): the deadline now and then; on trial, the budget."""
        cdef Py_ssize_t n
        self.ticks += 1
        if not self.ticks & 1023:
            self.check()
        if self.on_trial:
            n = self.left
            self.left = n - 1
            if n <= 0 or (not n & 255 and self.clock() > self.until):
                raise self.over
        return 0

    def trial(self, mask, shared, tuple pos, Py_ssize_t budget, double until, clock, over):
        """:meth:`walks` on trial: raise ``over`` once ``budget`` entries are spent or, every 256, past
        ``until`` on ``clock`` (the rule of ``WalkBound._spend``; the walks computed stay memoised, exact)."""
        self.on_trial = True
        self.left = budget
        self.until = until
        self.clock = clock
        self.over = over
        try:
            return self.walks(mask, shared, pos)
        finally:
            self.on_trial = False
            self.clock = self.over = None

    cdef double path(self, int cur, uint64_t mask, bint end) except? -2.0:
        """Shortest walk from ``cur`` through the sites of ``mask`` (then to an end site)."""
        if mask == 0:
            return self.to_end[cur] if (end and self.has_end) else 0.0
        cdef Py_ssize_t key = ((<Py_ssize_t> cur << self.n) | <Py_ssize_t> mask) * 2 + (1 if end else 0)
        cdef double v = self.memo[key]
        if v >= 0.0:
            return v
        self.spend()
        v = INF
        cdef uint64_t rest = mask, bit
        cdef int x
        cdef double c
        while rest:
            bit = rest & (~rest + 1)
            rest ^= bit
            x = 0
            while (bit >> x) != 1:
                x += 1
            c = self.d[cur * self.n + x] + self.path(x, mask ^ bit, end)
            if c < v:
                v = c
        self.memo[key] = v
        return v

    cdef double split(self, int* pos, int m, int j, uint64_t mask, bint need_end, uint64_t shared) except? -2.0:
        """Best split of ``mask`` among robots ``j..``, one of them ending (if ``need_end``)."""
        cdef int p = pos[j]
        if j == m - 1:
            return self.path(p, mask | shared, need_end)
        cdef double best = INF, a, b, v
        cdef uint64_t sub = mask, rest
        cdef int e, first_e
        while True:
            self.spend()
            rest = mask ^ sub
            first_e = 1 if need_end else 0
            for e in range(first_e, -1, -1):  # True then False, as the Python tuple
                a = self.path(p, sub | shared, e == 1)
                if a >= best and self.combine_max:
                    continue
                b = self.split(pos, m, j + 1, rest, need_end and not (e == 1), shared)
                if self.combine_max:
                    v = a if a >= b else b
                else:
                    v = a + b
                if v < best:
                    best = v
            if sub == 0:
                break
            sub = (sub - 1) & mask
        return best

    cdef double walks_c(self, uint64_t mask, uint64_t shared, const unsigned char* pos, int k) except? -2.0:
        """:meth:`walks` with the sorted positions as bytes (the compiled search's entry)."""
        cdef int cpos[64]
        cdef int i
        if mask == 0:
            return 0.0
        for i in range(k):
            cpos[i] = pos[i]
        return self.split(cpos, k, 0, mask & ~shared, self.has_end, shared)

    def walks(self, mask, shared, tuple pos):
        """The exact bound with ``mask`` the sites to visit, ``shared`` those both robots visit."""
        cdef uint64_t m_ = mask, s_ = shared
        if m_ == 0:
            return 0.0
        cdef int k = len(pos), i
        cdef int cpos[64]
        if k > 64:
            raise ValueError("the compiled walks bound takes at most 64 robots")
        for i in range(k):
            cpos[i] = pos[i]
        return self.split(cpos, k, 0, m_ & ~s_, self.has_end, s_)
