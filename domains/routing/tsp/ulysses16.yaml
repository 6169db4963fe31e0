# mocct-smt import ulysses16.tsp: the paper's reduction of routing to MOCCT
# NAME: ulysses16.tsp
# TYPE: TSP
# COMMENT: Odyssey of Ulysses (Groetschel/Padberg)
# EDGE_WEIGHT_TYPE: GEO; the file's integer distances, kept exactly
# depot: node 1; 15 customer(s) as objects c<node> (mass = 1); 1 robot(s) at the depot, capacity 15
# metric: yes (the loader's shortest-path closure changes nothing)
# published optimum source: bestSolutions.txt
# published optimum: 6859
name: "ulysses16"
mode: single-only
combine: sum
horizon: auto
capacity: {solo: 15}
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
  - {id: c15, mass: 1}
  - {id: c16, mass: 1}
distances:
  sites: [depot, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15, c16]
  matrix:
    - [0, 509, 501, 312, 1019, 736, 656, 60, 1039, 726, 2314, 479, 448, 479, 619, 150]
    - [509, 0, 126, 474, 1526, 1226, 1133, 532, 1449, 1122, 2789, 958, 941, 978, 1127, 542]
    - [501, 126, 0, 541, 1516, 1184, 1084, 536, 1371, 1045, 2728, 913, 904, 946, 1115, 499]
    - [312, 474, 541, 0, 1157, 980, 919, 271, 1333, 1029, 2553, 751, 704, 720, 783, 455]
    - [1019, 1526, 1516, 1157, 0, 478, 583, 996, 858, 855, 1504, 677, 651, 600, 401, 1033]
    - [736, 1226, 1184, 980, 478, 0, 115, 740, 470, 379, 1581, 271, 289, 261, 308, 687]
    - [656, 1133, 1084, 919, 583, 115, 0, 667, 455, 288, 1661, 177, 216, 207, 343, 592]
    - [60, 532, 536, 271, 996, 740, 667, 0, 1066, 759, 2320, 493, 454, 479, 598, 206]
    - [1039, 1449, 1371, 1333, 858, 470, 455, 1066, 0, 328, 1387, 591, 650, 656, 776, 933]
    - [726, 1122, 1045, 1029, 855, 379, 288, 759, 328, 0, 1697, 333, 400, 427, 622, 610]
    - [2314, 2789, 2728, 2553, 1504, 1581, 1661, 2320, 1387, 1697, 0, 1838, 1868, 1841, 1789, 2248]
    - [479, 958, 913, 751, 677, 271, 177, 493, 591, 333, 1838, 0, 68, 105, 336, 417]
    - [448, 941, 904, 704, 651, 289, 216, 454, 650, 400, 1868, 68, 0, 52, 287, 406]
    - [479, 978, 946, 720, 600, 261, 207, 479, 656, 427, 1841, 105, 52, 0, 237, 449]
    - [619, 1127, 1115, 783, 401, 308, 343, 598, 776, 622, 1789, 336, 287, 237, 0, 636]
    - [150, 542, 499, 455, 1033, 687, 592, 206, 933, 610, 2248, 417, 406, 449, 636, 0]
goal: "forall o. at(o, depot)"
