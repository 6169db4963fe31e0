# mocct-smt generate --objects 15 --robots 2 --seed 0 --family cooperative (cooperative lab setting: 600 x 600 arena)
name: coop-n15-m2-s0-max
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
objects:
  - {id: o1, at: [360.9, 210.4], mass: 1}
  - {id: o2, at: [81.5, 56.2], mass: 1}
  - {id: o3, at: [442.5, 478.7], mass: 0.5}
  - {id: o4, at: [349.0, 164.1], mass: 1}
  - {id: o5, at: [110.5, 52.6], mass: 2}
  - {id: o6, at: [445.5, 477.1], mass: 1}
  - {id: o7, at: [359.3, 156.6], mass: 2}
  - {id: o8, at: [91.2, 82.1], mass: 1}
  - {id: o9, at: [435.0, 506.5], mass: 1}
  - {id: o10, at: [327.6, 186.4], mass: 2}
  - {id: o11, at: [90.5, 42.6], mass: 1}
  - {id: o12, at: [436.8, 499.4], mass: 1}
  - {id: o13, at: [348.2, 168.0], mass: 1}
  - {id: o14, at: [32.9, 80.2], mass: 0.5}
  - {id: o15, at: [464.8, 545.7], mass: 1}
goal: forall o. at(o, G1)
