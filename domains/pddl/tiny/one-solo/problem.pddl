(define (problem mocct-one-solo-problem)
 (:domain mocct-one-solo-domain)
 (:objects
   k1 - stepno
 )
 (:init
              (in o0-o1 s0-o1)
              (rat r0-r1 s1-g1)
              (free r0-r1)
              (solo r0-r1)
              (step k1)
              (lev s0-o1 l1-1)
              (lev s1-g1 l0-0)
              (= (total-cost) 0)
 )
 (:goal (and 
           (in o0-o1 s1-g1)
        )
 )
 (:metric minimize (total-cost))
)
