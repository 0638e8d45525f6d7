; A maintenance goal (the seed, "Maintenance Goals"): the wheelchair takes Paul
; from the bedroom to the bathroom, through the kitchen or through the living
; room; both routes have two drives.  The kitchen floor is being mopped, so Paul
; should stay out of the kitchen whenever possible: (:maintain (not (at kitchen))).
; Both plans have strength 100 and two actions; only the m-value (@2) tells them
; apart: through the living room the maintenance goal is known at all 3 nodes
; (m-value 100), through the kitchen at 2 of 3 (66).
(define (domain kitchen)
  (:requirements :typing)
  (:types room)
  (:predicates
     (at ?r - room)
     (road ?from ?to - room))                ; static
  (:action drive
     :parameters (?from ?to - room)
     :precondition (and (at ?from) (road ?from ?to))
     :effect (and (at ?to) (not (at ?from)))))
