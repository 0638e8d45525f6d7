; Two doors out of a room, each may be broken (an abnormality): a problem with
; several plans of different quality (strength and number of actions conflict).
(define (domain twodoors)
  (:types door)
  (:predicates (open ?d - door) (ab_doopen ?d - door) (out))
  (:action doOpen :parameters (?d - door)
     :effect (when (not (ab_doopen ?d)) (open ?d)))
  (:action senseOpen :parameters (?d - door) :observe (open ?d))
  (:action pass :parameters (?d - door) :precondition (open ?d) :effect (out)))
