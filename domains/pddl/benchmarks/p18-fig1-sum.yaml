# domains/paper/fig1.yaml, combine: sum
name: fig1-sum
combine: sum
horizon: 2
capacity:
  solo: 1
  pair: 5
tail_length: 70
costs:
  hook: 30
goals:
- id: G1
  at:
  - 150
  - 150
robots:
- id: r1
  at:
  - 150
  - 175
- id: r2
  at:
  - 150
  - 175
objects:
- id: o1
  at:
  - 150
  - 290
  tags:
  - pink
- id: o2
  at:
  - 150
  - 90
  tags:
  - pink
- id: o3
  at:
  - 150
  - 40
  tags:
  - yellow
- id: o4
  at:
  - 260
  - 210
  tags:
  - pink
- id: o5
  at:
  - 40
  - 260
  tags:
  - yellow
- id: o6
  at:
  - 310
  - 90
  tags:
  - yellow
goal: count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4
