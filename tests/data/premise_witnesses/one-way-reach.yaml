# witnesses: steps_separation/hulls-metric, h_req/hulls-metric, walk/hulls-metric
# Asymmetric roads with coordinates: o3 reaches o1 and o2 within the tail (10) but they are
# 1000 from it and from each other the other way. The separation argument then counts o1 and o2
# as two units' first moves (2 steps), while one pair skims all three from o3 in one step.
name: asym_sep
mode: pair-only
combine: max
capacity: {solo: 1, pair: 3}
tail_length: 50
goals: [{id: G1, at: [30, 0]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
pairs: [[r1, r2]]
objects:
- {id: o1, at: [0, 5]}
- {id: o2, at: [0, -5]}
- {id: o3, at: [5, 0]}
distances:
  sites: [o1, o2, o3, G1]
  matrix:
  - [0, 1000, 1000, 1000]
  - [1000, 0, 1000, 1000]
  - [10, 10, 0, 10]
  - [1000, 1000, 10, 0]
goal: forall o. at(o, G1)
