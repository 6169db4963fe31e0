; MOCCT (multi-object collection via cooperative towing), lifted, classical.
; The same file for every instance; the instance is in the problem's :init.
(define (domain mocct)
  (:requirements :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types robot site item level stepno skimset - object)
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
    (lev ?s - site ?l - level)
    (carry ?l - level)
    (skimming ?r - robot)
    (gset ?m - skimset)
    (gat ?s - site)
    (gdest ?d - site)
    (idle)
    (step ?k - stepno)
    (succ ?k - stepno ?k2 - stepno)
    (road ?p - site ?a - site)
    (link ?a - site ?d - site)
    (zero ?l - level)
    (nonzero ?l - level)
    (plus ?a - level ?b - level ?c - level)
    (solofits ?r - robot ?l - level)
    (pairfits ?l - level)
    (maysolo ?r - robot)
    (pairunit ?r - robot ?q - robot)
    (maydock ?r - robot ?q - robot)
    (canskim ?r - robot ?q - robot ?m - skimset)
    (anchor ?m - skimset ?a - site)
    (nextmember ?m - skimset ?s - site ?t - site)
    (lastmember ?m - skimset ?s - site))
  (:functions
    (total-cost) - number
    (dist ?p - site ?a - site) - number
    (splitdist ?p - site ?a - site) - number
    (solocost ?a - site ?d - site) - number
    (paircost ?m - skimset ?d - site) - number
    (dockcost) - number)

  ; a solo robot drives to the anchor a (commits to a unit there)
  (:action approach
    :parameters (?r - robot ?p - site ?a - site)
    :precondition (and (solo ?r) (free ?r) (rat ?r ?p) (road ?p ?a) (not (leftalone ?r))
                       (not (acted ?r)) (not (srcused ?a)) (not (dstused ?a)))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (dist ?p ?a))))

  ; a robot whose partner left it in this step (it splits too: split overhead)
  (:action approach-left
    :parameters (?r - robot ?p - site ?a - site)
    :precondition (and (solo ?r) (free ?r) (rat ?r ?p) (road ?p ?a) (leftalone ?r)
                       (not (acted ?r)) (not (srcused ?a)) (not (dstused ?a)))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (splitdist ?p ?a))))

  ; r leaves its partner q for a solo unit; q waits until r's unit is done
  (:action leave
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (docked ?r ?q) (docked ?q ?r) (maysolo ?r) (free ?r) (free ?q)
                       (rat ?r ?p) (road ?p ?a) (not (acted ?r)) (not (srcused ?a)) (not (dstused ?a)))
    :effect (and (not (docked ?r ?q)) (not (docked ?q ?r)) (pending ?r ?q) (waiting ?q)
                 (not (free ?r)) (not (free ?q)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (splitdist ?p ?a))))

  ; one robot of a docked pair drives to the pair unit's anchor
  (:action approach-docked
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (docked ?r ?q) (free ?r) (rat ?r ?p) (road ?p ?a) (not (acted ?r)) (not (srcused ?a)) (not (dstused ?a)))
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (dist ?p ?a))))

  ; a solo robot tows the bundle at a to d
  (:action tow
    :parameters (?r - robot ?a - site ?d - site ?la - level ?ld - level ?ln - level ?lz - level)
    :precondition (and (not (= ?a ?d)) (solo ?r) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (lev ?a ?la) (nonzero ?la) (solofits ?r ?la) (zero ?lz)
                       (lev ?d ?ld) (plus ?la ?ld ?ln)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (not (lev ?a ?la)) (lev ?a ?lz) (not (lev ?d ?ld)) (lev ?d ?ln)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (increase (total-cost) (solocost ?a ?d))))

  ; the same for a robot that left its partner q in this step (q becomes solo)
  (:action tow-split
    :parameters (?r - robot ?q - robot ?a - site ?d - site ?la - level ?ld - level ?ln - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (pending ?r ?q) (waiting ?q) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (lev ?a ?la) (nonzero ?la) (solofits ?r ?la) (zero ?lz)
                       (lev ?d ?ld) (plus ?la ?ld ?ln)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (pending ?r ?q)) (not (waiting ?q)) (solo ?r) (solo ?q) (free ?q) (leftalone ?q)
                 (not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (not (lev ?a ?la)) (lev ?a ?lz) (not (lev ?d ?ld)) (lev ?d ?ln)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (increase (total-cost) (solocost ?a ?d))))

  ; a docked pair starts skimming the skim set m (anchor a) towards d
  (:action pair-begin
    :parameters (?r - robot ?q - robot ?m - skimset ?a - site ?d - site ?la - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (idle) (docked ?r ?q) (pairunit ?r ?q) (canskim ?r ?q ?m) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a) (not (acted ?r)) (not (acted ?q))
                       (link ?a ?d) (lev ?a ?la) (nonzero ?la) (pairfits ?la) (zero ?lz)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (idle)) (acted ?r) (acted ?q) (srcused ?a) (dstused ?d)
                 (not (lev ?a ?la)) (lev ?a ?lz) (carry ?la) (skimming ?r) (skimming ?q) (gset ?m) (gat ?a) (gdest ?d)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))))

  ; two solo robots dock and start skimming (not if a partner left them this step)
  (:action dock-begin
    :parameters (?r - robot ?q - robot ?m - skimset ?a - site ?d - site ?la - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (idle) (solo ?r) (solo ?q) (maydock ?r ?q) (canskim ?r ?q ?m) (anchor ?m ?a)
                       (not (leftalone ?r)) (not (leftalone ?q))
                       (committed ?r ?a) (committed ?q ?a) (not (acted ?r)) (not (acted ?q))
                       (link ?a ?d) (lev ?a ?la) (nonzero ?la) (pairfits ?la) (zero ?lz)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (idle)) (acted ?r) (acted ?q) (srcused ?a) (dstused ?d)
                 (not (solo ?r)) (not (solo ?q)) (docked ?r ?q) (docked ?q ?r)
                 (not (lev ?a ?la)) (lev ?a ?lz) (carry ?la) (skimming ?r) (skimming ?q) (gset ?m) (gat ?a) (gdest ?d)
                 (forall (?o - item) (when (in ?o ?a) (and (not (in ?o ?a)) (in ?o ?d))))
                 (increase (total-cost) (dockcost))))

  ; the skimming pair gathers the next member t of its skim set
  (:action gather
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?t - site ?d - site
                 ?lc - level ?lt - level ?ln - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?t ?d)) (not (= ?s ?t)) (skimming ?r) (skimming ?q) (gset ?m) (gat ?s) (gdest ?d) (canskim ?r ?q ?m)
                       (nextmember ?m ?s ?t) (carry ?lc)
                       (lev ?t ?lt) (nonzero ?lt) (plus ?lc ?lt ?ln) (pairfits ?ln) (zero ?lz)
                       (not (srcused ?t)) (not (dstused ?t)))
    :effect (and (not (gat ?s)) (gat ?t)
                 (not (carry ?lc)) (carry ?ln) (srcused ?t)
                 (not (lev ?t ?lt)) (lev ?t ?lz)
                 (forall (?o - item) (when (in ?o ?t) (and (not (in ?o ?t)) (in ?o ?d))))))

  ; the pair has gathered its last member: it arrives at d with the bundle
  (:action pair-finish
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?a - site ?d - site
                 ?lc - level ?ld - level ?ln - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (skimming ?r) (skimming ?q) (gset ?m) (gat ?s) (gdest ?d) (canskim ?r ?q ?m) (lastmember ?m ?s) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a)
                       (carry ?lc) (lev ?d ?ld) (plus ?lc ?ld ?ln))
    :effect (and (idle) (not (skimming ?r)) (not (skimming ?q)) (not (gset ?m)) (not (gat ?s)) (not (gdest ?d)) (not (carry ?lc))
                 (not (lev ?d ?ld)) (lev ?d ?ln)
                 (not (committed ?r ?a)) (not (committed ?q ?a)) (rat ?r ?d) (rat ?q ?d)
                 (free ?r) (free ?q)
                 (increase (total-cost) (paircost ?m ?d))))

  ; close step k, open step k2 (at most the horizon's steps)
  (:action next
    :parameters (?k - stepno ?k2 - stepno)
    :precondition (and (not (= ?k ?k2)) (idle) (step ?k) (succ ?k ?k2))
    :effect (and (not (step ?k)) (step ?k2)
                 (forall (?r - robot) (and (not (acted ?r)) (not (leftalone ?r))))
                 (forall (?s - site) (and (not (srcused ?s)) (not (dstused ?s))))))
)
