# witnesses: routing/sum-of-walks
# combine: max: the two robots fetch o1 and o2 in one step that costs one round trip (200);
# the routing bound adds both tours (400).
name: parallel
mode: single-only
combine: max
capacity: {solo: 1, pair: 3}
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects:
- {id: o1, at: [100, 0]}
- {id: o2, at: [-100, 0]}
goal: forall o. at(o, G1)
