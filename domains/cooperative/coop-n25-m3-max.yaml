# mocct-smt generate --objects 25 --robots 3 --seed 0 --family cooperative (cooperative lab setting: 600 x 600 arena)
name: coop-n25-m3-s0-max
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
objects:
  - {id: o1, at: [414.4, 181.8], mass: 1}
  - {id: o2, at: [51.6, 20.1], mass: 1}
  - {id: o3, at: [449.2, 484.5], mass: 2}
  - {id: o4, at: [379.6, 445.7], mass: 0.5}
  - {id: o5, at: [297.5, 517.9], mass: 2}
  - {id: o6, at: [327.6, 186.4], mass: 2}
  - {id: o7, at: [90.5, 42.6], mass: 1}
  - {id: o8, at: [436.8, 499.4], mass: 1}
  - {id: o9, at: [332.7, 402.4], mass: 1}
  - {id: o10, at: [289.3, 548.6], mass: 1}
  - {id: o11, at: [374.9, 217.7], mass: 1}
  - {id: o12, at: [101.4, 74.1], mass: 1}
  - {id: o13, at: [464.9, 489.1], mass: 1}
  - {id: o14, at: [362.2, 409.4], mass: 1}
  - {id: o15, at: [313.3, 536.8], mass: 1}
  - {id: o16, at: [331.6, 194.9], mass: 0.5}
  - {id: o17, at: [67.1, 63.6], mass: 1}
  - {id: o18, at: [443.2, 521.8], mass: 2}
  - {id: o19, at: [383.2, 435.5], mass: 2}
  - {id: o20, at: [311.1, 557.1], mass: 1}
  - {id: o21, at: [383.5, 224.1], mass: 1}
  - {id: o22, at: [56.2, 64.4], mass: 1}
  - {id: o23, at: [429.9, 479.1], mass: 1}
  - {id: o24, at: [313.5, 433.1], mass: 1}
  - {id: o25, at: [292.9, 521.9], mass: 1}
goal: forall o. at(o, G1)
