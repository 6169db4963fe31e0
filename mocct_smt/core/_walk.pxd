# The compiled walks bound's C interface (_walk.pyx), cimported by the compiled search loop (_search.pyx).

from libc.stdint cimport uint64_t


cdef class CWalks:
    cdef int n
    cdef double* d        # n × n
    cdef double* to_end   # per site; unused without ends
    cdef bint has_end, combine_max
    cdef double* memo     # (cur, mask, end) -> walk; -1 unset
    cdef Py_ssize_t size
    cdef object check
    cdef unsigned int ticks
    cdef bint on_trial    # the exact bound's first state: spend from a budget
    cdef Py_ssize_t left  # entries left on trial
    cdef double until     # the trial's time limit (on clock)
    cdef object clock
    cdef object over      # the exception past the budget
    cdef int spend(self) except -1
    cdef double path(self, int cur, uint64_t mask, bint end) except? -2.0
    cdef double split(self, int* pos, int m, int j, uint64_t mask, bint need_end, uint64_t shared) except? -2.0
    cdef double walks_c(self, uint64_t mask, uint64_t shared, const unsigned char* pos, int k) except? -2.0
