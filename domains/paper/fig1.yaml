# The paper's Figure 1 scenario, also S1 of Figure 12(a) (Section 6.3): two robots, six
# objects, three pink and three yellow, goal F2 (four objects at G1, at least two pink),
# C1 = 1, C2 = 5, mass 1, L = 70 cm.
# Paper reports (ONS, Matlab): 26.4 s, 517 states; plan with T = 2: the robots first fetch
# o1 and o4 alone, in parallel; then they dock and skim o2 and o3 together to the goal.
# The paper gives no coordinates. This layout (cm) puts o2 and o3 on a ray south of G1 and
# o1 on the opposite ray, so that under the SPEC's step model the paper's plan is optimal:
# - horizon: 2 (the paper's T). Without it, the step model prefers more, cheaper steps that
#   hop bundles from site to site (a two-site skim never beats two hops, by the triangle
#   inequality): the optimum at horizon auto is a 3-step chain (cost 488.807, not 505).
# - costs.hook: 30. The paper's solo robots wind their tails around an object (Section
#   6.2.2); with no hook overhead, two solos in parallel are never worse than a pair towing
#   two objects from the goal, so the paper's pair step could at best tie.
# - Robots start together 25 cm north of G1, so fetching o1/o4 first beats docking first.
# Under max combine the optimum (505) is shared with plans that drop o1 and o4 at o2 instead
# of G1 (o1, G1 and o2 are collinear); `exact` returns the paper's plan.
name: paper-fig1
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
  - {id: o4, at: [260, 210], tags: [pink]}
  - {id: o5, at: [40, 260], tags: [yellow]}
  - {id: o6, at: [310, 90], tags: [yellow]}
goal: "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4"
