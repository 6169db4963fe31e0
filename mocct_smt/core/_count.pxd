# The compiled goal-count bound's C interface (_count.pyx), cimported by the compiled search loop (_search.pyx).

from libc.stdint cimport uint64_t


cdef class CCountCost:
    cdef int n_sites, n_obj, nn, ncol, n_v
    cdef double* d
    cdef int* cls
    cdef double* to_named   # n_sites × nn
    cdef int* named_col
    cdef double* leave
    cdef int* V             # n_v × ncol
    cdef double* arrive     # ncol × n_obj, scratch
    cdef double* leave_c    # ncol × n_obj, scratch
    cdef int* n_arrive
    cdef int* n_leave
    cdef int* cur
    cdef double* approach   # per site, scratch
    cdef int* keep          # per column: the most arrivals a matrix asks (the arrival costs kept)
    cdef object check
    cdef void count_key(self, const unsigned char* obj_b, unsigned char* key) noexcept
    cdef double cost_c(self, const int* obj_i, const unsigned char* obj_b, const int* pos, int m,
                       uint64_t blocked) noexcept
