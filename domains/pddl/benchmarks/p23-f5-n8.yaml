# mocct-smt generate --objects 8 --robots 2 --seed 0 --combine sum
name: f5-n8-s0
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
  - 191.1
  - 80.9
  mass: 1
  tags:
  - pink
  - cylinder
- id: o2
  at:
  - 12.3
  - 5.0
  mass: 1
  tags:
  - pink
  - cylinder
- id: o3
  at:
  - 244.0
  - 273.8
  mass: 1
  tags:
  - pink
  - cylinder
- id: o4
  at:
  - 182.0
  - 218.8
  mass: 1
  tags:
  - pink
  - cylinder
- id: o5
  at:
  - 163.1
  - 280.5
  mass: 1
  tags:
  - pink
  - cylinder
- id: o6
  at:
  - 244.8
  - 0.8
  mass: 1
  tags:
  - pink
  - cylinder
- id: o7
  at:
  - 257.2
  - 10.1
  mass: 1
  tags:
  - pink
  - cylinder
- id: o8
  at:
  - 218.9
  - 52.7
  mass: 1
  tags:
  - pink
  - cylinder
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
