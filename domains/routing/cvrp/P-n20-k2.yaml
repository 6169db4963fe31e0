# mocct-smt import P-n20-k2.vrp: the paper's reduction of routing to MOCCT
# NAME: P-n20-k2
# TYPE: CVRP
# COMMENT: (Augerat et al, No of trucks: 2, Optimal value: 216)
# EDGE_WEIGHT_TYPE: EUC_2D; the file's integer distances, kept exactly
# depot: node 1; 19 customer(s) as objects c<node> (mass = demand); 2 robot(s) at the depot, capacity 160
# metric: no: the loader's shortest-path closure shortens 8 of 380 entries, so the optimum here can be below the published one
# published optimum source: COMMENT
# published optimum: 216
name: "P-n20-k2"
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 160}
goals:
  - {id: depot}
robots:
  - {id: r1, at: depot}
  - {id: r2, at: depot}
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
  - {id: c17, mass: 26}
  - {id: c18, mass: 17}
  - {id: c19, mass: 6}
  - {id: c20, mass: 15}
distances:
  sites: [depot, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15, c16, c17, c18, c19, c20]
  matrix:
    - [0, 14, 21, 33, 22, 23, 12, 22, 32, 32, 21, 28, 30, 29, 31, 30, 32, 39, 44, 16]
    - [14, 0, 12, 19, 12, 24, 12, 19, 21, 27, 7, 19, 16, 21, 33, 17, 31, 27, 31, 19]
    - [21, 12, 0, 15, 22, 16, 11, 9, 12, 15, 11, 29, 19, 9, 24, 23, 20, 19, 24, 15]
    - [33, 19, 15, 0, 21, 31, 25, 23, 8, 24, 12, 25, 9, 17, 37, 16, 32, 10, 12, 30]
    - [22, 12, 22, 21, 0, 36, 24, 30, 26, 37, 12, 7, 13, 30, 44, 9, 42, 31, 33, 30]
    - [23, 24, 16, 31, 36, 0, 13, 8, 25, 13, 26, 43, 35, 16, 8, 39, 9, 32, 38, 7]
    - [12, 12, 11, 25, 24, 13, 0, 10, 23, 20, 16, 31, 26, 17, 21, 28, 21, 30, 35, 7]
    - [22, 19, 9, 23, 30, 8, 10, 0, 18, 10, 19, 37, 28, 9, 15, 32, 12, 24, 30, 9]
    - [32, 21, 12, 8, 26, 25, 23, 18, 0, 17, 15, 32, 17, 10, 31, 23, 25, 7, 13, 26]
    - [32, 27, 15, 24, 37, 13, 20, 10, 17, 0, 25, 44, 31, 7, 16, 37, 9, 21, 27, 18]
    - [21, 7, 11, 12, 12, 26, 16, 19, 15, 25, 0, 19, 10, 18, 34, 13, 31, 21, 24, 22]
    - [28, 19, 29, 25, 7, 43, 31, 37, 32, 44, 19, 0, 16, 37, 51, 10, 49, 35, 36, 38]
    - [30, 16, 19, 9, 13, 35, 26, 28, 17, 31, 10, 16, 0, 24, 43, 6, 38, 19, 20, 32]
    - [29, 21, 9, 17, 30, 16, 17, 9, 10, 7, 18, 37, 24, 0, 21, 30, 15, 16, 22, 18]
    - [31, 33, 24, 37, 44, 8, 21, 15, 31, 16, 34, 51, 43, 21, 0, 47, 7, 36, 42, 15]
    - [30, 17, 23, 16, 9, 39, 28, 32, 23, 37, 13, 10, 6, 30, 47, 0, 43, 26, 26, 35]
    - [32, 31, 20, 32, 42, 9, 21, 12, 25, 9, 31, 49, 38, 15, 7, 43, 0, 30, 36, 16]
    - [39, 27, 19, 10, 31, 32, 30, 24, 7, 21, 21, 35, 19, 16, 36, 26, 30, 0, 6, 33]
    - [44, 31, 24, 12, 33, 38, 35, 30, 13, 27, 24, 36, 20, 22, 42, 26, 36, 6, 0, 38]
    - [16, 19, 15, 30, 30, 7, 7, 9, 26, 18, 22, 38, 32, 18, 15, 35, 16, 33, 38, 0]
goal: "forall o. at(o, depot)"
