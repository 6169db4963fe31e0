# F1: only pink cylinders must reach G1; the yellow one stays.
combine: sum
goals: [{id: G1, at: [0, 0]}]
robots: [{id: r1, at: G1}]
objects:
  - {id: o1, at: [0, 50], tags: [pink, cylinder]}
  - {id: o2, at: [0, -80], tags: [yellow, cylinder]}
goal: "forall o. pink(o) & cylinder(o) -> at(o, G1)"
