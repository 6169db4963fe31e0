# witnesses: delivery/bundles-of-three
# C2 = 4 lets a pair tow four objects at once; the delivery groups' price of bundles of at most
# three overshoots the optimum (463.12 against 267.43).
name: inner4
mode: pair-only
combine: max
capacity: {solo: 1, pair: 4}
tail_length: 100
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
pairs: [[r1, r2]]
objects:
- {id: o1, at: [100, 10]}
- {id: o2, at: [100, -10]}
- {id: o3, at: [130, 0]}
- {id: o4, at: [108, 0]}
goal: forall o. at(o, G1)
