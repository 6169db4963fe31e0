# mocct-smt import burma14.tsp: the paper's reduction of routing to MOCCT
# NAME: burma14
# TYPE: TSP
# COMMENT: 14-Staedte in Burma (Zaw Win)
# EDGE_WEIGHT_TYPE: GEO; the file's integer distances, kept exactly
# depot: node 1; 13 customer(s) as objects c<node> (mass = 1); 1 robot(s) at the depot, capacity 13
# metric: yes (the loader's shortest-path closure changes nothing)
# published optimum source: bestSolutions.txt
# published optimum: 3323
name: "burma14"
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 13}
goals:
  - {id: depot}
robots:
  - {id: r1, at: depot}
objects:
  - {id: c2, mass: 1}
  - {id: c3, mass: 1}
  - {id: c4, mass: 1}
  - {id: c5, mass: 1}
  - {id: c6, mass: 1}
  - {id: c7, mass: 1}
  - {id: c8, mass: 1}
  - {id: c9, mass: 1}
  - {id: c10, mass: 1}
  - {id: c11, mass: 1}
  - {id: c12, mass: 1}
  - {id: c13, mass: 1}
  - {id: c14, mass: 1}
distances:
  sites: [depot, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14]
  matrix:
    - [0, 153, 510, 706, 966, 581, 455, 70, 160, 372, 157, 567, 342, 398]
    - [153, 0, 422, 664, 997, 598, 507, 197, 311, 479, 310, 581, 417, 376]
    - [510, 422, 0, 289, 744, 390, 437, 491, 645, 880, 618, 374, 455, 211]
    - [706, 664, 289, 0, 491, 265, 410, 664, 804, 1070, 768, 259, 499, 310]
    - [966, 997, 744, 491, 0, 400, 514, 902, 990, 1261, 947, 418, 635, 636]
    - [581, 598, 390, 265, 400, 0, 168, 522, 634, 910, 593, 19, 284, 239]
    - [455, 507, 437, 410, 514, 168, 0, 389, 482, 757, 439, 163, 124, 232]
    - [70, 197, 491, 664, 902, 522, 389, 0, 154, 406, 133, 508, 273, 355]
    - [160, 311, 645, 804, 990, 634, 482, 154, 0, 276, 43, 623, 358, 498]
    - [372, 479, 880, 1070, 1261, 910, 757, 406, 276, 0, 318, 898, 633, 761]
    - [157, 310, 618, 768, 947, 593, 439, 133, 43, 318, 0, 582, 315, 464]
    - [567, 581, 374, 259, 418, 19, 163, 508, 623, 898, 582, 0, 275, 221]
    - [342, 417, 455, 499, 635, 284, 124, 273, 358, 633, 315, 275, 0, 247]
    - [398, 376, 211, 310, 636, 239, 232, 355, 498, 761, 464, 221, 247, 0]
goal: "forall o. at(o, depot)"
