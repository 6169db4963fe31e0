# witnesses: delivery/symmetric-roads, crossing/symmetric-roads
# Roads dearer one way (no coordinates, so nobody skims): the delivery bound reads
# round trips as if each way cost the same, 350 against the optimum 340.
name: one-way-roads
mode: single-only
combine: sum
capacity: {solo: 1, pair: 3}
goals: [{id: G1}]
robots: [{id: r1, at: o1}]
objects: [{id: o1}, {id: o2}, {id: o3}]
distances:
  sites: [o1, o2, o3, G1]
  matrix:
  - [0, 100, 10, 50]
  - [200, 0, 100, 100]
  - [50, 100, 0, 50]
  - [200, 20, 200, 0]
goal: forall o. at(o, G1)
