# mocct-smt generate --objects 6 --robots 2 --seed 0 (paper Section 6.1 setting: 300 x 300 arena)
name: rand-n6-m2-s0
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
  - {id: o1, at: [191.1, 80.9], mass: 1, tags: [pink, cylinder]}
  - {id: o2, at: [12.3, 5.0], mass: 1, tags: [pink, cylinder]}
  - {id: o3, at: [244.0, 273.8], mass: 1, tags: [pink, cylinder]}
  - {id: o4, at: [182.0, 218.8], mass: 1, tags: [pink, cylinder]}
  - {id: o5, at: [163.1, 280.5], mass: 1, tags: [pink, cylinder]}
  - {id: o6, at: [244.8, 0.8], mass: 1, tags: [pink, cylinder]}
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
