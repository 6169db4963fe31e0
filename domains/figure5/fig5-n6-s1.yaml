# mocct-smt generate --objects 6 --robots 2 --seed 1 (paper Section 6.1 setting: 300 x 300 arena)
name: rand-n6-m2-s1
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
  - {id: o1, at: [153.5, 285.1], mass: 1, tags: [pink, cylinder]}
  - {id: o2, at: [43.2, 284.6], mass: 1, tags: [pink, cylinder]}
  - {id: o3, at: [93.5, 127.0], mass: 1, tags: [pink, cylinder]}
  - {id: o4, at: [248.3, 122.8], mass: 1, tags: [pink, cylinder]}
  - {id: o5, at: [164.9, 8.3], mass: 1, tags: [pink, cylinder]}
  - {id: o6, at: [226.1, 161.4], mass: 1, tags: [pink, cylinder]}
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
