# One robot, one object: out and back along a 3-4-5 triangle.
combine: max
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}]
objects: [{id: o1, at: [30, 40]}]
goal: "forall o. at(o, G1)"
