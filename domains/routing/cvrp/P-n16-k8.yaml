# mocct-smt import P-n16-k8.vrp: the paper's reduction of routing to MOCCT
# NAME: P-n16-k8
# TYPE: CVRP
# COMMENT: (Augerat et al, No of trucks: 8, Optimal value: 450)
# EDGE_WEIGHT_TYPE: EUC_2D; the file's integer distances, kept exactly
# depot: node 1; 15 customer(s) as objects c<node> (mass = demand); 8 robot(s) at the depot, capacity 35
# metric: no: the loader's shortest-path closure shortens 4 of 240 entries, so the optimum here can be below the published one
# published optimum source: COMMENT
# published optimum: 450
name: "P-n16-k8"
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 35}
goals:
  - {id: depot}
robots:
  - {id: r1, at: depot}
  - {id: r2, at: depot}
  - {id: r3, at: depot}
  - {id: r4, at: depot}
  - {id: r5, at: depot}
  - {id: r6, at: depot}
  - {id: r7, at: depot}
  - {id: r8, at: depot}
objects:
  - {id: c2, mass: 19}
  - {id: c3, mass: 30}
  - {id: c4, mass: 16}
  - {id: c5, mass: 23}
  - {id: c6, mass: 11}
  - {id: c7, mass: 31}
  - {id: c8, mass: 15}
  - {id: c9, mass: 28}
  - {id: c10, mass: 8}
  - {id: c11, mass: 8}
  - {id: c12, mass: 7}
  - {id: c13, mass: 14}
  - {id: c14, mass: 6}
  - {id: c15, mass: 19}
  - {id: c16, mass: 11}
distances:
  sites: [depot, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15, c16]
  matrix:
    - [0, 14, 21, 33, 22, 23, 12, 22, 32, 32, 21, 28, 30, 29, 31, 30]
    - [14, 0, 12, 19, 12, 24, 12, 19, 21, 27, 7, 19, 16, 21, 33, 17]
    - [21, 12, 0, 15, 22, 16, 11, 9, 12, 15, 11, 29, 19, 9, 24, 23]
    - [33, 19, 15, 0, 21, 31, 25, 23, 8, 24, 12, 25, 9, 17, 37, 16]
    - [22, 12, 22, 21, 0, 36, 24, 30, 26, 37, 12, 7, 13, 30, 44, 9]
    - [23, 24, 16, 31, 36, 0, 13, 8, 25, 13, 26, 43, 35, 16, 8, 39]
    - [12, 12, 11, 25, 24, 13, 0, 10, 23, 20, 16, 31, 26, 17, 21, 28]
    - [22, 19, 9, 23, 30, 8, 10, 0, 18, 10, 19, 37, 28, 9, 15, 32]
    - [32, 21, 12, 8, 26, 25, 23, 18, 0, 17, 15, 32, 17, 10, 31, 23]
    - [32, 27, 15, 24, 37, 13, 20, 10, 17, 0, 25, 44, 31, 7, 16, 37]
    - [21, 7, 11, 12, 12, 26, 16, 19, 15, 25, 0, 19, 10, 18, 34, 13]
    - [28, 19, 29, 25, 7, 43, 31, 37, 32, 44, 19, 0, 16, 37, 51, 10]
    - [30, 16, 19, 9, 13, 35, 26, 28, 17, 31, 10, 16, 0, 24, 43, 6]
    - [29, 21, 9, 17, 30, 16, 17, 9, 10, 7, 18, 37, 24, 0, 21, 30]
    - [31, 33, 24, 37, 44, 8, 21, 15, 31, 16, 34, 51, 43, 21, 0, 47]
    - [30, 17, 23, 16, 9, 39, 28, 32, 23, 37, 13, 10, 6, 30, 47, 0]
goal: "forall o. at(o, depot)"
