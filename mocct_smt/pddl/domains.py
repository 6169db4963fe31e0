"""The lifted MOCCT domains: one ``domain.pddl`` (classical) and one
``domain-numeric.pddl`` (numeric), the same for every instance.

Both keep the step structure of the ground export (:mod:`.problem`): the
units of a step are committed one after the other — a robot *drives* to the
unit's anchor (``approach``, ``approach-left``, ``approach-docked``,
``leave``), which only commits it; then the unit's *transfer* happens
(``solo``/``solosplit``, or ``pair-begin``/``dock-begin``, one ``gather`` per
further member of the skim set, ``pair-finish``) — and ``next`` closes the
step. A robot has no position while it is committed (``rat`` is deleted by the
drive and set at the destination by the transfer), so nothing can move it in
between; in the step model the unit happens with the robot where it was.

Inequalities (``:equality``) between parameters of one type, and every
deleted atom also in the precondition, let the planners' invariant synthesis
find the mutex groups (a robot is at one site
or committed to one anchor, a site has one level, an object is at one site).

Instance data is static: ``road p a`` (a robot at ``p`` may drive to the
bundle site ``a``), ``link a d`` (a bundle may move from ``a`` to ``d``), skim
sets as objects (``anchor``, ``nextmember`` chain, ``lastmember``; ``canskim``
says which pair may skim which), and the costs as static functions (``dist``,
``splitdist`` = dist + split, ``solocost`` = dist + hook, ``paircost`` =
2 (g(S) + dist(a, d)), ``dockcost`` = 2 dock) — each action has one cost
term, as Fast Downward needs.

Classical variant: a site's bundle has a mass *level* (``lev``); levels are
the integer subset sums of the object masses up to the largest capacity, plus
one level "heavy" above; ``plus a b c`` is the addition table (saturating at
heavy), ``solofits``/``pairfits`` the capacities. A pair carries the level it
has gathered so far (``carry``). At most one pair gathers at a time
(``idle``), and no step ends, and no plan ends, while one gathers.

Numeric variant: ``mass``/``num`` of a site are numeric fluents (masses in
integer units of the instance's mass grid), ``carried`` the pair's load, the
capacities ``solocap``/``paircap``. It also tracks, for ``combine: max``,
each robot's path length in the step (``plen``) and the step's largest
(``stepmax``), raised by conditional effects when a unit finishes; ``next``
and ``finish`` add the weighted step maximum to the total:
``total-cost`` grows by ``wsum`` × every path length and ``wmax`` × every
step's maximum, with ``wsum, wmax`` = 1, 0 under ``sum`` and 0, 1 under
``max`` (static functions in the problem). A plan ends with ``finish``.
"""

from __future__ import annotations

__all__ = ["CLASSICAL_DOMAIN", "NUMERIC_DOMAIN", "domain_text"]

_MOVE = """(forall (?o - item) (when (in ?o {src}) (and (not (in ?o {src})) (in ?o {dst}))))"""

# predicates both variants declare word for word: where robots and objects are
# and the step bookkeeping; then which units, skim sets and members exist
_STATE_PREDICATES = """\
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
    (dstused ?s - site)"""

_UNIT_PREDICATES = """\
    (maysolo ?r - robot)
    (pairunit ?r - robot ?q - robot)
    (maydock ?r - robot ?q - robot)
    (canskim ?r - robot ?q - robot ?m - skimset)
    (anchor ?m - skimset ?a - site)
    (nextmember ?m - skimset ?s - site ?t - site)
    (lastmember ?m - skimset ?s - site)"""

# Drives that cannot lead to a transfer in the step are dropped: to an anchor
# already used in the step (its unit could not act there), and by a robot that
# acted in the step (it could act only in a later step, where the same drive
# costs the same). Every step still serialises (each unit's drives right before
# its transfer), so no optimum is lost; the planner sees fewer interleavings.
_DRIVE_OK = "(not (acted ?r)) (not (srcused ?a)) (not (dstused ?a))"

# The pair unit being gathered, as one atom per role (the robots, the skim
# set, the member reached, the destination, the carried level) rather than one
# atom over all five: at most one pair gathers at a time (``idle``), and with one
# role per atom the translator finds the invariants {idle, gset(m)},
# {idle, gat(s)}, {idle, gdest(d)}, {idle, carry(l)} and encodes each as one
# finite-domain variable; a five-place atom is not an invariant it can
# express, and each of its groundings became a binary variable of its own
# (188 of 210 variables on a four-object instance, which made SymK's BDDs slow).
# ``gather`` and ``pair-finish`` also need ``canskim ?r ?q ?m`` (held for r < q
# only): the robots in the order ``pair-begin``/``dock-begin`` used, so the
# plan names the unit the same way throughout (and no mirrored groundings).
_GATHERING = "(skimming ?r) (skimming ?q) (gset ?m) (gat ?s) (gdest ?d)"
_BEGIN_GATHERING = "(skimming ?r) (skimming ?q) (gset ?m) (gat ?a) (gdest ?d)"
_END_GATHERING = "(not (skimming ?r)) (not (skimming ?q)) (not (gset ?m)) (not (gat ?s)) (not (gdest ?d))"

