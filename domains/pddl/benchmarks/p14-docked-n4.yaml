# mocct-smt generate --objects 4 --robots 2 --seed 2 --combine sum, pairs: [[r1, r2]]
name: f5-n4-s2
mode: both
combine: sum
horizon: auto
tail_length: 100
capacity:
  solo: 1
  pair: 3
goals:
- id: G1
  at:
  - 150.0
  - 150.0
robots:
- id: r1
  at: G1
- id: r2
  at: G1
objects:
- id: o1
  at:
  - 78.5
  - 89.5
  mass: 1
  tags:
  - pink
  - cylinder
- id: o2
  at:
  - 244.3
  - 27.6
  mass: 1
  tags:
  - pink
  - cylinder
- id: o3
  at:
  - 180.0
  - 218.6
  mass: 1
  tags:
  - pink
  - cylinder
- id: o4
  at:
  - 56.4
  - 16.5
  mass: 1
  tags:
  - pink
  - cylinder
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
pairs:
- - r1
  - r2
