# The compiled delivery bound's C interface (_delivery.pyx), cimported by the compiled search loop (_search.pyx).

from libc.stdint cimport int64_t

from ._table cimport Table


cdef class CGroupPrice:
    cdef int n_sites, n_hubs
    cdef int* hubs           # per hub: its site
    cdef int* hub_of         # per site: its hub index, -1 for none
    cdef double* w           # the reduced lengths, n_sites × n_sites
    cdef double* phi
    cdef int* near           # per hub: the hubs within a pair's reach (indices), n_hubs × n_hubs
    cdef int* near_n
    cdef int64_t c1, c2
    cdef double a_s, a_p
    cdef object perimeter
    cdef object check
    cdef int n_parts[4][4]
    cdef int block_len[4][4][3][3]
    cdef int block_at[4][4][3][3][3]
    cdef int n_perms[4]
    cdef int perm[4][6][3]
    cdef Table prices        # a group's leaves -> its price
    cdef Table tree_at       # (leaves, heavy_alone) -> the arena row of its forest costs
    cdef Table hulls         # up to four sorted sites -> the hull perimeter
    cdef double* arena       # the forests' costs, n_hubs a row
    cdef Py_ssize_t n_trees, cap_trees
    cdef int _tables(self, partitions, permutations) except -1
    cdef double price_c(self, const int* sites, const int64_t* masses, int n) except? -1.0
    cdef Py_ssize_t tree_c(self, const int* sites, const int64_t* masses, int n, bint heavy_alone) except -1
    cdef Py_ssize_t _new_tree(self) except -1
    cdef double hull_c(self, const int* spots, int k, int a) except? -1.0
    cdef double pair_entry_c(self, const int* sites, const int64_t* masses, int n) except? -1.0
    cdef double _entries(self, const int* sites, const int64_t* masses, int n, const int* S, int k, bint heavy,
                         double entry, double best_v) except? -1.0


cdef class CPartition:
    cdef object price
    cdef CGroupPrice c_price
    cdef int64_t cmax
    cdef Py_ssize_t max_memo
    cdef object check
    cdef dict best
    cdef bint c_ok
    cdef int nb_max
    cdef int mass_bytes      # a bundle's mass in the memo keys: 2 or 8 bytes
    cdef int slot            # this grouping's value in the memo's slots (1 or 2; the flag bit too)
    cdef unsigned int misses
    cdef Table memo
    cdef Table prices
    cdef double partition(self, tuple bundles) except? -1.0
    cdef double _price_c(self, const int* sites, const int64_t* masses, int n) except? -1.0
    cdef double part_c(self, const int* sites, const int64_t* masses, int n) except? -1.0


cdef class CDeliveryBound:
    cdef int n_obj, n_sites
    cdef int64_t* masses
    cdef char* constrained   # per object: the goal constrains it
    cdef char* is_end        # per site: in E
    cdef double* phi
    cdef int64_t* load       # scratch
    cdef char* required      # scratch
    cdef double mean
    cdef object masses_py
    cdef object by_mean
    cdef object by_one
    cdef tuple _bundles(self, tuple obj_site)
    cdef int objects_c(self, const unsigned char* obj, double* f_out, double* u_out) except -1
