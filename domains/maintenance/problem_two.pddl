; Two broken doors on the only way: bedroom -d1- hall -d2- bathroom.  A plan needs
; two requests (fixDoor(d1), fixDoor(d2)); the seed's bound (7a)-(7c) decides at
; which horizon it may have them (with -c exo_mod=3: horizon 5, 5 mod 3 = 2).
(define (problem paul-needs-two-repairs) (:domain maintenance)
  (:objects bedroom hall bathroom - room d1 d2 - door)
  (:init
     (connects d1 bedroom hall) (connects d1 hall bedroom)
     (connects d2 hall bathroom) (connects d2 bathroom hall)
     (at bedroom) (not (at hall)) (not (at bathroom))
     (ab_doopen d1) (ab_doopen d2)
     (not (open d1)) (not (mon_open d1)) (not (open d2)) (not (mon_open d2)))
  (:goal weak (at bathroom)))
