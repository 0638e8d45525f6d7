; As problem.pddl, with a second door d2 to the bathroom whose state nobody knows.
; Both plans take three steps: fixDoor(d1), doOpen(d1), drive through d1 (strength
; 100: once fixed, d1 is known to open); or doOpen(d2), senseOpen(d2), drive through
; d2 (strength 50: d2 may be broken too).  The seed's order of criteria (11): fewest
; exogenous actions @4 before strength @3, so the plan without maintenance wins.
(define (problem paul-takes-the-other-door) (:domain maintenance)
  (:objects bedroom bathroom - room d1 d2 - door)
  (:init
     (connects d1 bedroom bathroom) (connects d1 bathroom bedroom)
     (connects d2 bedroom bathroom) (connects d2 bathroom bedroom)
     (at bedroom) (not (at bathroom))
     (ab_doopen d1)
     (not (open d1)) (not (mon_open d1)) (not (open d2)) (not (mon_open d2)))
  (:goal weak (at bathroom)))
