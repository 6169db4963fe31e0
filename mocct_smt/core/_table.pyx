# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""A hash table from fixed-width byte keys to doubles on C arrays, shared by the compiled core's modules.

The search's duplicate tables and memo tables (``_search.pyx``) and the
delivery bound's partition memo (``_delivery.pyx``) are this table.
"""

from libc.stdlib cimport free
from libc.stdint cimport uint64_t
from libc.string cimport memcpy, memset


cdef extern from *:
    """
    #include <stdlib.h>
    #include <string.h>
    #if defined(__linux__)
    #include <sys/mman.h>
    #endif
    /* A table of megabytes is read at random: on 4 KiB pages nearly every lookup also misses the TLB (a page
       walk, dearer still in a virtual machine). Where the kernel gives transparent huge pages on request,
       ask for them (2 MiB pages, aligned); elsewhere calloc. Zeroed either way (calloc's fresh pages from the
       kernel are zero already: no pass over them), freed with free() either way. */
    static void* mocct_table_alloc(size_t n) {
    #if defined(__linux__) && defined(MADV_HUGEPAGE)
        if (n >= ((size_t) 4 << 20)) {
            void* p = NULL;
            if (posix_memalign(&p, (size_t) 2 << 20, n) != 0) return NULL;
            madvise(p, n, MADV_HUGEPAGE);
            memset(p, 0, n);
            return p;
        }
    #endif
        return calloc(n, 1);
    }
    """
    void* mocct_table_alloc(size_t n) nogil
    void __builtin_prefetch(const void* addr) nogil


cdef uint64_t _hash(const unsigned char* key, Py_ssize_t width) noexcept nogil:
    """A 64-bit hash of the key, eight bytes a round (a multiply and a shift each), finished by murmur3's
    fmix64; never 0 (0 marks an empty slot). Byte by byte (FNV-1a), a 90-byte key took some 300 cycles."""
    cdef uint64_t h = 0x9E3779B97F4A7C15ULL ^ <uint64_t> width
    cdef uint64_t w
    cdef Py_ssize_t i = 0, j
    while i + 8 <= width:
        memcpy(&w, key + i, 8)
        h = (h ^ w) * 0xBF58476D1CE4E5B9ULL
        h ^= h >> 31
        i += 8
    if i < width:
        w = 0
        for j in range(width - i):  # the tail byte by byte: a memcpy of a variable length is a libc call
            w |= <uint64_t> key[i + j] << (8 * j)
        h = (h ^ w) * 0xBF58476D1CE4E5B9ULL
        h ^= h >> 31
    h ^= h >> 33
    h *= 0xFF51AFD7ED558CCDULL
    h ^= h >> 33
    h *= 0xC4CEB9FE1A85EC53ULL
    h ^= h >> 33
    return h if h else 1


cdef inline bint _same(const unsigned char* a, const unsigned char* b, Py_ssize_t width) noexcept nogil:
    """Whether the keys ``a`` and ``b`` are equal: eight bytes a compare, inline (memcmp is a libc call)."""
    cdef uint64_t x, y
    cdef Py_ssize_t i = 0
    while i + 8 <= width:
        memcpy(&x, a + i, 8)
        memcpy(&y, b + i, 8)
        if x != y:
            return False
        i += 8
    while i < width:
        if a[i] != b[i]:
            return False
        i += 1
    return True


cdef class Table:
    """A hash table from fixed-width byte keys to doubles (open addressing, linear probing), on one C array.

    A slot holds the key's hash (0: empty), ``nv`` values and the key, side
    by side: a lookup reads one or two cache lines, where three arrays cost a
    cache miss each (the search's tables outgrow the caches: a lookup is a
    miss to memory). Several memos on one key share one table (``nv`` > 1)
    for the same reason. At most two thirds full. About ``(8 + 8 nv + width)
    · 1.5 .. 3`` bytes an entry, where a Python dict from ``bytes`` to
    ``float`` takes some 110 (the key object, the float, the slot).
    """

    def __cinit__(self, Py_ssize_t width, int nv=1):
        self.width = width if width > 0 else 1
        self.nv = nv if nv > 0 else 1
        self.koff = 8 + 8 * self.nv
        self.stride = self.koff + (self.width + 7) // 8 * 8
        self.slots = NULL
        self._alloc(64)

    def __dealloc__(self):
        free(self.slots)

    cdef int _alloc(self, Py_ssize_t cap) except -1:
        self.slots = <unsigned char*> mocct_table_alloc(cap * self.stride)
        if not self.slots:
            raise MemoryError()
        self.cap = cap
        self.size = 0
        return 0

    cdef Py_ssize_t _slot(self, const unsigned char* key, uint64_t h) noexcept:
        """The slot holding ``key``, or the empty slot where it would go."""
        cdef Py_ssize_t mask = self.cap - 1
        cdef Py_ssize_t i = <Py_ssize_t> (h & <uint64_t> mask)
        cdef uint64_t x
        cdef unsigned char* p
        while True:
            p = self.slots + i * self.stride
            x = (<uint64_t*> p)[0]
            if x == 0 or (x == h and _same(p + self.koff, key, self.width)):
                return i
            i = (i + 1) & mask

    cdef bint get(self, const unsigned char* key, double* out) noexcept:
        """Whether ``key`` is in the table (its value in ``out``)."""
        cdef uint64_t h = _hash(key, self.width)
        cdef unsigned char* p = self.slots + self._slot(key, h) * self.stride
        if (<uint64_t*> p)[0] == 0:
            return False
        out[0] = (<double*> (p + 8))[0]
        return True

    cdef void prefetch(self, const unsigned char* key) noexcept:
        """Ask the memory for the slot where ``key``'s probe starts (a lookup soon after finds it in the cache)."""
        cdef uint64_t h = _hash(key, self.width)
        __builtin_prefetch(self.slots + <Py_ssize_t> (h & <uint64_t> (self.cap - 1)) * self.stride)

    cdef double* find(self, const unsigned char* key) noexcept:
        """The values under ``key``, or NULL (valid until the next insertion)."""
        cdef uint64_t h = _hash(key, self.width)
        cdef unsigned char* p = self.slots + self._slot(key, h) * self.stride
        if (<uint64_t*> p)[0] == 0:
            return NULL
        return <double*> (p + 8)

    cdef double* entry(self, const unsigned char* key) except NULL:
        """The values under ``key``, a new entry (its values 0) if it is not in the table (valid until the next insertion)."""
        cdef uint64_t h = _hash(key, self.width)
        cdef Py_ssize_t i = self._slot(key, h)
        cdef unsigned char* p = self.slots + i * self.stride
        if (<uint64_t*> p)[0] == 0:
            if 3 * (self.size + 1) > 2 * self.cap:
                self._grow()
                i = self._slot(key, h)
                p = self.slots + i * self.stride
            (<uint64_t*> p)[0] = h
            memset(p + 8, 0, 8 * self.nv)
            memcpy(p + self.koff, key, self.width)
            self.size += 1
        return <double*> (p + 8)

    cdef int put(self, const unsigned char* key, double v) except -1:
        """Set ``key``'s first value to ``v`` (a new entry's other values are 0, as :meth:`entry` makes them)."""
        self.entry(key)[0] = v
        return 0

    cdef int _grow(self) except -1:
        cdef unsigned char* old = self.slots
        cdef Py_ssize_t cap = self.cap, n = self.size, i, j
        cdef unsigned char* p
        self.slots = NULL
        try:
            self._alloc(2 * cap)
        except MemoryError:
            self.slots, self.cap = old, cap
            raise
        for i in range(cap):
            p = old + i * self.stride
            if (<uint64_t*> p)[0]:
                j = self._slot(p + self.koff, (<uint64_t*> p)[0])
                memcpy(self.slots + j * self.stride, p, self.stride)
        self.size = n
        free(old)
        return 0

    cdef int clear(self) except -1:
        """Empty the table, keeping its size: a bounded memo is emptied when full and fills up again, and
        regrowing it from 64 slots asked the kernel for fresh pages (zeroed, faulted in) at every doubling."""
        memset(self.slots, 0, self.cap * self.stride)
        self.size = 0
        return 0
