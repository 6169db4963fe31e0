# mocct-smt generate --objects 20 --robots 3 --seed 1 --family cooperative --goals 2 --combine sum --robots-at spread (cooperative lab setting: 600 x 600 arena)
name: coop-n20-m3-s1-sum
mode: both
combine: sum
horizon: auto
tail_length: 100
capacity: {solo: 1, pair: 3}
goals:
  - {id: G1, at: [300.0, 300.0]}
  - {id: G2, at: [283.1, 164.4]}
robots:
  - {id: r1, at: [4.3, 387.4]}
  - {id: r2, at: [431.9, 501.3]}
  - {id: r3, at: [169.1, 129.1]}
objects:
  - {id: o1, at: [303.0, 568.6], mass: 2}
  - {id: o2, at: [112.6, 559.6], mass: 0.5}
  - {id: o3, at: [247.8, 255.6], mass: 1}
  - {id: o4, at: [461.9, 221.0], mass: 0.5}
  - {id: o5, at: [303.0, 547.5], mass: 1}
  - {id: o6, at: [150.3, 522.7], mass: 1}
  - {id: o7, at: [230.6, 284.5], mass: 1}
  - {id: o8, at: [473.0, 219.0], mass: 2}
  - {id: o9, at: [313.8, 525.3], mass: 1}
  - {id: o10, at: [88.5, 523.4], mass: 2}
  - {id: o11, at: [237.3, 274.7], mass: 1}
  - {id: o12, at: [488.0, 226.0], mass: 1}
  - {id: o13, at: [303.4, 570.9], mass: 1}
  - {id: o14, at: [86.4, 526.9], mass: 1}
  - {id: o15, at: [204.4, 243.6], mass: 1}
  - {id: o16, at: [482.9, 220.0], mass: 1}
  - {id: o17, at: [310.6, 510.6], mass: 1}
  - {id: o18, at: [124.9, 510.2], mass: 2}
  - {id: o19, at: [240.3, 281.3], mass: 1}
  - {id: o20, at: [494.2, 221.4], mass: 1}
goal: forall o. (at(o, G1) | at(o, G2))
