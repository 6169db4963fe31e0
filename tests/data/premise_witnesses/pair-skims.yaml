# witnesses: routing/solo-only
# Two robots may dock and skim the three objects in one trip; the routing bound charges one
# tour per object (solo capacity 1), more than the pair's trip.
name: pair-skims
mode: both
combine: sum
capacity: {solo: 1, pair: 3}
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects:
- {id: o1, at: [100, 5]}
- {id: o2, at: [100, -5]}
- {id: o3, at: [105, 0]}
goal: forall o. at(o, G1)
