(define (domain mocct-two-solos-max-domain)
 (:requirements :strips :typing :negative-preconditions :conditional-effects :action-costs)
 (:types item site robot stepno level)
 (:constants
   o0-o1 o1-o2 - item
   l0-0 l1-1 l2-2 l3-heavy - level
   r0-r1 r1-r2 - robot
   s0-o1 s1-o2 s2-g1 - site
   k1 k2 - stepno
 )
 (:predicates 
             (in ?o - item ?s - site)
             (rat ?r - robot ?s - site)
             (docked ?r - robot ?q - robot)
             (solo ?r - robot)
             (free ?r - robot)
             (committed ?r - robot ?s - site)
             (pending ?r - robot ?q - robot)
             (step ?k - stepno)
             (acted ?r - robot)
             (leftalone ?r - robot)
             (srcused ?s - site)
             (dstused ?s - site)
             (lev ?s - site ?l - level)
 )
 (:functions 
             (total-cost)
 )
 (:action approach-0-0-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (increase (total-cost) 0)))
 (:action approachleft-0-0-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (increase (total-cost) 0)))
 (:action approach-0-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (increase (total-cost) 3605551)))
 (:action approachleft-0-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (increase (total-cost) 3605551)))
 (:action approach-0-0-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (increase (total-cost) 5000000)))
 (:action approachleft-0-0-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (increase (total-cost) 5000000)))
 (:action approach-0-1-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (increase (total-cost) 3605551)))
 (:action approachleft-0-1-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (increase (total-cost) 3605551)))
 (:action approach-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (increase (total-cost) 0)))
 (:action approachleft-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (increase (total-cost) 0)))
 (:action approach-0-1-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (increase (total-cost) 6000000)))
 (:action approachleft-0-1-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-o2) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (increase (total-cost) 6000000)))
 (:action approach-0-2-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 5000000)))
 (:action approachleft-0-2-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 5000000)))
 (:action approach-0-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (increase (total-cost) 6000000)))
 (:action approachleft-0-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (increase (total-cost) 6000000)))
 (:action approach-0-2-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (increase (total-cost) 0)))
 (:action approachleft-0-2-2
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s2-g1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (increase (total-cost) 0)))
 (:action leave-0-1-0-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s0-o1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s0-o1) (increase (total-cost) 0)))
 (:action leave-0-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s0-o1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s1-o2) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (increase (total-cost) 3605551)))
 (:action leave-0-1-0-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s0-o1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s2-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (increase (total-cost) 5000000)))
 (:action leave-0-1-1-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s1-o2))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (increase (total-cost) 3605551)))
 (:action leave-0-1-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s1-o2))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s1-o2) (increase (total-cost) 0)))
 (:action leave-0-1-1-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s1-o2))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s2-g1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (increase (total-cost) 6000000)))
 (:action leave-0-1-2-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s2-g1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s0-o1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 5000000)))
 (:action leave-0-1-2-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s2-g1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s1-o2) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (increase (total-cost) 6000000)))
 (:action leave-0-1-2-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s2-g1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s2-g1) (increase (total-cost) 0)))
 (:action solo-0-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s0-o1) (not (acted r0-r1)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solosplit-0-1-0-1-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s0-o1) (not (acted r0-r1)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solo-0-0-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s0-o1) (not (acted r0-r1)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solosplit-0-1-0-2-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s0-o1) (not (acted r0-r1)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solo-0-1-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s1-o2) (not (acted r0-r1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solosplit-0-1-1-0-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s1-o2) (not (acted r0-r1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solo-0-1-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s1-o2) (not (acted r0-r1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solosplit-0-1-1-2-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s1-o2) (not (acted r0-r1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solo-0-2-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s2-g1) (not (acted r0-r1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solosplit-0-1-2-0-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s2-g1) (not (acted r0-r1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solo-0-2-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s2-g1) (not (acted r0-r1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solosplit-0-1-2-1-1
  :parameters ()
  :precondition (and (pending r0-r1 r1-r2) (committed r0-r1 s2-g1) (not (acted r0-r1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (not (pending r0-r1 r1-r2)) (solo r0-r1) (solo r1-r2) (free r1-r2) (leftalone r1-r2) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 6000000)))
 (:action approach-1-0-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action approachleft-1-0-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action approach-1-0-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (increase (total-cost) 3605551)))
 (:action approachleft-1-0-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (increase (total-cost) 3605551)))
 (:action approach-1-0-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (increase (total-cost) 5000000)))
 (:action approachleft-1-0-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (increase (total-cost) 5000000)))
 (:action approach-1-1-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (increase (total-cost) 3605551)))
 (:action approachleft-1-1-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (increase (total-cost) 3605551)))
 (:action approach-1-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (increase (total-cost) 0)))
 (:action approachleft-1-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (increase (total-cost) 0)))
 (:action approach-1-1-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (increase (total-cost) 6000000)))
 (:action approachleft-1-1-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-o2) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (increase (total-cost) 6000000)))
 (:action approach-1-2-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 5000000)))
 (:action approachleft-1-2-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 5000000)))
 (:action approach-1-2-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (increase (total-cost) 6000000)))
 (:action approachleft-1-2-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (increase (total-cost) 6000000)))
 (:action approach-1-2-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (increase (total-cost) 0)))
 (:action approachleft-1-2-2
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s2-g1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s2-g1) (increase (total-cost) 0)))
 (:action leave-1-0-0-0
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s0-o1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action leave-1-0-0-1
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s0-o1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s1-o2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (increase (total-cost) 3605551)))
 (:action leave-1-0-0-2
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s0-o1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s2-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (increase (total-cost) 5000000)))
 (:action leave-1-0-1-0
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s1-o2))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (increase (total-cost) 3605551)))
 (:action leave-1-0-1-1
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s1-o2))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s1-o2) (increase (total-cost) 0)))
 (:action leave-1-0-1-2
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s1-o2))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s2-g1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (increase (total-cost) 6000000)))
 (:action leave-1-0-2-0
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s2-g1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s0-o1) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 5000000)))
 (:action leave-1-0-2-1
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s2-g1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s1-o2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (increase (total-cost) 6000000)))
 (:action leave-1-0-2-2
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s2-g1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s2-g1) (increase (total-cost) 0)))
 (:action solo-1-0-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s0-o1) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solosplit-1-0-0-1-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s0-o1) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solo-1-0-2-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s0-o1) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solosplit-1-0-0-2-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s0-o1) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solo-1-1-0-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s1-o2) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solosplit-1-0-1-0-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s1-o2) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 3605551)))
 (:action solo-1-1-2-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s1-o2) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solosplit-1-0-1-2-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s1-o2) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solo-1-2-0-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s2-g1) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solosplit-1-0-2-0-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s2-g1) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 5000000)))
 (:action solo-1-2-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (committed r1-r2 s2-g1) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 6000000)))
 (:action solosplit-1-0-2-1-1
  :parameters ()
  :precondition (and (pending r1-r2 r0-r1) (committed r1-r2 s2-g1) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (not (pending r1-r2 r0-r1)) (solo r1-r2) (solo r0-r1) (free r0-r1) (leftalone r0-r1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 6000000)))
 (:action approachpair-0-1-0-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s0-o1) (free r1-r2) (rat r1-r2 s0-o1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (free r1-r2)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action approachpair-0-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s0-o1) (free r1-r2) (rat r1-r2 s0-o1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (increase (total-cost) 7211103)))
 (:action approachpair-0-1-0-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s0-o1) (free r1-r2) (rat r1-r2 s0-o1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (increase (total-cost) 10000000)))
 (:action approachpair-0-1-1-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s1-o2) (free r1-r2) (rat r1-r2 s1-o2))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (increase (total-cost) 7211103)))
 (:action approachpair-0-1-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s1-o2) (free r1-r2) (rat r1-r2 s1-o2))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (free r1-r2)) (committed r1-r2 s1-o2) (increase (total-cost) 0)))
 (:action approachpair-0-1-1-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s1-o2) (free r1-r2) (rat r1-r2 s1-o2))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (not (free r1-r2)) (committed r1-r2 s2-g1) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (increase (total-cost) 12000000)))
 (:action approachpair-0-1-2-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s2-g1) (free r1-r2) (rat r1-r2 s2-g1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 10000000)))
 (:action approachpair-0-1-2-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s2-g1) (free r1-r2) (rat r1-r2 s2-g1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-o2) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (not (free r1-r2)) (committed r1-r2 s1-o2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (increase (total-cost) 12000000)))
 (:action approachpair-0-1-2-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s2-g1) (free r1-r2) (rat r1-r2 s2-g1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s2-g1) (not (free r1-r2)) (committed r1-r2 s2-g1) (increase (total-cost) 0)))
 (:action pair-0-1-0-0-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 7211103)))
 (:action dock-0-1-0-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 7211103)))
 (:action pair-0-1-0-0-2-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action dock-0-1-0-0-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action pair-0-1-0-0-1-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 7211103)))
 (:action dock-0-1-0-0-1-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (lev s0-o1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 7211103)))
 (:action pair-0-1-0-0-2-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action dock-0-1-0-0-2-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (lev s0-o1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action pair-0-1-0-0_1-2-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action dock-0-1-0-0_1-2-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action pair-0-1-0-0_1-2-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action dock-0-1-0-0_1-2-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action pair-0-1-0-0_1-2-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l2-2) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action dock-0-1-0-0_1-2-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l2-2) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 24422205)))
 (:action pair-0-1-0-0_2-1-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action dock-0-1-0-0_2-1-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action pair-0-1-0-0_2-1-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action dock-0-1-0-0_2-1-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action pair-0-1-0-0_2-1-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l2-2) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action dock-0-1-0-0_2-1-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l2-2) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 27211103)))
 (:action pair-0-1-1-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 7211103)))
 (:action dock-0-1-1-1-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 7211103)))
 (:action pair-0-1-1-1-2-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 12000000)))
 (:action dock-0-1-1-1-2-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l1-1)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l2-2)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 12000000)))
 (:action pair-0-1-1-1-0-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 7211103)))
 (:action dock-0-1-1-1-0-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s0-o1)) (lev s1-o2 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 7211103)))
 (:action pair-0-1-1-1-2-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 12000000)))
 (:action dock-0-1-1-1-2-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s1-o2 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 12000000)))
 (:action pair-0-1-1-0_1-2-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action dock-0-1-1-0_1-2-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l2-2)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action pair-0-1-1-0_1-2-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action dock-0-1-1-0_1-2-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l1-1) (lev s1-o2 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action pair-0-1-1-0_1-2-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l2-2) (lev s1-o2 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action dock-0-1-1-0_1-2-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (lev s0-o1 l2-2) (lev s1-o2 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s2-g1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s2-g1) (srcused s0-o1) (srcused s1-o2) (dstused s2-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s2-g1)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s2-g1)) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s2-g1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s2-g1)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (when (lev s2-g1 l0-0) (not (lev s2-g1 l0-0))) (when (lev s2-g1 l0-0) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l1-1) (not (lev s2-g1 l1-1))) (when (lev s2-g1 l1-1) (lev s2-g1 l3-heavy)) (when (lev s2-g1 l2-2) (not (lev s2-g1 l2-2))) (when (lev s2-g1 l2-2) (lev s2-g1 l3-heavy)) (increase (total-cost) 26422205)))
 (:action pair-0-1-1-1_2-0-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action dock-0-1-1-1_2-0-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action pair-0-1-1-1_2-0-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action dock-0-1-1-1_2-0-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action pair-0-1-1-1_2-0-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l2-2) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action dock-0-1-1-1_2-0-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-o2) (committed r1-r2 s1-o2) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l2-2) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-o2)) (free r0-r1) (not (rat r0-r1 s1-o2)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-o2)) (free r1-r2) (not (rat r1-r2 s1-o2)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 31211103)))
 (:action pair-0-1-2-2-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action dock-0-1-2-2-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-2)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action pair-0-1-2-2-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 12000000)))
 (:action dock-0-1-2-2-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l1-1)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l2-2)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 12000000)))
 (:action pair-0-1-2-2-0-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action dock-0-1-2-2-0-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 10000000)))
 (:action pair-0-1-2-2-1-2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 12000000)))
 (:action dock-0-1-2-2-1-2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 12000000)))
 (:action pair-0-1-2-0_2-1-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action dock-0-1-2-0_2-1-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l2-2)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action pair-0-1-2-0_2-1-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action dock-0-1-2-0_2-1-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l1-1) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action pair-0-1-2-0_2-1-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l2-2) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action dock-0-1-2-0_2-1-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s1-o2)) (lev s0-o1 l2-2) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s1-o2) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s1-o2) (srcused s0-o1) (srcused s2-g1) (dstused s1-o2) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-o2)) (when (in o1-o2 s0-o1) (not (in o1-o2 s0-o1))) (when (in o1-o2 s0-o1) (in o1-o2 s1-o2)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s1-o2)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s1-o2)) (not (lev s0-o1 l2-2)) (lev s0-o1 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s1-o2 l0-0) (not (lev s1-o2 l0-0))) (when (lev s1-o2 l0-0) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l1-1) (not (lev s1-o2 l1-1))) (when (lev s1-o2 l1-1) (lev s1-o2 l3-heavy)) (when (lev s1-o2 l2-2) (not (lev s1-o2 l2-2))) (when (lev s1-o2 l2-2) (lev s1-o2 l3-heavy)) (increase (total-cost) 32000000)))
 (:action pair-0-1-2-1_2-0-1_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action dock-0-1-2-1_2-0-1_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l2-2)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action pair-0-1-2-1_2-0-1_2
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l2-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action dock-0-1-2-1_2-0-1_2
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l1-1) (lev s2-g1 l2-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l1-1)) (lev s1-o2 l0-0) (not (lev s2-g1 l2-2)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action pair-0-1-2-1_2-0-2_1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l2-2) (lev s2-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action dock-0-1-2-1_2-0-2_1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s2-g1) (committed r1-r2 s2-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (not (srcused s0-o1)) (lev s1-o2 l2-2) (lev s2-g1 l1-1))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s2-g1)) (free r0-r1) (not (rat r0-r1 s2-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s2-g1)) (free r1-r2) (not (rat r1-r2 s2-g1)) (rat r1-r2 s0-o1) (srcused s1-o2) (srcused s2-g1) (dstused s0-o1) (when (in o0-o1 s1-o2) (not (in o0-o1 s1-o2))) (when (in o0-o1 s1-o2) (in o0-o1 s0-o1)) (when (in o1-o2 s1-o2) (not (in o1-o2 s1-o2))) (when (in o1-o2 s1-o2) (in o1-o2 s0-o1)) (when (in o0-o1 s2-g1) (not (in o0-o1 s2-g1))) (when (in o0-o1 s2-g1) (in o0-o1 s0-o1)) (when (in o1-o2 s2-g1) (not (in o1-o2 s2-g1))) (when (in o1-o2 s2-g1) (in o1-o2 s0-o1)) (not (lev s1-o2 l2-2)) (lev s1-o2 l0-0) (not (lev s2-g1 l1-1)) (lev s2-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l3-heavy)) (when (lev s0-o1 l2-2) (not (lev s0-o1 l2-2))) (when (lev s0-o1 l2-2) (lev s0-o1 l3-heavy)) (increase (total-cost) 34000000)))
 (:action next-1
  :parameters ()
  :precondition (and (step k1))
  :effect (and (not (step k1)) (step k2) (not (acted r0-r1)) (not (leftalone r0-r1)) (not (acted r1-r2)) (not (leftalone r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-o2)) (not (dstused s1-o2)) (not (srcused s2-g1)) (not (dstused s2-g1)) (increase (total-cost) 0)))
)
