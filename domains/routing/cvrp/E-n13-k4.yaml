# mocct-smt import E-n13-k4.vrp: the paper's reduction of routing to MOCCT
# NAME: eil13
# TYPE: CVRP
# COMMENT: (Eilon et al, Min no of trucks: 4, Optimal value: 247)
# EDGE_WEIGHT_TYPE: EXPLICIT (LOWER_ROW); the file's integer distances, kept exactly
# depot: node 1; 12 customer(s) as objects c<node> (mass = demand); 4 robot(s) at the depot, capacity 6000
# metric: no: the loader's shortest-path closure shortens 78 of 156 entries, so the optimum here can be below the published one
# published optimum source: COMMENT
# published optimum: 247
name: "E-n13-k4"
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 6000}
goals:
  - {id: depot}
robots:
  - {id: r1, at: depot}
  - {id: r2, at: depot}
  - {id: r3, at: depot}
  - {id: r4, at: depot}
objects:
  - {id: c2, mass: 1200}
  - {id: c3, mass: 1700}
  - {id: c4, mass: 1500}
  - {id: c5, mass: 1400}
  - {id: c6, mass: 1700}
  - {id: c7, mass: 1400}
  - {id: c8, mass: 1200}
  - {id: c9, mass: 1900}
  - {id: c10, mass: 1800}
  - {id: c11, mass: 1600}
  - {id: c12, mass: 1700}
  - {id: c13, mass: 1100}
distances:
  sites: [depot, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13]
  matrix:
    - [0, 9, 14, 23, 32, 50, 21, 49, 30, 27, 35, 28, 18]
    - [9, 0, 21, 22, 36, 52, 24, 51, 36, 37, 41, 30, 20]
    - [14, 21, 0, 25, 38, 5, 31, 7, 36, 43, 29, 7, 6]
    - [23, 22, 25, 0, 42, 12, 35, 17, 44, 31, 31, 11, 6]
    - [32, 36, 38, 42, 0, 22, 37, 16, 46, 37, 29, 13, 14]
    - [50, 52, 5, 12, 22, 0, 41, 23, 10, 39, 9, 17, 16]
    - [21, 24, 31, 35, 37, 41, 0, 26, 21, 19, 10, 25, 12]
    - [49, 51, 7, 17, 16, 23, 26, 0, 30, 28, 16, 27, 12]
    - [30, 36, 36, 44, 46, 10, 21, 30, 0, 25, 22, 10, 20]
    - [27, 37, 43, 31, 37, 39, 19, 28, 25, 0, 20, 16, 8]
    - [35, 41, 29, 31, 29, 9, 10, 16, 22, 20, 0, 10, 10]
    - [28, 30, 7, 11, 13, 17, 25, 27, 10, 16, 10, 0, 10]
    - [18, 20, 6, 6, 14, 16, 12, 12, 20, 8, 10, 10, 0]
goal: "forall o. at(o, depot)"
