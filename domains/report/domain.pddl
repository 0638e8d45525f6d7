; Sensing as an exogenous action (the seed, "Exogenous Actions": "Note that sensing is
; also allowed as exogenous action").  The wheelchair has no door sensor of its own;
; the smart home can report whether a door is open when the controller asks for it
; (:exogenous reportOpen ... :observe ... :requestable).  The result comes back as a
; sensing result, and a plan branches on it (tree) or assumes it (path) as on the
; agent's own sensing.  Nothing else senses the doors: without the request there is
; no plan.
(define (domain report)
  (:requirements :typing)
  (:types room door)
  (:predicates
     (at ?r - room)
     (open ?d - door)
     (connects ?d - door ?from ?to - room))  ; static

  (:action drive
     :parameters (?d - door ?from ?to - room)
     :precondition (and (at ?from) (connects ?d ?from ?to) (open ?d))
     :effect (and (at ?to) (not (at ?from))))

  ; The smart home tells whether door ?d is open, when asked.
  (:exogenous reportOpen
     :parameters (?d - door)
     :observe (open ?d)
     :requestable))
