# Pair-only, one step allowed: the docked pair skims two objects 60 apart in one loop.
mode: pair-only
combine: max
horizon: 1
capacity: {solo: 1, pair: 3}
tail_length: 100
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects: [{id: o1, at: [0, 200]}, {id: o2, at: [60, 200]}]
goal: "forall o. at(o, G1)"
