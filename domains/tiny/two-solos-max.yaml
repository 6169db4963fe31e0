# Two robots fetch one object each in parallel; max waits for the slower.
combine: max
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects: [{id: o1, at: [30, 40]}, {id: o2, at: [0, 60]}]
goal: "forall o. at(o, G1)"
