# The F3 instance of the paper's Figure 13 (Section 6.3): 4 robots starting at G1, 10 pink
# objects, 3 goals, C1 = 1, C2 = 5, mass 1, L = 50 cm, goal
# F3 = 0 < num(G2) < num(G1) & num(G3) == num(G1) + num(G2).
# Paper reports (ONS, Matlab): 1353 s, 4469 states; plan with T = 2: first two solo robots
# move o2 and o5 to G1 while a pair moves o3+o9 to G3; then one pair moves o6 to G2 and
# another pair moves o7 to G3 (final counts G1 = 2, G2 = 1, G3 = 3).
# The paper gives no coordinates; layout (cm) and choices, as in fig1.yaml:
# - horizon: 2 (the paper's T); costs.hook: 30 (the solo hooking overhead), so a pair is
#   worth forming to tow a single object when the step leaves time for docking.
# - o2 and o5 about 70 cm from G1 on opposite sides (the solo trips fit in step 1 beside
#   the pair's skim of o3+o9, 8.5 cm apart, on the way to G3); o6 on the segment G1-G2, too
#   long a trip to fit in step 1 with a hook; o7 75 cm from G3, so that two solos from G3
#   (o7 and o9 in step 2) would cost more than the pair.
# `smt` proves the paper's plan optimal, cost 335.322 (217 s alone, 352 s in the loaded bench);
# `astar` proves it too: 82 s and 30 204 states alone on a shared 2-core machine at load 4
# (2026-12-24), and `auto` (proved by astar) in 21 s idle (bench/README.md, proofs.py);
# `exact` does not finish in 5 minutes (4 robots make every step a large product).
name: paper-f3
combine: max
horizon: 2
capacity: {solo: 1, pair: 5}
tail_length: 50
costs: {hook: 30}
goals:
  - {id: G1, at: [150, 150]}
  - {id: G2, at: [30, 260]}
  - {id: G3, at: [260, 40]}
robots: [{id: r1, at: G1}, {id: r2, at: G1}, {id: r3, at: G1}, {id: r4, at: G1}]
objects:
  - {id: o1, at: [30, 30], tags: [pink]}
  - {id: o2, at: [165, 218], tags: [pink]}
  - {id: o3, at: [230, 70], tags: [pink]}
  - {id: o4, at: [280, 280], tags: [pink]}
  - {id: o5, at: [101, 101], tags: [pink]}
  - {id: o6, at: [102, 194], tags: [pink]}
  - {id: o7, at: [190, 12], tags: [pink]}
  - {id: o8, at: [30, 140], tags: [pink]}
  - {id: o9, at: [236, 64], tags: [pink]}
  - {id: o10, at: [200, 290], tags: [pink]}
goal: "0 < num(G2) < num(G1) & num(G3) == num(G1) + num(G2)"
