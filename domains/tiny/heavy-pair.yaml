# An object of mass 2: no robot tows it alone, so the two dock and tow it together.
combine: max
capacity: {solo: 1, pair: 3}
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects: [{id: o1, at: [0, 100], mass: 2}]
goal: "forall o. at(o, G1)"
