# Issue 30: each object may end at G1 or on o1's site (an object site, not a goal). No routing bound
# may apply; lns once reported a lower bound above the optimum on such a goal.
name: object-site-or
mode: single-only
combine: sum
capacity: {solo: 3, pair: 3}
goals: [{id: G1, at: [0, 0]}, {id: G2, at: [100, 0]}]
robots: [{id: r1, at: G1}]
objects:
- {id: o1, at: [90.6, 4.2]}
- {id: o2, at: [98.2, -2.9]}
- {id: o3, at: [94.9, -0.6]}
goal: forall o. at(o, G1) | at(o, o1)
