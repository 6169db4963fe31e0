# Issue 30: 13 objects on a unit circle, roads only from o1 (40). lns's per-object root bound once
# charged 160 (the roads), above the one-step plan that skims all 13 from o1 (86.22).
name: circle13
mode: pair-only
combine: max
capacity: {solo: 1, pair: 13}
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
  at: [0.8855, 0.4647]
- id: o3
  at: [0.5681, 0.823]
- id: o4
  at: [0.1205, 0.9927]
- id: o5
  at: [-0.3546, 0.935]
- id: o6
  at: [-0.7485, 0.6631]
- id: o7
  at: [-0.9709, 0.2393]
- id: o8
  at: [-0.9709, -0.2393]
- id: o9
  at: [-0.7485, -0.6631]
- id: o10
  at: [-0.3546, -0.935]
- id: o11
  at: [0.1205, -0.9927]
- id: o12
  at: [0.5681, -0.823]
- id: o13
  at: [0.8855, -0.4647]
distances:
  sites: [o1, o2, o3, o4, o5, o6, o7, o8, o9, o10, o11, o12, o13, G1]
  matrix:
  - [0, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40]
  - [40, 0, null, null, null, null, null, null, null, null, null, null, null, null]
  - [40, null, 0, null, null, null, null, null, null, null, null, null, null, null]
  - [40, null, null, 0, null, null, null, null, null, null, null, null, null, null]
  - [40, null, null, null, 0, null, null, null, null, null, null, null, null, null]
  - [40, null, null, null, null, 0, null, null, null, null, null, null, null, null]
  - [40, null, null, null, null, null, 0, null, null, null, null, null, null, null]
  - [40, null, null, null, null, null, null, 0, null, null, null, null, null, null]
  - [40, null, null, null, null, null, null, null, 0, null, null, null, null, null]
  - [40, null, null, null, null, null, null, null, null, 0, null, null, null, null]
  - [40, null, null, null, null, null, null, null, null, null, 0, null, null, null]
  - [40, null, null, null, null, null, null, null, null, null, null, 0, null, null]
  - [40, null, null, null, null, null, null, null, null, null, null, null, 0, null]
  - [40, null, null, null, null, null, null, null, null, null, null, null, null, 0]
goal: forall o. at(o, G1)
