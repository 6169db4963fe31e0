# mocct-smt generate --objects 40 --robots 4 --seed 0 --family cooperative (cooperative lab setting: 600 x 600 arena)
name: coop-n40-m4-s0-max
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
  - {id: o1, at: [377.6, 175.0], mass: 1}
  - {id: o2, at: [56.9, 68.4], mass: 1}
  - {id: o3, at: [421.6, 522.8], mass: 0.5}
  - {id: o4, at: [355.6, 427.2], mass: 1}
  - {id: o5, at: [305.7, 533.2], mass: 2}
  - {id: o6, at: [489.9, 64.9], mass: 2}
  - {id: o7, at: [471.2, 97.3], mass: 1}
  - {id: o8, at: [430.7, 176.1], mass: 2}
  - {id: o9, at: [360.2, 193.5], mass: 2}
  - {id: o10, at: [36.1, 22.0], mass: 1}
  - {id: o11, at: [418.9, 526.6], mass: 0.5}
  - {id: o12, at: [325.0, 417.1], mass: 1}
  - {id: o13, at: [289.6, 491.1], mass: 1}
  - {id: o14, at: [490.1, 36.8], mass: 1}
  - {id: o15, at: [483.8, 30.4], mass: 1}
  - {id: o16, at: [377.9, 127.3], mass: 1}
  - {id: o17, at: [336.7, 202.3], mass: 2}
  - {id: o18, at: [55.4, 11.3], mass: 1}
  - {id: o19, at: [488.6, 535.9], mass: 1}
  - {id: o20, at: [394.1, 397.5], mass: 1}
  - {id: o21, at: [363.9, 525.7], mass: 2}
  - {id: o22, at: [504.8, 41.2], mass: 1}
  - {id: o23, at: [508.6, 97.8], mass: 1}
  - {id: o24, at: [448.6, 108.6], mass: 1}
  - {id: o25, at: [348.3, 185.3], mass: 1}
  - {id: o26, at: [79.7, 12.5], mass: 1}
  - {id: o27, at: [456.4, 543.4], mass: 1}
  - {id: o28, at: [313.7, 432.3], mass: 2}
  - {id: o29, at: [359.5, 531.6], mass: 1}
  - {id: o30, at: [455.4, 41.4], mass: 1}
  - {id: o31, at: [481.2, 56.5], mass: 1}
  - {id: o32, at: [418.7, 102.4], mass: 1}
  - {id: o33, at: [380.3, 177.6], mass: 1}
  - {id: o34, at: [72.2, 43.7], mass: 0.5}
  - {id: o35, at: [443.3, 535.0], mass: 2}
  - {id: o36, at: [387.4, 409.9], mass: 1}
  - {id: o37, at: [321.0, 544.0], mass: 1}
  - {id: o38, at: [477.4, 32.6], mass: 1}
  - {id: o39, at: [499.4, 79.2], mass: 1}
  - {id: o40, at: [388.4, 117.3], mass: 0.5}
goal: forall o. at(o, G1)
