(define (domain mocct-one-solo-domain)
 (:requirements :strips :typing :negative-preconditions :conditional-effects :action-costs)
 (:types item site robot stepno level)
 (:constants
   o0-o1 - item
   l0-0 l1-1 l2-heavy - level
   r0-r1 - robot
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
 (:action approach-0-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s0-o1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (increase (total-cost) 50000000)))
 (:action approach-0-1-0
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s0-o1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (increase (total-cost) 50000000)))
 (:action approach-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (free r0-r1) (rat r0-r1 s1-g1) (not (leftalone r0-r1)))
  :effect (and (not (free r0-r1)) (committed r0-r1 s1-g1) (increase (total-cost) 0)))
 (:action solo-0-0-1-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s0-o1) (not (acted r0-r1)) (not (srcused s0-o1)) (not (dstused s0-o1)) (not (srcused s1-g1)) (lev s0-o1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s0-o1)) (free r0-r1) (not (rat r0-r1 s0-o1)) (rat r0-r1 s1-g1) (srcused s0-o1) (dstused s1-g1) (when (in o0-o1 s0-o1) (not (in o0-o1 s0-o1))) (when (in o0-o1 s0-o1) (in o0-o1 s1-g1)) (not (lev s0-o1 l1-1)) (lev s0-o1 l0-0) (when (lev s1-g1 l0-0) (not (lev s1-g1 l0-0))) (when (lev s1-g1 l0-0) (lev s1-g1 l1-1)) (when (lev s1-g1 l1-1) (not (lev s1-g1 l1-1))) (when (lev s1-g1 l1-1) (lev s1-g1 l2-heavy)) (increase (total-cost) 50000000)))
 (:action solo-0-1-0-1
  :parameters ()
  :precondition (and (solo r0-r1) (committed r0-r1 s1-g1) (not (acted r0-r1)) (not (srcused s1-g1)) (not (dstused s1-g1)) (not (srcused s0-o1)) (lev s1-g1 l1-1))
  :effect (and (acted r0-r1) (not (committed r0-r1 s1-g1)) (free r0-r1) (not (rat r0-r1 s1-g1)) (rat r0-r1 s0-o1) (srcused s1-g1) (dstused s0-o1) (when (in o0-o1 s1-g1) (not (in o0-o1 s1-g1))) (when (in o0-o1 s1-g1) (in o0-o1 s0-o1)) (not (lev s1-g1 l1-1)) (lev s1-g1 l0-0) (when (lev s0-o1 l0-0) (not (lev s0-o1 l0-0))) (when (lev s0-o1 l0-0) (lev s0-o1 l1-1)) (when (lev s0-o1 l1-1) (not (lev s0-o1 l1-1))) (when (lev s0-o1 l1-1) (lev s0-o1 l2-heavy)) (increase (total-cost) 50000000)))
)
