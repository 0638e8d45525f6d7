; Exogenous actions in plans (the seed, "Exogenous Actions": "one can model an
; exogenous action to fix an abnormality: the controller will notify external
; maintenance personnel about an abnormality and this should trigger fixing").
; The wheelchair's doors as in domains/baall_seed (the smart home opens any door,
; and the door's sensor monitors it from then on); fixDoor is done by maintenance,
; not by the agent, but a plan may ask for it (:requestable).
(define (domain maintenance)
  (:requirements :typing :conditional-effects)
  (:types room door)
  (:predicates
     (at ?r - room)
     (open ?d - door)
     (ab_doopen ?d - door)                   ; abnormality: opening ?d does not work
     (connects ?d - door ?from ?to - room))  ; static

  (:action doOpen
     :parameters (?d - door)
     :effect (and (when (not (ab_doopen ?d)) (open ?d)) (mon_open ?d)))

  (:action senseOpen
     :parameters (?d - door)
     :observe (open ?d))

  (:action drive
     :parameters (?d - door ?from ?to - room)
     :precondition (and (at ?from) (connects ?d ?from ?to) (open ?d) (mon_open ?d))
     :effect (and (at ?to) (not (at ?from))))

  ; Maintenance repairs a door when notified (only a door known to be broken).
  (:exogenous fixDoor
     :parameters (?d - door)
     :precondition (ab_doopen ?d)
     :effect (not (ab_doopen ?d))
     :requestable)

  ; Somebody closes a door (never requested: it only explains surprises).
  (:exogenous exoClosed
     :parameters (?d - door)
     :effect (not (open ?d))))
