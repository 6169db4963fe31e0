# The one insertion sort of the compiled core (inline: no module of its own).

from libc.stdint cimport int64_t, uint32_t

ctypedef fused Sortable:
    double
    int
    int64_t
    uint32_t
    unsigned char


cdef inline void insertion_sort(Sortable* a, int n) noexcept nogil:
    """``a[:n]`` ascending, in place (insertion sort: the arrays are short, at most 64 values)."""
    cdef int i, j
    cdef Sortable x
    for i in range(1, n):
        x = a[i]
        j = i - 1
        while j >= 0 and a[j] > x:
            a[j + 1] = a[j]
            j -= 1
        a[j + 1] = x
