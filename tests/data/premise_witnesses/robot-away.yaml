# witnesses: routing/robots-at-depot
# The robot starts on o1, away from the depot: the routing bound's closed tours from the depot
# charge the walk out to o1 that the robot never makes.
name: robot-away
mode: single-only
combine: sum
capacity: {solo: 1, pair: 3}
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: o1}]
objects:
- {id: o1, at: [100, 0]}
- {id: o2, at: [0, 30]}
goal: forall o. at(o, G1)
