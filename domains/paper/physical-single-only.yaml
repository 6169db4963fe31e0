# The paper's physical experiment (Section 6.2.4, Figures 8-11), in the single-only setting:
# seven pink cylinders towed to the centre of a 5 m x 5 m room by two robots,
# C1 = 1, C2 = 5, mass 1 each, L = 100 cm. The paper reports plans of 4 (single-only),
# 3 (pair-only) and 2 (both) steps; the layout follows Figure 9: one object upper-left,
# one lower-left, five clustered on the right (all five within L of o7).
# Under the SPEC step model the fewest steps of any plan are 2 (both), 3 (pair-only)
# and 4 (single-only): astar proves no plan within one step less and finds the
# cheapest plan with that many steps (tests/engines/test_physical.py); ons, the
# paper's planner, returns plans of exactly 2, 3 and 4 steps. With the default
# horizon (7) the cost-optimal plans use more, cheaper steps, because towing a
# bundle onto its neighbour and on costs less than skimming the hull
# (both: 5 steps, cost 974.2; pair-only: 7 steps, cost 1394.0).
name: physical-single-only
mode: single-only
combine: max
capacity: {solo: 1, pair: 5}
tail_length: 100
goals: [{id: G1, at: [250, 250]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects:
  - {id: o1, at: [70, 430], tags: [pink, cylinder]}
  - {id: o2, at: [70, 70], tags: [pink, cylinder]}
  - {id: o3, at: [390, 250], tags: [pink, cylinder]}
  - {id: o4, at: [430, 300], tags: [pink, cylinder]}
  - {id: o5, at: [430, 200], tags: [pink, cylinder]}
  - {id: o6, at: [460, 260], tags: [pink, cylinder]}
  - {id: o7, at: [420, 250], tags: [pink, cylinder]}
goal: "forall o. pink(o) & cylinder(o) -> at(o, G1)"
