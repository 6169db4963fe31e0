# witnesses: h_req/hulls-metric, h_pair/hulls-metric, walk/hulls-metric, count/hulls-metric, last_step/hulls-metric, delivery/hulls-metric, crossing/hulls-metric
# A pair skims three objects on a unit circle for a short hull, while the road matrix puts them
# 80 apart (only o1's roads exist). Charging each object's road distance (2 x 80) overshoots the
# one-step plan (85.196). The same instance breaks h_pair, walk, count, last_step and delivery
# without hulls-metric.
name: circle3
mode: pair-only
combine: max
capacity: {solo: 1, pair: 3}
tail_length: 50
goals:
- id: G1
  at: [50, 0]
robots:
- {id: r1, at: G1}
- {id: r2, at: G1}
pairs:
- [r1, r2]
objects:
- id: o1
  at: [1.0, 0.0]
- id: o2
  at: [-0.5, 0.866]
- id: o3
  at: [-0.5, -0.866]
distances:
  sites: [o1, o2, o3, G1]
  matrix:
  - [0, 40, 40, 40]
  - [40, 0, null, null]
  - [40, null, 0, null]
  - [40, null, null, 0]
goal: forall o. at(o, G1)
