; The seed's door example: opening may fail for an unknown reason (an abnormality),
; sensing tells whether it worked, and postdiction tells whether there was one.
(define (domain door)
  (:types door)
  (:predicates (open ?d - door) (ab_doopen ?d - door))
  (:action doOpen
     :parameters (?d - door)
     :effect (when (not (ab_doopen ?d)) (open ?d)))
  (:action senseOpen
     :parameters (?d - door)
     :observe (open ?d)))
