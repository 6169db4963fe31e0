; MOCCT (multi-object collection via cooperative towing), lifted, numeric.
; The same file for every instance; the instance is in the problem's :init.
; total-cost = wsum * (sum of all path lengths) + wmax * (sum of the steps' largest path length).
(define (domain mocct-numeric)
  (:requirements :typing :negative-preconditions :equality :conditional-effects :numeric-fluents :action-costs)
  (:types robot site item stepno skimset - object)
  (:predicates
    (in ?o - item ?s - site)
    (rat ?r - robot ?s - site)
    (docked ?r - robot ?q - robot)
    (solo ?r - robot)
    (free ?r - robot)
    (committed ?r - robot ?a - site)
    (pending ?r - robot ?q - robot)
    (waiting ?q - robot)
    (acted ?r - robot)
    (leftalone ?r - robot)
    (srcused ?s - site)
    (dstused ?s - site)
    (gathering ?r - robot ?q - robot ?m - skimset ?s - site ?d - site)
    (idle)
    (running)
    (step ?k - stepno)
    (succ ?k - stepno ?k2 - stepno)
    (road ?p - site ?a - site)
    (link ?a - site ?d - site)
    (maysolo ?r - robot)
    (pairunit ?r - robot ?q - robot)
    (maydock ?r - robot ?q - robot)
    (canskim ?r - robot ?q - robot ?m - skimset)
    (anchor ?m - skimset ?a - site)
    (nextmember ?m - skimset ?s - site ?t - site)
    (lastmember ?m - skimset ?s - site))
  (:functions
    (total-cost) - number
    (mass ?s - site) - number
    (num ?s - site) - number
    (carried ?r - robot) - number
    (solocap ?r - robot) - number
    (paircap) - number
    (plen ?r - robot) - number
    (stepmax) - number
    (wsum) - number
    (wmax) - number
    (dist ?p - site ?a - site) - number
    (splitdist ?p - site ?a - site) - number
    (solocost ?a - site ?d - site) - number
    (unitcost ?m - skimset ?d - site) - number
    (dock) - number)

  (:action approach
    :parameters (?r - robot ?p - site ?a - site)
    :precondition (and (running) (solo ?r) (free ?r) (rat ?r ?p) (road ?p ?a) (not (leftalone ?r)))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a) (assign (plen ?r) (dist ?p ?a))
                 (increase (total-cost) (* (wsum) (dist ?p ?a)))))

  (:action approach-left
    :parameters (?r - robot ?p - site ?a - site)
    :precondition (and (running) (solo ?r) (free ?r) (rat ?r ?p) (road ?p ?a) (leftalone ?r))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a) (assign (plen ?r) (splitdist ?p ?a))
                 (increase (total-cost) (* (wsum) (splitdist ?p ?a)))))

  (:action leave
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (running) (docked ?r ?q) (docked ?q ?r) (maysolo ?r) (free ?r) (free ?q) (rat ?r ?p) (road ?p ?a))
    :effect (and (not (docked ?r ?q)) (not (docked ?q ?r)) (pending ?r ?q) (waiting ?q)
                 (not (free ?r)) (not (free ?q)) (not (rat ?r ?p)) (committed ?r ?a)
                 (assign (plen ?r) (splitdist ?p ?a))
                 (increase (total-cost) (* (wsum) (splitdist ?p ?a)))))

  (:action approach-docked
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (running) (docked ?r ?q) (free ?r) (rat ?r ?p) (road ?p ?a))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a) (assign (plen ?r) (dist ?p ?a))
                 (increase (total-cost) (* (wsum) (dist ?p ?a)))))

  (:action tow
    :parameters (?r - robot ?a - site ?d - site)
    :precondition (and (not (= ?a ?d)) (running) (solo ?r) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (> (num ?a) 0) (<= (mass ?a) (solocap ?r))
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (increase (mass ?d) (mass ?a)) (increase (num ?d) (num ?a))
                 (assign (mass ?a) 0) (assign (num ?a) 0)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (when (> (+ (plen ?r) (solocost ?a ?d)) (stepmax)) (assign (stepmax) (+ (plen ?r) (solocost ?a ?d))))
                 (increase (total-cost) (* (wsum) (solocost ?a ?d)))))

  (:action tow-split
    :parameters (?r - robot ?q - robot ?a - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (running) (pending ?r ?q) (waiting ?q) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (> (num ?a) 0) (<= (mass ?a) (solocap ?r))
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (pending ?r ?q)) (not (waiting ?q)) (solo ?r) (solo ?q) (free ?q) (leftalone ?q)
                 (not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (increase (mass ?d) (mass ?a)) (increase (num ?d) (num ?a))
                 (assign (mass ?a) 0) (assign (num ?a) 0)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (when (> (+ (plen ?r) (solocost ?a ?d)) (stepmax)) (assign (stepmax) (+ (plen ?r) (solocost ?a ?d))))
                 (increase (total-cost) (* (wsum) (solocost ?a ?d)))))

  (:action pair-begin
    :parameters (?r - robot ?q - robot ?m - skimset ?a - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (running) (idle) (docked ?r ?q) (pairunit ?r ?q) (canskim ?r ?q ?m) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a) (not (acted ?r)) (not (acted ?q))
                       (link ?a ?d) (> (num ?a) 0) (<= (mass ?a) (paircap))
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (idle)) (acted ?r) (acted ?q) (srcused ?a) (dstused ?d)
                 (assign (carried ?r) (mass ?a))
                 (increase (mass ?d) (mass ?a)) (increase (num ?d) (num ?a))
                 (assign (mass ?a) 0) (assign (num ?a) 0)
                 (gathering ?r ?q ?m ?a ?d)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))))

  (:action dock-begin
    :parameters (?r - robot ?q - robot ?m - skimset ?a - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (running) (idle) (solo ?r) (solo ?q) (maydock ?r ?q) (canskim ?r ?q ?m) (anchor ?m ?a)
                       (not (leftalone ?r)) (not (leftalone ?q))
                       (committed ?r ?a) (committed ?q ?a) (not (acted ?r)) (not (acted ?q))
                       (link ?a ?d) (> (num ?a) 0) (<= (mass ?a) (paircap))
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (idle)) (acted ?r) (acted ?q) (srcused ?a) (dstused ?d)
                 (not (solo ?r)) (not (solo ?q)) (docked ?r ?q) (docked ?q ?r)
                 (assign (carried ?r) (mass ?a))
                 (increase (mass ?d) (mass ?a)) (increase (num ?d) (num ?a))
                 (assign (mass ?a) 0) (assign (num ?a) 0)
                 (gathering ?r ?q ?m ?a ?d)
                 (increase (plen ?r) (dock)) (increase (plen ?q) (dock))
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (increase (total-cost) (* (wsum) (* 2 (dock))))))

  (:action gather
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?t - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?t ?d)) (not (= ?s ?t)) (gathering ?r ?q ?m ?s ?d) (nextmember ?m ?s ?t)
                       (> (num ?t) 0) (<= (+ (carried ?r) (mass ?t)) (paircap))
                       (not (srcused ?t)) (not (dstused ?t)))
    :effect (and (not (gathering ?r ?q ?m ?s ?d)) (gathering ?r ?q ?m ?t ?d) (srcused ?t)
                 (increase (carried ?r) (mass ?t))
                 (increase (mass ?d) (mass ?t)) (increase (num ?d) (num ?t))
                 (assign (mass ?t) 0) (assign (num ?t) 0)
                 (forall (?o - item) (when (in ?o ?t) (and (not (in ?o ?t)) (in ?o ?d))))))

  (:action pair-finish
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?a - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (gathering ?r ?q ?m ?s ?d) (lastmember ?m ?s) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a))
    :effect (and (idle) (not (gathering ?r ?q ?m ?s ?d))
                 (not (committed ?r ?a)) (not (committed ?q ?a)) (rat ?r ?d) (rat ?q ?d)
                 (free ?r) (free ?q)
                 (when (and (>= (plen ?r) (plen ?q)) (> (+ (plen ?r) (unitcost ?m ?d)) (stepmax)))
                       (assign (stepmax) (+ (plen ?r) (unitcost ?m ?d))))
                 (when (and (< (plen ?r) (plen ?q)) (> (+ (plen ?q) (unitcost ?m ?d)) (stepmax)))
                       (assign (stepmax) (+ (plen ?q) (unitcost ?m ?d))))
                 (increase (total-cost) (* (wsum) (* 2 (unitcost ?m ?d))))))

  ; resets as conditional effects: ENHSP ignores unconditional forall effects
  (:action next
    :parameters (?k - stepno ?k2 - stepno)
    :precondition (and (not (= ?k ?k2)) (running) (idle) (step ?k) (succ ?k ?k2))
    :effect (and (not (step ?k)) (step ?k2)
                 (forall (?r - robot) (when (acted ?r) (not (acted ?r))))
                 (forall (?r - robot) (when (leftalone ?r) (not (leftalone ?r))))
                 (forall (?s - site) (when (srcused ?s) (not (srcused ?s))))
                 (forall (?s - site) (when (dstused ?s) (not (dstused ?s))))
                 (increase (total-cost) (* (wmax) (stepmax))) (assign (stepmax) 0)))

  ; the plan's last action: adds the last step's maximum
  (:action finish
    :parameters ()
    :precondition (and (running) (idle))
    :effect (and (not (running))
                 (increase (total-cost) (* (wmax) (stepmax))) (assign (stepmax) 0)))
)
