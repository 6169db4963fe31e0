# mocct-smt generate --objects 4 --robots 2 --seed 3 --combine sum, r1 tail 60, r2 solo capacity 2
name: f5-n4-s3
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
  tail_length: 60
- id: r2
  at: G1
  solo_capacity: 2
objects:
- id: o1
  at:
  - 25.7
  - 71.0
  mass: 1
  tags:
  - pink
  - cylinder
- id: o2
  at:
  - 240.4
  - 174.6
  mass: 1
  tags:
  - pink
  - cylinder
- id: o3
  at:
  - 28.2
  - 129.9
  mass: 1
  tags:
  - pink
  - cylinder
- id: o4
  at:
  - 143.7
  - 47.9
  mass: 1
  tags:
  - pink
  - cylinder
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
