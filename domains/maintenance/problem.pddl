; The bathroom door d1 is known to be broken, and it is the only way: no plan
; without maintenance.  (problem_detour.pddl: a second door d2, whose state is not
; known, gives a plan without maintenance, and @4 prefers it.)
(define (problem paul-needs-maintenance) (:domain maintenance)
  (:objects bedroom bathroom - room d1 - door)
  (:init
     (connects d1 bedroom bathroom) (connects d1 bathroom bedroom)
     (at bedroom) (not (at bathroom))
     (ab_doopen d1)
     (not (open d1)) (not (mon_open d1)))
  (:goal weak (at bathroom)))