# the effects of a solo tow, shared by ``tow`` and ``tow-split`` (which adds the
# split's bookkeeping); the first line follows ``(and `` and the next ones are
# indented to line up under it
_CLASSICAL_TOW_EFFECT = f"""\
(not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (not (lev ?a ?la)) (lev ?a ?lz) (not (lev ?d ?ld)) (lev ?d ?ln)
                 {_MOVE.format(src="?a", dst="?d")}
                 (increase (total-cost) (solocost ?a ?d))"""

CLASSICAL_DOMAIN = f"""\
; MOCCT (multi-object collection via cooperative towing), lifted, classical.
; The same file for every instance; the instance is in the problem's :init.
(define (domain mocct)
  (:requirements :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types robot site item level stepno skimset - object)
  (:predicates
{_STATE_PREDICATES}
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
{_UNIT_PREDICATES})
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
                       {_DRIVE_OK})
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (dist ?p ?a))))

  ; a robot whose partner left it in this step (it splits too: split overhead)
  (:action approach-left
    :parameters (?r - robot ?p - site ?a - site)
    :precondition (and (solo ?r) (free ?r) (rat ?r ?p) (road ?p ?a) (leftalone ?r)
                       {_DRIVE_OK})
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (splitdist ?p ?a))))

  ; r leaves its partner q for a solo unit; q waits until r's unit is done
  (:action leave
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (docked ?r ?q) (docked ?q ?r) (maysolo ?r) (free ?r) (free ?q)
                       (rat ?r ?p) (road ?p ?a) {_DRIVE_OK})
    :effect (and (not (docked ?r ?q)) (not (docked ?q ?r)) (pending ?r ?q) (waiting ?q)
                 (not (free ?r)) (not (free ?q)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (splitdist ?p ?a))))

  ; one robot of a docked pair drives to the pair unit's anchor
  (:action approach-docked
    :parameters (?r - robot ?q - robot ?p - site ?a - site)
    :precondition (and (not (= ?r ?q)) (docked ?r ?q) (free ?r) (rat ?r ?p) (road ?p ?a) {_DRIVE_OK})
    :effect (and (not (free ?r)) (not (rat ?r ?p)) (committed ?r ?a)
                 (increase (total-cost) (dist ?p ?a))))

  ; a solo robot tows the bundle at a to d
  (:action tow
    :parameters (?r - robot ?a - site ?d - site ?la - level ?ld - level ?ln - level ?lz - level)
    :precondition (and (not (= ?a ?d)) (solo ?r) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (lev ?a ?la) (nonzero ?la) (solofits ?r ?la) (zero ?lz)
                       (lev ?d ?ld) (plus ?la ?ld ?ln)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and {_CLASSICAL_TOW_EFFECT}))

  ; the same for a robot that left its partner q in this step (q becomes solo)
  (:action tow-split
    :parameters (?r - robot ?q - robot ?a - site ?d - site ?la - level ?ld - level ?ln - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (pending ?r ?q) (waiting ?q) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (lev ?a ?la) (nonzero ?la) (solofits ?r ?la) (zero ?lz)
                       (lev ?d ?ld) (plus ?la ?ld ?ln)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (pending ?r ?q)) (not (waiting ?q)) (solo ?r) (solo ?q) (free ?q) (leftalone ?q)
                 {_CLASSICAL_TOW_EFFECT}))

  ; a docked pair starts skimming the skim set m (anchor a) towards d
  (:action pair-begin
    :parameters (?r - robot ?q - robot ?m - skimset ?a - site ?d - site ?la - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (idle) (docked ?r ?q) (pairunit ?r ?q) (canskim ?r ?q ?m) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a) (not (acted ?r)) (not (acted ?q))
                       (link ?a ?d) (lev ?a ?la) (nonzero ?la) (pairfits ?la) (zero ?lz)
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (idle)) (acted ?r) (acted ?q) (srcused ?a) (dstused ?d)
                 (not (lev ?a ?la)) (lev ?a ?lz) (carry ?la) {_BEGIN_GATHERING}
                 {_MOVE.format(src="?a", dst="?d")}))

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
                 (not (lev ?a ?la)) (lev ?a ?lz) (carry ?la) {_BEGIN_GATHERING}
                 {_MOVE.format(src="?a", dst="?d")}
                 (increase (total-cost) (dockcost))))

  ; the skimming pair gathers the next member t of its skim set
  (:action gather
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?t - site ?d - site
                 ?lc - level ?lt - level ?ln - level ?lz - level)
    :precondition (and (not (= ?r ?q)) (not (= ?t ?d)) (not (= ?s ?t)) {_GATHERING} (canskim ?r ?q ?m)
                       (nextmember ?m ?s ?t) (carry ?lc)
                       (lev ?t ?lt) (nonzero ?lt) (plus ?lc ?lt ?ln) (pairfits ?ln) (zero ?lz)
                       (not (srcused ?t)) (not (dstused ?t)))
    :effect (and (not (gat ?s)) (gat ?t)
                 (not (carry ?lc)) (carry ?ln) (srcused ?t)
                 (not (lev ?t ?lt)) (lev ?t ?lz)
                 {_MOVE.format(src="?t", dst="?d")}))

  ; the pair has gathered its last member: it arrives at d with the bundle
  (:action pair-finish
    :parameters (?r - robot ?q - robot ?m - skimset ?s - site ?a - site ?d - site
                 ?lc - level ?ld - level ?ln - level)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) {_GATHERING} (canskim ?r ?q ?m) (lastmember ?m ?s) (anchor ?m ?a)
                       (committed ?r ?a) (committed ?q ?a)
                       (carry ?lc) (lev ?d ?ld) (plus ?lc ?ld ?ln))
    :effect (and (idle) {_END_GATHERING} (not (carry ?lc))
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
"""


