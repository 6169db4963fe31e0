# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""The compiled per-state part of the delivery-group bound: ``h_del`` and its grouping ``F``.

The same computation, in the same order and with the same memo table, as
``delivery_bound``'s ``h_del`` and ``_partition`` in
:mod:`mocct_smt.bounds.delivery` (its reference, argued there;
tests/core/test_compiled.py compares the values on random states). The group
prices ``LB(G)`` (``_group_price``, with ``_tree_costs`` and ``_pair_entry``
under it) are :class:`CGroupPrice`, the same enumeration in the same order:
in Python they were most of a search's set-up (the root's groupings meet
every group of up to three required bundles). Masses are the instance's exact integer units, summed as ``int64`` (the
caller keeps the Python bound where they do not fit).
"""

from libc.stdint cimport int64_t, uint16_t, uint64_t
from libc.string cimport memcpy, memset

from ._sorting cimport insertion_sort
from ._table cimport Table
from libc.stdlib cimport free, malloc, realloc

cdef double INF = float("inf")
cdef double NAN = float("nan")


cdef enum:
    HUB_ROOM = 64  # most sites outside ``E`` (``MAX_HUBS`` of the reference, with room)


cdef class CGroupPrice:
    """``LB(G)`` of a group of at most three bundles ((site, mass), sorted by site), made monotone.

    The reference is ``_group_price`` of :mod:`mocct_smt.bounds.delivery`
    (with ``_tree_costs`` and ``_pair_entry``); its module docstring argues
    the bound. Here the same candidates are enumerated in the same order (the
    set partitions and the permutations are read off the reference's own
    helpers once), and every sum is formed in the same order, so the values
    are equal to the last bit. The forests' costs per hub live in one C
    arena indexed from a :class:`Table`; hull perimeters come from
    ``perimeter`` (the instance's) once per skim set.
    """

    def __cinit__(self, *args, **kwargs):
        self.hubs = NULL
        self.hub_of = NULL
        self.w = NULL
        self.phi = NULL
        self.near = NULL
        self.near_n = NULL
        self.arena = NULL

    def __dealloc__(self):
        free(self.hubs)
        free(self.hub_of)
        free(self.w)
        free(self.phi)
        free(self.near)
        free(self.near_n)
        free(self.arena)

    def __init__(self, hubs, w, phi, near, c1, c2, double a_s, double a_p, perimeter, check, partitions, permutations):
        """``partitions[n][k]``: ``set_partitions(range(n), k)`` for ``n`` ≤ 3; ``permutations[k]``: those of ``range(k)``."""
        cdef int i, j, n = len(phi), nh = len(hubs)
        if nh > HUB_ROOM or nh == 0:
            raise ValueError(f"CGroupPrice: {nh} hubs (at most {HUB_ROOM}, at least 1)")
        self.n_sites, self.n_hubs = n, nh
        self.c1, self.c2, self.a_s, self.a_p = c1, c2, a_s, a_p
        self.perimeter, self.check = perimeter, check
        self.hubs = <int*> malloc(nh * sizeof(int))
        self.hub_of = <int*> malloc(n * sizeof(int))
        self.w = <double*> malloc(n * n * sizeof(double))
        self.phi = <double*> malloc(n * sizeof(double))
        self.near = <int*> malloc(nh * nh * sizeof(int))
        self.near_n = <int*> malloc(nh * sizeof(int))
        if not (self.hubs and self.hub_of and self.w and self.phi and self.near and self.near_n):
            raise MemoryError()
        for i in range(n):
            self.phi[i] = phi[i]
            self.hub_of[i] = -1
            for j in range(n):
                self.w[i * n + j] = w[i][j]
        for i in range(nh):
            self.hubs[i] = hubs[i]
            self.hub_of[<int> hubs[i]] = i
        for i in range(nh):
            row = near[hubs[i]]
            self.near_n[i] = len(row)
            for j in range(len(row)):
                self.near[i * nh + j] = self.hub_of[<int> row[j]]
        self._tables(partitions, permutations)
        self.prices = Table(36)
        self.tree_at = Table(37)
        self.hulls = Table(16)
        self.n_trees = 0
        self.cap_trees = 0

    cdef int _tables(self, partitions, permutations) except -1:
        """The set partitions of 1..3 leaves into k blocks and the permutations of k spots, as C tables."""
        cdef int n, k, p, b, i
        memset(self.n_parts, 0, sizeof(self.n_parts))
        for n in range(1, 4):
            for k in range(1, n + 1):
                parts = partitions[n][k]
                self.n_parts[n][k] = len(parts)
                for p in range(len(parts)):
                    for b in range(k):
                        block = parts[p][b]
                        self.block_len[n][k][p][b] = len(block)
                        for i in range(len(block)):
                            self.block_at[n][k][p][b][i] = block[i]
        for k in range(1, 4):
            perms = permutations[k]
            self.n_perms[k] = len(perms)
            for p in range(len(perms)):
                for i in range(k):
                    self.perm[k][p][i] = perms[p][i]
        return 0

    def __call__(self, tuple leaves):
        cdef int sites[3]
        cdef int64_t masses[3]
        cdef Py_ssize_t i, n = len(leaves)
        if not 1 <= n <= 3:
            raise ValueError(f"CGroupPrice: a group of {n} bundles (1 to 3)")
        for i in range(n):
            sites[i] = (<tuple> leaves[i])[0]
            masses[i] = (<tuple> leaves[i])[1]
        return self.price_c(sites, masses, <int> n)

    cdef double price_c(self, const int* sites, const int64_t* masses, int n) except? -1.0:
        """``price`` (the reference's): the cheapest solo or pair entry, at least every sub-group's price."""
        cdef unsigned char key[36]
        cdef int i, j, r, nh = self.n_hubs
        cdef int sub_s[3]
        cdef int64_t sub_m[3]
        cdef int64_t mass = 0
        cdef double got, v, sub
        cdef double* t
        _leaves_key(key, sites, masses, n)
        if self.prices.get(key, &got):
            return got
        for i in range(n):
            mass += masses[i]
        got = INF
        if mass <= self.c1:
            # a solo robot can tow the group, merged into one bundle at a hub
            t = self.arena + self.tree_c(sites, masses, n, n <= 2) * nh
            got = t[0] + self.a_s * 2.0 * self.phi[self.hubs[0]]
            for i in range(1, nh):
                v = t[i] + self.a_s * 2.0 * self.phi[self.hubs[i]]
                if v < got:
                    got = v
        if mass <= self.c2:
            if n == 1 and mass > self.c1:
                # every move of this bundle is a pair's, charged a_p w
                got = self.a_p * 2.0 * self.phi[sites[0]]
            else:
                v = self.pair_entry_c(sites, masses, n)
                if v < got:
                    got = v
        if n > 1 and got < INF:
            for j in range(n):
                r = 0
                for i in range(n):
                    if i != j:
                        sub_s[r] = sites[i]
                        sub_m[r] = masses[i]
                        r += 1
                sub = self.price_c(sub_s, sub_m, r)
                if sub > got:
                    got = sub
        self.prices.put(key, got)  # the groups are few (at most three bundles): unbounded, as the reference's
        return got

    cdef Py_ssize_t tree_c(self, const int* sites, const int64_t* masses, int n, bint heavy_alone) except -1:
        """``tree`` (the reference's): the row of the arena holding the charged cost of the cheapest
        arborescence from the leaves to each hub."""
        cdef unsigned char key[37]
        cdef double at
        cdef int i, j, u, x, r, k = n - 1, nh = self.n_hubs, ns = self.n_sites
        cdef unsigned int part, full = (1u << k) - 1
        cdef int ls[3]
        cdef int rs[3]
        cdef int64_t lm[3]
        cdef int64_t rm[3]
        cdef int64_t mass = 0
        cdef Py_ssize_t li, ri, row
        cdef double merge[HUB_ROOM]
        cdef double coef, v, m
        cdef double* lt
        cdef double* rt
        cdef double* out
        _leaves_key(key, sites, masses, n)
        key[36] = 1 if heavy_alone else 0
        if self.tree_at.get(key, &at):
            return <Py_ssize_t> at
        if n == 1:
            row = self._new_tree()
            out = self.arena + row * nh
            coef = self.a_p if (heavy_alone and masses[0] > self.c1) else self.a_s
            x = sites[0]
            for i in range(nh):
                out[i] = coef * self.w[x * ns + self.hubs[i]]
        else:
            # merge[u]: the leaves split in two subtrees meeting at hub u (every split with the first leaf left)
            for i in range(nh):
                merge[i] = INF
            for part in range(full):
                ls[0], lm[0] = sites[0], masses[0]
                u = 1
                r = 0
                for j in range(k):
                    if part >> j & 1:
                        ls[u], lm[u] = sites[1 + j], masses[1 + j]
                        u += 1
                    else:
                        rs[r], rm[r] = sites[1 + j], masses[1 + j]
                        r += 1
                li = self.tree_c(ls, lm, u, heavy_alone)
                ri = self.tree_c(rs, rm, r, heavy_alone)
                lt = self.arena + li * nh  # after both calls: the arena may have moved
                rt = self.arena + ri * nh
                for i in range(nh):
                    v = lt[i] + rt[i]
                    if v < merge[i]:
                        merge[i] = v
            for i in range(n):
                mass += masses[i]
            coef = self.a_s if mass <= self.c1 else self.a_p
            row = self._new_tree()
            out = self.arena + row * nh
            for j in range(nh):
                m = merge[0] + coef * self.w[self.hubs[0] * ns + self.hubs[j]]
                for i in range(1, nh):
                    v = merge[i] + coef * self.w[self.hubs[i] * ns + self.hubs[j]]
                    if v < m:
                        m = v
                out[j] = m
        self.tree_at.put(key, <double> row)
        return row

    cdef Py_ssize_t _new_tree(self) except -1:
        """A fresh row of the arena (it doubles when full)."""
        cdef Py_ssize_t cap
        cdef double* grown
        if self.n_trees == self.cap_trees:
            cap = 2 * self.cap_trees if self.cap_trees else 64
            grown = <double*> realloc(self.arena, cap * self.n_hubs * sizeof(double))
            if not grown:
                raise MemoryError()
            self.arena, self.cap_trees = grown, cap
        self.n_trees += 1
        return self.n_trees - 1

    cdef double hull_c(self, const int* spots, int k, int a) except? -1.0:
        """``g(S ∪ {a})`` of the sites ``spots``, from ``perimeter`` once per set (keyed on the sorted sites)."""
        cdef int s[4]
        cdef int i, n = k
        cdef double v
        for i in range(k):
            s[i] = spots[i]
        if spots[0] != a:
            s[n] = a
            n += 1
        insertion_sort(s, n)  # at most four sites
        for i in range(n, 4):
            s[i] = -1
        if self.hulls.get(<unsigned char*> s, &v):
            return v
        v = self.perimeter(tuple([s[i] for i in range(n)]))
        self.hulls.put(<unsigned char*> s, v)
        return v

    cdef double pair_entry_c(self, const int* sites, const int64_t* masses, int n) except? -1.0:
        """``pair_entry`` (the reference's): the cheapest forest into a pair entry's skim set plus its charge,
        over every anchor, skim set (in ``combinations`` order), partition and order of the blocks."""
        cdef bint heavy = n <= 2
        cdef double best_v = INF, base, hull, entry, v
        cdef int ai, a, k, i0, i1, i2, n_spots, nh = self.n_hubs
        cdef int spots[HUB_ROOM + 1]
        cdef int S[3]
        self.check()  # a Python call: once per group (the reference checks once per anchor)
        for ai in range(nh):
            a = self.hubs[ai]
            base = self.a_p * 2.0 * self.phi[a]
            if base >= best_v:
                continue
            spots[0] = a
            n_spots = 1 + self.near_n[ai]
            for i0 in range(1, n_spots):
                spots[i0] = self.hubs[self.near[ai * nh + i0 - 1]]
            for k in range(1, n + 1):
                for i0 in range(n_spots):
                    S[0] = spots[i0]
                    if k == 1:
                        hull = self.hull_c(S, 1, a) if S[0] != a else 0.0
                        best_v = self._entries(sites, masses, n, S, 1, heavy, base + self.a_p * hull, best_v)
                        continue
                    for i1 in range(i0 + 1, n_spots):
                        S[1] = spots[i1]
                        if k == 2:
                            hull = self.hull_c(S, 2, a)
                            best_v = self._entries(sites, masses, n, S, 2, heavy, base + self.a_p * hull, best_v)
                            continue
                        for i2 in range(i1 + 1, n_spots):
                            S[2] = spots[i2]
                            hull = self.hull_c(S, 3, a)
                            best_v = self._entries(sites, masses, n, S, 3, heavy, base + self.a_p * hull, best_v)
        return best_v

    cdef double _entries(self, const int* sites, const int64_t* masses, int n, const int* S, int k, bint heavy,
                         double entry, double best_v) except? -1.0:
        """The least of ``best_v`` and the entry ``entry`` into the skim set ``S`` plus the forests of every
        partition of the leaves into ``k`` blocks, each block sent to a site of ``S`` in every order."""
        cdef int p, b, i, o
        cdef int bs[3]
        cdef int64_t bm[3]
        cdef Py_ssize_t rows[3]
        cdef double v, total
        if entry >= best_v:
            return best_v
        for p in range(self.n_parts[n][k]):
            for b in range(k):
                for i in range(self.block_len[n][k][p][b]):
                    o = self.block_at[n][k][p][b][i]
                    bs[i], bm[i] = sites[o], masses[o]
                rows[b] = self.tree_c(bs, bm, self.block_len[n][k][p][b], heavy)
            for o in range(self.n_perms[k]):
                total = 0.0
                for b in range(k):
                    total += self.arena[rows[b] * self.n_hubs + self.hub_of[S[self.perm[k][o][b]]]]
                v = entry + total
                if v < best_v:
                    best_v = v
        return best_v


cdef inline void _leaves_key(unsigned char* key, const int* sites, const int64_t* masses, int n) noexcept:
    """The 36-byte key of up to three leaves: (site + 1, mass) each, zero-padded (no leaf is 0)."""
    cdef int i, s1
    memset(key, 0, 36)
    for i in range(n):
        s1 = sites[i] + 1
        memcpy(key + 12 * i, &s1, 4)
        memcpy(key + 12 * i + 4, &masses[i], 8)


cdef class CPartition:
    """``F``: the cheapest grouping of bundles ((site, mass), sorted by site) into groups of at most three."""

    def __cinit__(self, *args, **kwargs):
        self.c_ok = False

    def __init__(self, price, cmax, Py_ssize_t max_memo, check, int n_sites=65, int n_obj=0, total_mass=-1,
                 share=None):
        """``total_mass``: the objects' total mass where known (a bundle's mass is at most that): below 2**16,
        the memo keys hold each bundle's mass in two bytes, not eight (a narrower key hashes and probes faster).
        ``share``: another grouping of the same instance (the other weighting of the robots) whose memo table
        this one shares, its values beside the other's in one slot: the delivery bound asks both for the
        same bundles, and the second lookup then finds the slot in the cache."""
        self.price = price
        self.c_price = price if isinstance(price, CGroupPrice) else None
        self.cmax = cmax
        self.max_memo = max_memo
        self.check = check
        self.best = {}
        # on C arrays where the sites fit a 64-bit mask: the memo keyed on the bundles' sites and masses
        self.c_ok = n_sites <= 64 and 0 < n_obj <= 64
        self.misses = 0
        if self.c_ok:
            self.nb_max = n_obj  # a bundle holds an object at least
            self.mass_bytes = 2 if 0 <= total_mass < 1 << 16 else 8
            self.prices = Table(36)
            if isinstance(share, CPartition) and (<CPartition> share).c_ok and (<CPartition> share).slot == 1:
                if (<CPartition> share).nb_max != self.nb_max or (<CPartition> share).mass_bytes != self.mass_bytes:
                    raise ValueError("CPartition: a shared memo needs the same instance")
                self.memo = (<CPartition> share).memo
                self.slot = 2
            else:
                self.memo = Table(8 + self.mass_bytes * self.nb_max, 3)  # flags (1: slot 1 known, 2: slot 2), two values
                self.slot = 1

    def __call__(self, tuple bundles):
        cdef int sites[64]
        cdef int64_t masses[64]
        cdef Py_ssize_t i, n = len(bundles)
        if not self.c_ok or n > self.nb_max:
            return self.partition(bundles)
        for i in range(n):
            sites[i] = (<tuple> bundles[i])[0]
            masses[i] = (<tuple> bundles[i])[1]
            if self.mass_bytes == 2 and not 0 <= masses[i] < 1 << 16:
                return self.partition(bundles)  # heavier than the objects: not a bundle of a state
        return self.part_c(sites, masses, <int> n)

    cdef double _price_c(self, const int* sites, const int64_t* masses, int n) except? -1.0:
        """``price`` of the group of the ``n`` (at most 3) leaves, memoised here in front of its own table."""
        cdef unsigned char key[36]
        cdef int i, s1
        cdef double v
        memset(key, 0, 36)
        for i in range(n):
            s1 = sites[i] + 1  # no leaf is 0: a shorter group's padding differs from every leaf
            memcpy(key + 12 * i, &s1, 4)
            memcpy(key + 12 * i + 4, &masses[i], 8)
        if self.c_price is not None:
            return self.c_price.price_c(sites, masses, n)  # memoised there
        if self.prices.get(key, &v):
            return v
        v = self.price(tuple([(sites[i], masses[i]) for i in range(n)]))
        self.prices.put(key, v)  # the group prices are few (groups of at most three): unbounded, as price's
        return v

    cdef double part_c(self, const int* sites, const int64_t* masses, int n) except? -1.0:
        """:meth:`partition` on C arrays (the bundles' sites, ascending, and masses): the same groups in the
        same order, so the same value."""
        if n == 0:
            return 0.0
        cdef unsigned char key[520]
        cdef uint64_t mask = 0
        cdef int i, j, r, x, k = n - 1, w = 8 + self.mass_bytes * self.nb_max
        cdef uint16_t m16
        cdef double got = INF, p, v
        cdef int64_t mass, m0 = masses[0]
        cdef int gs[3]
        cdef int64_t gm[3]
        cdef int sub_s[64]
        cdef int64_t sub_m[64]
        for i in range(n):
            mask |= <uint64_t> 1 << sites[i]
        memset(key, 0, w)
        memcpy(key, &mask, 8)
        if self.mass_bytes == 2:
            for i in range(n):
                m16 = <uint16_t> masses[i]
                memcpy(key + 8 + 2 * i, &m16, 2)
        else:
            memcpy(key + 8, masses, 8 * n)
        cdef double* e = self.memo.find(key)
        if e != NULL and <int> e[0] & self.slot:
            return e[self.slot]
        self.misses += 1
        if not self.misses & 63:
            self.check()  # a Python call: every 64 misses (a miss costs a few microseconds here)
        gs[0] = sites[0]
        gm[0] = m0
        # the groups holding the first bundle: with none, one or two of the rest (combinations order)
        if m0 <= self.cmax:
            p = self._price_c(gs, gm, 1)
            if p < got:
                v = p + self.part_c(sites + 1, masses + 1, k)
                if v < got:
                    got = v
        for i in range(k):
            mass = m0 + masses[1 + i]
            if mass > self.cmax:
                continue
            gs[1] = sites[1 + i]
            gm[1] = masses[1 + i]
            p = self._price_c(gs, gm, 2)
            if p >= got:
                continue
            r = 0
            for j in range(k):
                if j != i:
                    sub_s[r] = sites[1 + j]
                    sub_m[r] = masses[1 + j]
                    r += 1
            v = p + self.part_c(sub_s, sub_m, r)
            if v < got:
                got = v
        for i in range(k):
            for j in range(i + 1, k):
                mass = m0 + masses[1 + i] + masses[1 + j]
                if mass > self.cmax:
                    continue
                gs[1] = sites[1 + i]
                gm[1] = masses[1 + i]
                gs[2] = sites[1 + j]
                gm[2] = masses[1 + j]
                p = self._price_c(gs, gm, 3)
                if p >= got:
                    continue
                r = 0
                for x in range(k):
                    if x != i and x != j:
                        sub_s[r] = sites[1 + x]
                        sub_m[r] = masses[1 + x]
                        r += 1
                v = p + self.part_c(sub_s, sub_m, r)
                if v < got:
                    got = v
        if self.memo.size >= self.max_memo:
            self.memo.clear()  # bounded: a long solve meets configurations without end
        e = self.memo.entry(key)  # again: the recursion above may have moved the table
        e[self.slot] = got
        e[0] = <double> (<int> e[0] | self.slot)
        return got

    cdef double partition(self, tuple bundles) except? -1.0:
        cdef Py_ssize_t n = len(bundles), i, j, r
        if n == 0:
            return 0.0
        got_obj = self.best.get(bundles)
        if got_obj is not None:
            return <double> got_obj
        self.check()
        first = bundles[0]
        cdef int64_t m0 = (<tuple> first)[1]
        cdef tuple rest = bundles[1:]
        cdef Py_ssize_t k = n - 1
        cdef double got = INF, p, v
        cdef int64_t mass
        # the groups holding the first bundle: with none, one or two of the rest (combinations order)
        if m0 <= self.cmax:
            p = self.price((first,))
            if p < got:
                v = p + self.partition(rest)
                if v < got:
                    got = v
        for i in range(k):
            mass = m0 + <int64_t> (<tuple> rest[i])[1]
            if mass > self.cmax:
                continue
            p = self.price((first, rest[i]))
            if p >= got:
                continue
            v = p + self.partition(rest[:i] + rest[i + 1:])
            if v < got:
                got = v
        for i in range(k):
            for j in range(i + 1, k):
                mass = m0 + <int64_t> (<tuple> rest[i])[1] + <int64_t> (<tuple> rest[j])[1]
                if mass > self.cmax:
                    continue
                p = self.price((first, rest[i], rest[j]))
                if p >= got:
                    continue
                v = p + self.partition(rest[:i] + rest[i + 1:j] + rest[j + 1:])
                if v < got:
                    got = v
        if len(self.best) >= self.max_memo:
            self.best.clear()  # bounded: a long solve meets configurations without end
        self.best[bundles] = got
        return got


cdef class CDeliveryBound:
    """``h_del(s)``: the larger of the two weightings of the robots, at least 0."""

    def __cinit__(self, int n_obj, int n_sites, *args):
        cdef Py_ssize_t o = n_obj if n_obj > 0 else 1
        cdef Py_ssize_t s = n_sites if n_sites > 0 else 1
        self.masses = <int64_t*> malloc(o * sizeof(int64_t))
        self.constrained = <char*> malloc(o * sizeof(char))
        self.is_end = <char*> malloc(s * sizeof(char))
        self.phi = <double*> malloc(s * sizeof(double))
        self.load = <int64_t*> malloc(s * sizeof(int64_t))
        self.required = <char*> malloc(s * sizeof(char))
        if not self.masses or not self.constrained or not self.is_end or not self.phi or not self.load or not self.required:
            raise MemoryError()

    def __init__(self, int n_obj, int n_sites, masses, allowed, ends, phi, double mean, by_mean, by_one):
        cdef int i
        self.n_obj, self.n_sites = n_obj, n_sites
        for i in range(n_obj):
            self.masses[i] = masses[i]
            self.constrained[i] = 1 if i in allowed else 0
        for i in range(n_sites):
            self.is_end[i] = 1 if i in ends else 0
            self.phi[i] = float(phi[i])
            self.load[i] = 0
            self.required[i] = 0
        self.masses_py = masses
        self.mean = mean
        self.by_mean = by_mean
        self.by_one = by_one

    cdef tuple _bundles(self, tuple obj_site):
        """The bundles holding an object the goal still needs moved ((site, mass), by site), or None."""
        cdef int o, x, n_req = 0
        for o in range(self.n_obj):
            x = obj_site[o]
            self.load[x] += self.masses[o]
            if self.constrained[o] and not self.is_end[x] and not self.required[x]:
                self.required[x] = 1
                n_req += 1
        cdef list bundles_l = []
        if n_req:
            for x in range(self.n_sites):
                if self.required[x]:
                    bundles_l.append((x, self.load[x]))
        for o in range(self.n_obj):
            x = obj_site[o]
            self.load[x] = 0
            self.required[x] = 0
        if not n_req:
            return None
        return tuple(bundles_l)

    cdef int objects_c(self, const unsigned char* obj, double* f_out, double* u_out) except -1:
        """:meth:`objects_part` at the objects' sites ``obj`` (a byte each), on C arrays where both groupings
        are compiled ones (else through :meth:`objects_part`)."""
        cdef int o, x, n = 0
        cdef int sites[64]
        cdef int64_t bm[64]
        if not (isinstance(self.by_mean, CPartition) and (<CPartition> self.by_mean).c_ok
                and (self.by_one is None or (isinstance(self.by_one, CPartition) and (<CPartition> self.by_one).c_ok))):
            f, u = self.objects_part(tuple([obj[o] for o in range(self.n_obj)]))
            f_out[0] = f
            u_out[0] = u
            return 0
        for o in range(self.n_obj):
            x = obj[o]
            self.load[x] += self.masses[o]
            if self.constrained[o] and not self.is_end[x] and not self.required[x]:
                self.required[x] = 1
                n += 1
        n = 0
        for x in range(self.n_sites):
            if self.required[x]:
                sites[n] = x
                bm[n] = self.load[x]
                n += 1
        for o in range(self.n_obj):
            x = obj[o]
            self.load[x] = 0
            self.required[x] = 0
        if n == 0:
            f_out[0] = NAN
            u_out[0] = NAN
            return 0
        f_out[0] = (<CPartition> self.by_mean).part_c(sites, bm, n)
        if f_out[0] == INF or self.by_one is None:
            u_out[0] = NAN
            return 0
        u_out[0] = (<CPartition> self.by_one).part_c(sites, bm, n)
        return 0

    def objects_part(self, tuple obj_site):
        """The part of ``h_del`` that reads the objects' sites only: ``(F by the mean weight, F by weight 1)``.

        ``nan`` for the first when no bundle needs moving (``h_del`` is 0),
        ``nan`` for the second without the weight-1 grouping. The compiled
        search memoises it on the objects' sites and finishes ``h_del`` from
        the robots' positions as :meth:`__call__` does (:meth:`delivery_form`).
        """
        bundles = self._bundles(obj_site)
        if bundles is None:
            return NAN, NAN
        cdef double f = self.by_mean(bundles)
        if f == INF or self.by_one is None:
            return f, NAN
        return f, <double> self.by_one(bundles)

    def delivery_form(self):
        """What :meth:`__call__` reads besides :meth:`objects_part`: each site's weight ``phi`` and the mean weight."""
        return tuple([self.phi[i] for i in range(self.n_sites)]), self.mean

    def __call__(self, s):
        cdef tuple obj_site = <tuple> (<tuple> s)[0]
        cdef tuple robot_pos = <tuple> (<tuple> s)[1]
        bundles = self._bundles(obj_site)
        if bundles is None:
            return 0.0
        cdef double f = self.by_mean(bundles)
        if f == INF:
            return INF
        cdef double total = 0.0, least = INF, ph
        for p in robot_pos:
            ph = self.phi[<int> p]
            total += ph
            if ph < least:
                least = ph
        cdef double v = f - self.mean * total
        cdef double u
        if self.by_one is not None:
            # the plan costs at least the path of the robot nearest E (weight 1)
            u = <double> self.by_one(bundles) - least
            if u > v:
                v = u
        return v if v > 0.0 else 0.0
