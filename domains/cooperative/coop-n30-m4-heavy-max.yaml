# mocct-smt generate --objects 30 --robots 4 --seed 2 --family cooperative --clusters 4 --cluster-radius 80.0 --heavy 0.4 (cooperative lab setting: 600 x 600 arena)
name: coop-n30-m4-s2-max
mode: both
combine: max
horizon: auto
tail_length: 100
capacity: {solo: 1, pair: 3}
goals:
  - {id: G1, at: [300.0, 300.0]}
robots:
  - {id: r1, at: G1}
  - {id: r2, at: G1}
  - {id: r3, at: G1}
  - {id: r4, at: G1}
objects:
  - {id: o1, at: [186.0, 186.8], mass: 0.5}
  - {id: o2, at: [466.7, 142.4], mass: 1}
  - {id: o3, at: [393.4, 356.8], mass: 1}
  - {id: o4, at: [200.2, 52.1], mass: 2}
  - {id: o5, at: [147.2, 243.2], mass: 0.5}
  - {id: o6, at: [376.4, 79.3], mass: 2}
  - {id: o7, at: [274.1, 429.2], mass: 2}
  - {id: o8, at: [107.6, 56.5], mass: 2}
  - {id: o9, at: [128.5, 212.1], mass: 1}
  - {id: o10, at: [407.6, 169.5], mass: 2}
  - {id: o11, at: [349.4, 425.4], mass: 0.5}
  - {id: o12, at: [227.7, 120.4], mass: 1}
  - {id: o13, at: [122.1, 231.8], mass: 2}
  - {id: o14, at: [463.6, 77.7], mass: 1}
  - {id: o15, at: [404.8, 390.4], mass: 1}
  - {id: o16, at: [167.8, 53.5], mass: 1}
  - {id: o17, at: [206.1, 242.6], mass: 1}
  - {id: o18, at: [464.3, 176.9], mass: 1}
  - {id: o19, at: [352.6, 407.9], mass: 1}
  - {id: o20, at: [175.2, 82.4], mass: 2}
  - {id: o21, at: [141.9, 228.4], mass: 1}
  - {id: o22, at: [396.9, 81.5], mass: 2}
  - {id: o23, at: [408.0, 374.0], mass: 1}
  - {id: o24, at: [106.6, 75.9], mass: 2}
  - {id: o25, at: [116.6, 208.1], mass: 2}
  - {id: o26, at: [448.0, 186.1], mass: 1}
  - {id: o27, at: [328.6, 395.0], mass: 1}
  - {id: o28, at: [140.7, 178.1], mass: 2}
  - {id: o29, at: [197.1, 202.5], mass: 2}
  - {id: o30, at: [436.0, 128.0], mass: 1}
goal: forall o. at(o, G1)