def _numeric_max(robot: str, extra: str) -> str:
    """Conditional effect raising ``stepmax`` to the robot's path length."""
    total = f"(+ (plen {robot}) {extra})"
    return f"(when (> {total} (stepmax)) (assign (stepmax) {total}))"


_NUMERIC_TOW_EFFECT = f"""\
(not (committed ?r ?a)) (rat ?r ?d) (free ?r) (acted ?r)
                 (srcused ?a) (dstused ?d)
                 (increase (mass ?d) (mass ?a)) (increase (num ?d) (num ?a))
                 (assign (mass ?a) 0) (assign (num ?a) 0)
                 {_MOVE.format(src="?a", dst="?d")}
                 {_numeric_max("?r", "(solocost ?a ?d)")}
                 (increase (total-cost) (* (wsum) (solocost ?a ?d)))"""

NUMERIC_DOMAIN = f"""\
; MOCCT (multi-object collection via cooperative towing), lifted, numeric.
; The same file for every instance; the instance is in the problem's :init.
; total-cost = wsum * (sum of all path lengths) + wmax * (sum of the steps' largest path length).
(define (domain mocct-numeric)
  (:requirements :typing :negative-preconditions :equality :conditional-effects :numeric-fluents :action-costs)
  (:types robot site item stepno skimset - object)
  (:predicates
{_STATE_PREDICATES}
    (gathering ?r - robot ?q - robot ?m - skimset ?s - site ?d - site)
    (idle)
    (running)
    (step ?k - stepno)
    (succ ?k - stepno ?k2 - stepno)
    (road ?p - site ?a - site)
    (link ?a - site ?d - site)
{_UNIT_PREDICATES})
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
    :effect (and {_NUMERIC_TOW_EFFECT}))

  (:action tow-split
    :parameters (?r - robot ?q - robot ?a - site ?d - site)
    :precondition (and (not (= ?r ?q)) (not (= ?a ?d)) (running) (pending ?r ?q) (waiting ?q) (committed ?r ?a) (not (acted ?r)) (link ?a ?d)
                       (> (num ?a) 0) (<= (mass ?a) (solocap ?r))
                       (not (srcused ?a)) (not (dstused ?a)) (not (srcused ?d)))
    :effect (and (not (pending ?r ?q)) (not (waiting ?q)) (solo ?r) (solo ?q) (free ?q) (leftalone ?q)
                 {_NUMERIC_TOW_EFFECT}))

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
                 {_MOVE.format(src="?a", dst="?d")}))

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
                 {_MOVE.format(src="?a", dst="?d")}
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
                 {_MOVE.format(src="?t", dst="?d")}))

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
"""


def domain_text(numeric: bool) -> str:
    """The lifted domain (the same text for every instance)."""
    return NUMERIC_DOMAIN if numeric else CLASSICAL_DOMAIN
