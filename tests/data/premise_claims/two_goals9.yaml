# Issue 30: every object may end at G1 or at G2. The routing bound (tours back to G1) once
# proved `optimal` 197.880 here; astar proves 124.712 (the objects end at G2).
name: two_goals9
mode: single-only
combine: sum
capacity: {solo: 9, pair: 9}
goals: [{id: G1, at: [0, 0]}, {id: G2, at: [100, 0]}]
robots: [{id: r1, at: G1}]
objects:
- {id: o1, at: [90.6, 4.2]}
- {id: o2, at: [98.2, -2.9]}
- {id: o3, at: [94.9, -0.6]}
- {id: o4, at: [96.8, 3.5]}
- {id: o5, at: [90.1, -5.7]}
- {id: o6, at: [99.0, -0.8]}
- {id: o7, at: [98.1, -6.0]}
- {id: o8, at: [94.3, 2.7]}
- {id: o9, at: [91.7, 5.3]}
goal: forall o. at(o, G1) | at(o, G2)
