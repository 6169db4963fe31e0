(define (domain mocct-heavy-pair-domain)
 (:requirements :strips :typing :negative-preconditions :conditional-effects :action-costs)
 (:types item site robot stepno level)
 (:constants
   o0-o1 - item
   l0-0 l1-2 l2-heavy - level
   r0-r1 r1-r2 - robot
   s0-o1 s1-g1 - site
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
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (increase (total-cost) 100000000)))
 (:action approachleft-0-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (increase (total-cost) 100000000)))
 (:action approach-0-1-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 100000000)))
 (:action approachleft-0-1-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 100000000)))
 (:action approach-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (increase (total-cost) 0)))
 (:action approachleft-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (leftalone r0-r1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (increase (total-cost) 0)))
 (:action leave-0-1-0-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s0-o1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s0-o1) (increase (total-cost) 0)))
 (:action leave-0-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s0-o1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s1-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (increase (total-cost) 100000000)))
 (:action leave-0-1-1-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s1-g1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 100000000)))
 (:action leave-0-1-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (free r1-r2) (rat r0-r1 s1-g1))
  :effect (and (not (docked r0-r1 r1-r2)) (not (docked r1-r2 r0-r1)) (pending r0-r1 r1-r2) (not (free r0-r1)) (not (free r1-r2)) (committed r0-r1 s1-g1) (increase (total-cost) 0)))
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
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (increase (total-cost) 100000000)))
 (:action approachleft-1-0-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s0-o1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (increase (total-cost) 100000000)))
 (:action approach-1-1-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-g1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 100000000)))
 (:action approachleft-1-1-0
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-g1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 100000000)))
 (:action approach-1-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-g1) (not (leftalone r1-r2)))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-g1) (increase (total-cost) 0)))
 (:action approachleft-1-1-1
  :parameters ()
  :precondition (and (solo r1-r2) (free r1-r2) (rat r1-r2 s1-g1) (leftalone r1-r2))
  :effect (and (not (free r1-r2)) (committed r1-r2 s1-g1) (increase (total-cost) 0)))
 (:action leave-1-0-0-0
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s0-o1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action leave-1-0-0-1
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s0-o1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s1-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (increase (total-cost) 100000000)))
 (:action leave-1-0-1-0
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s1-g1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 100000000)))
 (:action leave-1-0-1-1
  :parameters ()
  :precondition (and (docked r1-r2 r0-r1) (free r1-r2) (free r0-r1) (rat r1-r2 s1-g1))
  :effect (and (not (docked r1-r2 r0-r1)) (not (docked r0-r1 r1-r2)) (pending r1-r2 r0-r1) (not (free r1-r2)) (not (free r0-r1)) (committed r1-r2 s1-g1) (increase (total-cost) 0)))
 (:action approachpair-0-1-0-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s0-o1) (free r1-r2) (rat r1-r2 s0-o1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (free r1-r2)) (committed r1-r2 s0-o1) (increase (total-cost) 0)))
 (:action approachpair-0-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s0-o1) (free r1-r2) (rat r1-r2 s0-o1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (not (free r1-r2)) (committed r1-r2 s1-g1) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (increase (total-cost) 200000000)))
 (:action approachpair-0-1-1-0
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s1-g1) (free r1-r2) (rat r1-r2 s1-g1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (not (free r1-r2)) (committed r1-r2 s0-o1) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (increase (total-cost) 200000000)))
 (:action approachpair-0-1-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (free r0-r1) (rat r0-r1 s1-g1) (free r1-r2) (rat r1-r2 s1-g1))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (not (free r1-r2)) (committed r1-r2 s1-g1) (increase (total-cost) 0)))
 (:action pair-0-1-0-0-1-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-g1)) (lev s0-o1 l1-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (srcused s0-o1) (dstused s1-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-g1)) (not (lev s0-o1 l1-2)) (lev s0-o1 l0-0) (when (lev s1-g1 l0-0) (not (lev s1-g1 l0-0))) (when (lev s1-g1 l0-0) (lev s1-g1 l1-2)) (when (lev s1-g1 l1-2) (not (lev s1-g1 l1-2))) (when (lev s1-g1 l1-2) (lev s1-g1 l2-heavy)) (increase (total-cost) 200000000)))
 (:action dock-0-1-0-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s0-o1) (committed r1-r2 s0-o1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-g1)) (lev s0-o1 l1-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (acted r1-r2) (not (committed r1-r2 s0-o1)) (free r1-r2) (not (rat r1-r2 s0-o1)) (rat r1-r2 s1-g1) (srcused s0-o1) (dstused s1-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-g1)) (not (lev s0-o1 l1-2)) (lev s0-o1 l0-0) (when (lev s1-g1 l0-0) (not (lev s1-g1 l0-0))) (when (lev s1-g1 l0-0) (lev s1-g1 l1-2)) (when (lev s1-g1 l1-2) (not (lev s1-g1 l1-2))) (when (lev s1-g1 l1-2) (lev s1-g1 l2-heavy)) (increase (total-cost) 200000000)))
 (:action pair-0-1-1-1-0-1
  :parameters ()
  :precondition (and (docked r0-r1 r1-r2) (committed r0-r1 s1-g1) (committed r1-r2 s1-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-g1)) (not (dstused s1-g1)) (not (srcused s0-o1)) (lev s1-g1 l1-2))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-g1)) (free r0-r1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-g1)) (free r1-r2) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (srcused s1-g1) (dstused s0-o1) (when (in o0-o1 s1-g1) (not (in o0-o1 s1-g1))) (when (in o0-o1 s1-g1) (in o0-o1 s0-o1)) (not (lev s1-g1 l1-2)) (lev s1-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-2)) (when (lev s0-o1 l1-2) (not (lev s0-o1 l1-2))) (when (lev s0-o1 l1-2) (lev s0-o1 l2-heavy)) (increase (total-cost) 200000000)))
 (:action dock-0-1-1-1-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (not (leftalone r0-r1)) (solo r1-r2) (not (leftalone r1-r2)) (committed r0-r1 s1-g1) (committed r1-r2 s1-g1) (not (acted r0-r1)) (not (acted r1-r2)) (not (srcused s1-g1)) (not (dstused s1-g1)) (not (srcused s0-o1)) (lev s1-g1 l1-2))
  :effect (and (not (solo r0-r1)) (not (solo r1-r2)) (docked r0-r1 r1-r2) (docked r1-r2 r0-r1) (acted r0-r1) (not (committed r0-r1 s1-g1)) (free r0-r1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (acted r1-r2) (not (committed r1-r2 s1-g1)) (free r1-r2) (not (rat r1-r2 s1-g1)) (rat r1-r2 s0-o1) (srcused s1-g1) (dstused s0-o1) (when (in o0-o1 s1-g1) (not (in o0-o1 s1-g1))) (when (in o0-o1 s1-g1) (in o0-o1 s0-o1)) (not (lev s1-g1 l1-2)) (lev s1-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-2)) (when (lev s0-o1 l1-2) (not (lev s0-o1 l1-2))) (when (lev s0-o1 l1-2) (lev s0-o1 l2-heavy)) (increase (total-cost) 200000000)))
)
