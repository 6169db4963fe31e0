# S2 of the paper's Figure 12(b) (Section 6.3): S1 (fig1.yaml) with only two objects moved:
# the yellow o5 is closer to the pink o1, and the pink o4 is a little further from the goal.
# Two robots, three pink and three yellow objects, goal F2, C1 = 1, C2 = 5, mass 1, L = 70 cm.
# Paper reports (ONS, Matlab): 12.5 s, 223 states; plan with T = 2: the pair transfers o1 and
# o5 to the goal (Figure 12(c)), then o2 and o3 (Figure 12(d)).
# Layout choices as in fig1.yaml (horizon 2 = the paper's T, hook overhead 30 cm, robots
# starting 25 cm north of G1); o5 now sits 10 cm behind o1 on the same ray. Optimum 495
# under exact (tied, as in S1, by dropping o1+o5 at o2 instead of G1); at horizon auto the
# optimum is a 3-step chain (488.807).
name: paper-s2
combine: max
horizon: 2
capacity: {solo: 1, pair: 5}
tail_length: 70
costs: {hook: 30}
goals: [{id: G1, at: [150, 150]}]
robots: [{id: r1, at: [150, 175]}, {id: r2, at: [150, 175]}]
objects:
  - {id: o1, at: [150, 290], tags: [pink]}
  - {id: o2, at: [150, 90], tags: [pink]}
  - {id: o3, at: [150, 40], tags: [yellow]}
  - {id: o4, at: [295, 170], tags: [pink]}
  - {id: o5, at: [150, 300], tags: [yellow]}
  - {id: o6, at: [310, 90], tags: [yellow]}
goal: "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4"
