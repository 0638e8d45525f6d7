; The seed's case study, as the seed tells it.  Paul is in the bedroom and wants to
; get to the bathroom.  Two routes: the short one through d1 and the corridor (7
; steps: open d1, monitor it, drive through, four moves along the corridor); the
; long one through d2, the office, the library, the gallery, the study, d3 and the
; hallway (12 steps in all when d1 has failed at 0 and 1: open and monitor d2 and
; d3, drive through both, four moves).  No door between the corridor and the
; bathroom (the seed's figure: "remove the door between corr. 1 and bathroom").
;
;   bedroom -d1- corridor - corridor2 - corridor3 - hallway - bathroom
;      |                                               |
;      d2                                              d3
;      |                                               |
;   office - library - gallery ---------------------- study
(define (problem paul-to-bathroom) (:domain baall_seed)
  (:objects bedroom corridor corridor2 corridor3 hallway bathroom
            office library gallery study - room
            d1 d2 d3 - door)
  (:init
     (connects d1 bedroom corridor) (connects d1 corridor bedroom)
     (connects d2 bedroom office)   (connects d2 office bedroom)
     (connects d3 study hallway)    (connects d3 hallway study)
     (passage corridor corridor2)  (passage corridor2 corridor)
     (passage corridor2 corridor3) (passage corridor3 corridor2)
     (passage corridor3 hallway)   (passage hallway corridor3)
     (passage hallway bathroom)    (passage bathroom hallway)
     (passage office library)      (passage library office)
     (passage library gallery)     (passage gallery library)
     (passage gallery study)       (passage study gallery)
     (at bedroom)
     (not (at corridor)) (not (at corridor2)) (not (at corridor3)) (not (at hallway))
     (not (at bathroom)) (not (at office)) (not (at library)) (not (at gallery))
         (not (at study))
     (not (open d1)) (not (open d2)) (not (open d3))
     (not (mon_open d1)) (not (mon_open d2)) (not (mon_open d3)))
  (:goal weak (at bathroom)))
