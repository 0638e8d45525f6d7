(define (problem paul-avoids-kitchen) (:domain kitchen)
  (:objects bedroom kitchen livingroom bathroom - room)
  (:init
     (road bedroom kitchen) (road kitchen bathroom)
     (road bedroom livingroom) (road livingroom bathroom)
     (at bedroom)
     (not (at kitchen)) (not (at livingroom)) (not (at bathroom)))
  (:goal weak (at bathroom))
  (:maintain (not (at kitchen))))
