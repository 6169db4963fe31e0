# Two goals, num() goals: one object to each goal; robots start between them.
combine: sum
goals: [{id: G1, at: [0, 0]}, {id: G2, at: [100, 0]}]
robots: [{id: r1, at: [50, 0]}]
objects: [{id: o1, at: [0, 30]}, {id: o2, at: [100, 40]}]
goal: "num(G1) == 1 & num(G2) == 1"
