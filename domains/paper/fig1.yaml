# The paper's Figure 1 scenario (also S1 of Figure 12(a), Section 6.3): two robots, six objects,
# three pink and three yellow, goal F2: four objects at G1, at least two of them pink.
# C1 = 1, C2 = 5, L = 70. The paper gives no coordinates; this layout follows its figures.
# Paper's plan: the robots first fetch o1 and o4 alone, in parallel; then they dock and
# skim o2 and o3 together to the goal (T = 2).
name: paper-fig1
combine: max
capacity: {solo: 1, pair: 5}
tail_length: 70
goals: [{id: G1, at: [150, 150]}]
robots: [{id: r1, at: G1}, {id: r2, at: G1}]
objects:
  - {id: o1, at: [40, 215], tags: [pink]}
  - {id: o2, at: [150, 20], tags: [pink]}
  - {id: o3, at: [200, 35], tags: [yellow]}
  - {id: o4, at: [270, 170], tags: [pink]}
  - {id: o5, at: [70, 60], tags: [yellow]}
  - {id: o6, at: [260, 290], tags: [yellow]}
goal: "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4"
