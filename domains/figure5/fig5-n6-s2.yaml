# mocct-smt generate --objects 6 --robots 2 --seed 2 (paper Section 6.1 setting: 300 x 300 arena)
name: rand-n6-m2-s2
mode: both
combine: max
horizon: auto
tail_length: 100
capacity: {solo: 1, pair: 3}
goals:
  - {id: G1, at: [150.0, 150.0]}
robots:
  - {id: r1, at: G1}
  - {id: r2, at: G1}
objects:
  - {id: o1, at: [78.5, 89.5], mass: 1, tags: [pink, cylinder]}
  - {id: o2, at: [244.3, 27.6], mass: 1, tags: [pink, cylinder]}
  - {id: o3, at: [180.0, 218.6], mass: 1, tags: [pink, cylinder]}
  - {id: o4, at: [56.4, 16.5], mass: 1, tags: [pink, cylinder]}
  - {id: o5, at: [82.5, 197.2], mass: 1, tags: [pink, cylinder]}
  - {id: o6, at: [168.7, 45.0], mass: 1, tags: [pink, cylinder]}
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
