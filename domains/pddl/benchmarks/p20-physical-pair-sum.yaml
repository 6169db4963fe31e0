# domains/paper/physical-pair-only.yaml, combine: sum
name: physical-pair-only-sum
mode: pair-only
combine: sum
capacity:
  solo: 1
  pair: 5
tail_length: 100
goals:
- id: G1
  at:
  - 250
  - 250
robots:
- id: r1
  at: G1
- id: r2
  at: G1
pairs:
- - r1
  - r2
objects:
- id: o1
  at:
  - 70
  - 430
  tags:
  - pink
  - cylinder
- id: o2
  at:
  - 70
  - 70
  tags:
  - pink
  - cylinder
- id: o3
  at:
  - 390
  - 250
  tags:
  - pink
  - cylinder
- id: o4
  at:
  - 430
  - 300
  tags:
  - pink
  - cylinder
- id: o5
  at:
  - 430
  - 200
  tags:
  - pink
  - cylinder
- id: o6
  at:
  - 460
  - 260
  tags:
  - pink
  - cylinder
- id: o7
  at:
  - 420
  - 250
  tags:
  - pink
  - cylinder
goal: forall o. pink(o) & cylinder(o) -> at(o, G1)
