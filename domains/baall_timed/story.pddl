; Paul is in the bedroom and wants to get to the bathroom.  Two routes: the short
; one through d1, the corridor and d4; the long one through d2, the office, the
; study, d3, the hallway and d4.
;
;   bedroom -d1- corridor ---- hallway -d4- bathroom
;      |                          |
;      d2                         d3
;      |                          |
;   office ------------------- study
(define (problem paul-to-bathroom-100) (:domain baall)
  (:objects bedroom corridor hallway bathroom office study - room
            d1 d2 d3 d4 - door)
  (:init
     (connects d1 bedroom corridor) (connects d1 corridor bedroom) (beside d1 bedroom) (beside d1 corridor)
     (connects d2 bedroom office)   (connects d2 office bedroom)   (beside d2 bedroom) (beside d2 office)
     (connects d3 study hallway)    (connects d3 hallway study)    (beside d3 study)   (beside d3 hallway)
     (connects d4 hallway bathroom) (connects d4 bathroom hallway) (beside d4 hallway) (beside d4 bathroom)
     (passage corridor hallway) (passage hallway corridor)
     (passage office study) (passage study office)
     (at bedroom)
     (not (at corridor)) (not (at hallway)) (not (at bathroom)) (not (at office)) (not (at study))
     (not (open d1)) (not (open d2)) (not (open d3)) (not (open d4))
     (not (mon_open d1)) (not (mon_open d2)) (not (mon_open d3)) (not (mon_open d4)))
  (:goal weak (at bathroom))
  ; Paul must be in the bathroom within 100 seconds: enough for the long route via d2
  ; and d3 after d1 fails (6 + 88 s), and for re-opening d3 once (6 s more).
  (:deadline (at bathroom) 100))
