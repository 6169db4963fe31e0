# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""The compiled goal-count bound: ``CountBound._cost`` on C arrays.

The same computation as :meth:`mocct_smt.bounds.count.CountBound._cost` (its
reference, argued there; tests/core/test_compiled.py compares the values on
random states): per (class, named site) column the sorted arrival and
leaving costs, then the least over the goal's count matrices of the largest
cost a matrix asks. Sorting is an insertion sort of a few values (the sorted
values are the same whatever the algorithm), the matrices are one C array.
Of the arrival costs only the ``keep`` smallest of a column are kept, sorted as
they come, ``keep`` being the most arrivals any matrix asks there: the ``d``-th
smallest for ``d <= keep`` is the same value, and most objects are dropped
after one comparison (the costs were most of an f3 search's time).
"""

from libc.stdint cimport uint64_t
from libc.stdlib cimport free, malloc
from libc.string cimport memset

from ._sorting cimport insertion_sort

cdef double INF = float("inf")


cdef class CCountCost:
    """``cost(s, robots, blocked)``: ``min_v cost(s, v)`` of :class:`~mocct_smt.bounds.count.CountBound`."""

    def __cinit__(self, int n_sites, int n_obj, int nn, int ncol, int n_v, *args):
        cdef Py_ssize_t s = n_sites if n_sites > 0 else 1
        cdef Py_ssize_t o = n_obj if n_obj > 0 else 1
        cdef Py_ssize_t c = ncol if ncol > 0 else 1
        cdef Py_ssize_t k = nn if nn > 0 else 1
        cdef Py_ssize_t v = n_v if n_v > 0 else 1
        self.d = <double*> malloc(s * s * sizeof(double))
        self.cls = <int*> malloc(o * sizeof(int))
        self.to_named = <double*> malloc(s * k * sizeof(double))
        self.named_col = <int*> malloc(s * sizeof(int))
        self.leave = <double*> malloc(s * sizeof(double))
        self.V = <int*> malloc(v * c * sizeof(int))
        self.arrive = <double*> malloc(c * o * sizeof(double))
        self.leave_c = <double*> malloc(c * o * sizeof(double))
        self.n_arrive = <int*> malloc(c * sizeof(int))
        self.n_leave = <int*> malloc(c * sizeof(int))
        self.cur = <int*> malloc(c * sizeof(int))
        self.approach = <double*> malloc(s * sizeof(double))
        self.keep = <int*> malloc(c * sizeof(int))
        if (not self.keep or not self.d or not self.cls or not self.to_named or not self.named_col or not self.leave or not self.V
                or not self.arrive or not self.leave_c or not self.n_arrive or not self.n_leave or not self.cur
                or not self.approach):
            raise MemoryError()

    def __init__(self, int n_sites, int n_obj, int nn, int ncol, int n_v, dist, cls, to_named, named_col, leave,
                 matrices, check):
        cdef int x, y, i, j
        self.n_sites, self.n_obj, self.nn, self.ncol, self.n_v = n_sites, n_obj, nn, ncol, n_v
        for x in range(n_sites):
            row = dist[x]
            for y in range(n_sites):
                self.d[x * n_sites + y] = float(row[y])
            for j in range(nn):
                self.to_named[x * nn + j] = float(to_named[x][j])
            self.named_col[x] = named_col[x]
            self.leave[x] = float(leave[x])
        for i in range(n_obj):
            self.cls[i] = cls[i]
        for j in range(ncol):
            self.keep[j] = 0
        for i in range(n_v):
            v = matrices[i]
            for j in range(ncol):
                self.V[i * ncol + j] = v[j]
                if v[j] > self.keep[j]:
                    self.keep[j] = min(<int> v[j], n_obj)  # an arrival count is at most the matrix's entry
        self.check = check

    def __dealloc__(self):
        free(self.d)
        free(self.cls)
        free(self.to_named)
        free(self.named_col)
        free(self.leave)
        free(self.V)
        free(self.arrive)
        free(self.leave_c)
        free(self.n_arrive)
        free(self.n_leave)
        free(self.cur)
        free(self.approach)
        free(self.keep)

    def cost(self, s, robots, blocked_mask):
        """``min_v cost(s, v)``, the approaching robots being ``robots``; objects at ``blocked`` sites cannot move."""
        self.check()
        cdef tuple obj_site = <tuple> (<tuple> s)[0]
        cdef tuple robot_pos = <tuple> (<tuple> s)[1]
        cdef int pos[64]
        cdef int m = 0, o
        for r in robots:
            if m >= 64:
                raise ValueError("the compiled count bound takes at most 64 robots")
            pos[m] = robot_pos[r]
            m += 1
        cdef int* obj = <int*> malloc((self.n_obj if self.n_obj > 0 else 1) * sizeof(int))
        if not obj:
            raise MemoryError()
        try:
            for o in range(self.n_obj):
                obj[o] = obj_site[o]
            return self.cost_c(obj, NULL, pos, m, blocked_mask)
        finally:
            free(obj)

    cdef double cost_c(self, const int* obj_i, const unsigned char* obj_b, const int* pos, int m,
                       uint64_t blocked) noexcept:
        """:meth:`cost` on C arrays: the objects' sites (``obj_i``, or bytes ``obj_b`` where ``obj_i`` is NULL)
        and the approaching robots' positions (the caller asks the deadline)."""
        cdef int r, c, o, y, j, base, here, diff, p
        cdef int nn = self.nn, ncol = self.ncol, n_obj = self.n_obj, ns = self.n_sites
        for c in range(ncol):
            self.n_arrive[c] = 0
            self.n_leave[c] = 0
            self.cur[c] = 0
        for y in range(ns):
            self.approach[y] = -1.0
        cdef double a, dv
        for o in range(n_obj):
            y = obj_i[o] if obj_i != NULL else obj_b[o]
            a = self.approach[y]
            if a < 0.0:
                if (blocked >> y) & 1 or m == 0:
                    a = INF
                else:
                    a = INF
                    for p in range(m):
                        dv = self.d[pos[p] * ns + y]
                        if dv < a:
                            a = dv
                self.approach[y] = a
            base = self.cls[o] * nn
            here = self.named_col[y]
            for j in range(nn):
                c = base + j
                if j == here:
                    self.cur[c] += 1
                    self.leave_c[c * n_obj + self.n_leave[c]] = a + self.leave[y]
                    self.n_leave[c] += 1
                else:
                    _keep_smallest(&self.arrive[c * n_obj], self.n_arrive[c], self.keep[c], a + self.to_named[y * nn + j])
                    self.n_arrive[c] += 1
        for c in range(ncol):
            insertion_sort(&self.leave_c[c * n_obj], self.n_leave[c])
        cdef double best = INF, worst, val
        cdef int i
        for i in range(self.n_v):
            worst = 0.0
            for c in range(ncol):
                diff = self.V[i * ncol + c] - self.cur[c]
                if diff > 0:
                    val = self.arrive[c * n_obj + diff - 1] if diff <= self.n_arrive[c] else INF
                elif diff < 0:
                    val = self.leave_c[c * n_obj - diff - 1] if -diff <= self.n_leave[c] else INF
                else:
                    continue
                if val > worst:
                    worst = val
                    if worst >= best:
                        break
            if worst < best:
                best = worst
                if best == 0.0:
                    break
        return best

    cdef void count_key(self, const unsigned char* obj_b, unsigned char* key) noexcept:
        """The count matrix at the objects' sites ``obj_b`` (a byte each): ``ncol`` bytes, class by named site.

        The goal is a function of it (:mod:`mocct_smt.bounds.count`'s
        docstring: objects of a class, and the sites the goal never names, are
        interchangeable for it), so the compiled search memoises the goal test
        on it: far fewer keys than objects' placements.
        """
        cdef int o, col
        memset(key, 0, self.ncol)
        for o in range(self.n_obj):
            col = self.named_col[obj_b[o]]
            if col >= 0:
                key[self.cls[o] * self.nn + col] += 1


cdef inline void _keep_smallest(double* a, int n, int k, double val) noexcept nogil:
    """Count a value ``val`` into ``a``, the ``k`` smallest of the ``n`` counted so far (ascending): a plain
    function, so the compiler inlines it into the objects' loop."""
    cdef int j
    if n < k:
        j = n
    elif k > 0 and val < a[k - 1]:
        j = k - 1  # the largest kept one drops out
    else:
        return
    while j > 0 and a[j - 1] > val:
        a[j] = a[j - 1]
        j -= 1
    a[j] = val
