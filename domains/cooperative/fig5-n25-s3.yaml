# mocct-smt generate --objects 25 --robots 2 --seed 3 (paper Section 6.1 setting: 300 x 300 arena)
name: rand-n25-m2-s3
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
  - {id: o1, at: [25.7, 71.0], mass: 1, tags: [pink, cylinder]}
  - {id: o2, at: [240.4, 174.6], mass: 1, tags: [pink, cylinder]}
  - {id: o3, at: [28.2, 129.9], mass: 1, tags: [pink, cylinder]}
  - {id: o4, at: [143.7, 47.9], mass: 1, tags: [pink, cylinder]}
  - {id: o5, at: [220.4, 34.1], mass: 1, tags: [pink, cylinder]}
  - {id: o6, at: [117.4, 155.0], mass: 1, tags: [pink, cylinder]}
  - {id: o7, at: [129.2, 176.0], mass: 1, tags: [pink, cylinder]}
  - {id: o8, at: [221.4, 286.9], mass: 1, tags: [pink, cylinder]}
  - {id: o9, at: [85.3, 194.6], mass: 1, tags: [pink, cylinder]}
  - {id: o10, at: [208.9, 87.8], mass: 1, tags: [pink, cylinder]}
  - {id: o11, at: [0.4, 292.0], mass: 1, tags: [pink, cylinder]}
  - {id: o12, at: [89.5, 94.2], mass: 1, tags: [pink, cylinder]}
  - {id: o13, at: [267.5, 175.5], mass: 1, tags: [pink, cylinder]}
  - {id: o14, at: [141.4, 232.0], mass: 1, tags: [pink, cylinder]}
  - {id: o15, at: [9.1, 212.1], mass: 1, tags: [pink, cylinder]}
  - {id: o16, at: [112.3, 27.3], mass: 1, tags: [pink, cylinder]}
  - {id: o17, at: [198.2, 279.4], mass: 1, tags: [pink, cylinder]}
  - {id: o18, at: [62.2, 189.0], mass: 1, tags: [pink, cylinder]}
  - {id: o19, at: [89.4, 222.5], mass: 1, tags: [pink, cylinder]}
  - {id: o20, at: [216.6, 65.6], mass: 1, tags: [pink, cylinder]}
  - {id: o21, at: [249.0, 197.3], mass: 1, tags: [pink, cylinder]}
  - {id: o22, at: [204.8, 246.0], mass: 1, tags: [pink, cylinder]}
  - {id: o23, at: [128.6, 227.6], mass: 1, tags: [pink, cylinder]}
  - {id: o24, at: [263.5, 30.7], mass: 1, tags: [pink, cylinder]}
  - {id: o25, at: [254.9, 118.2], mass: 1, tags: [pink, cylinder]}
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
