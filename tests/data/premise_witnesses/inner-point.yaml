# witnesses: walk/skims-on-hull, delivery/bundles-of-three
# C2 = 4 lets the pair skim four sites, o3 inside the hull of the others: the hull perimeter
# is no closed tour through o3, and the walks bound (630.31) exceeds the optimum (629.51).
name: inner-point
mode: pair-only
combine: max
capacity: {solo: 1, pair: 4}
tail_length: 100
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
pairs: [[r1, r2]]
objects:
- {id: o1, at: [212.1, 69.1]}
- {id: o2, at: [276.9, 108.4]}
- {id: o3, at: [257.8, 76.8]}
- {id: o4, at: [279.4, 68.2]}
goal: forall o. at(o, G1)
