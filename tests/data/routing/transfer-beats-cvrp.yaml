# A MOCCT plan below the CVRP optimum of the same sites, masses and capacity (docs/ROUTING_BOUNDS.md).
# One robot, capacity 4; u weighs 4, the others 1. The robot tows s to t on its way to u (0, s, t, u lie
# on one line, so the detour is free) and leaves it there; delivers u; then collects y, takes s and t on
# at t, collects z and delivers: 63.32 (exact's optimum). A CVRP route must visit s itself: 64.37.
name: transfer-beats-cvrp
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 4}
goals:
  - {id: depot, at: [0, 0]}
robots:
  - {id: r1, at: depot}
objects:
  - {id: s, at: [5, 0], mass: 1}
  - {id: t, at: [6, 0], mass: 1}
  - {id: u, at: [10, 0], mass: 4}
  - {id: y, at: [6, 10], mass: 1}
  - {id: z, at: [6, -10], mass: 1}
goal: "forall o. at(o, depot)"
