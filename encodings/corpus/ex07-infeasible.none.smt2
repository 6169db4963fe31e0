; mocct-smt encoding of 'ex07-infeasible', horizon 1, scale 1000000
(set-logic QF_LIA)
(declare-fun c_0 () Int)
(assert (<= 0 c_0))
(assert false)
(check-sat)
(exit)
