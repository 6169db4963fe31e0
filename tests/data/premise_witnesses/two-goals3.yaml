# witnesses: routing/at-one-depot
# Issue 30's case, with three objects: each object may end at G1 or at G2. The routing bound
# charges tours back to G1 (the first goal site they all may end at), about twice the optimum
# (which leaves them at G2).
name: two-goals3
mode: single-only
combine: sum
capacity: {solo: 3, pair: 3}
goals: [{id: G1, at: [0, 0]}, {id: G2, at: [100, 0]}]
robots: [{id: r1, at: G1}]
objects:
- {id: o1, at: [90.6, 4.2]}
- {id: o2, at: [98.2, -2.9]}
- {id: o3, at: [94.9, -0.6]}
goal: forall o. at(o, G1) | at(o, G2)
