; The seed's case study as the seed tells it (Eppe & Bhatt, "Case Study:
; Abnormality Aware Wheelchair Robot"; domains/baall is hapx's first telling, in
; which the wheelchair must stand beside a door to have it opened).  The smart home
; opens any door, wherever the wheelchair is, and monitors its open state from then
; on ("Doors d2 and d3 are opened, and their open-states are monitored"); opening may
; fail for a reason nobody models (the abnormality ab_doopen), and a door may be closed by
; somebody else at any time (the exogenous action exoClosed).  The wheelchair only
; drives through a door whose open state is monitored ("safe" drive, as in the seed).
(define (domain baall_seed)
  (:requirements :typing :conditional-effects)
  (:types room door)
  (:predicates
     (at ?r - room)                          ; the wheelchair (with Paul) is in ?r
     (open ?d - door)
     (ab_doopen ?d - door)                   ; abnormality: opening ?d does not work
     (connects ?d - door ?from ?to - room)   ; static
     (passage ?from ?to - room))             ; static: no door in between

  ; The smart home opens a door, anywhere; it may fail.  From then on the door's
  ; sensor reports its open state (mon_open: the seed's pseudo-fluent of monitoring).
  (:action doOpen
     :parameters (?d - door)
     :effect (and (when (not (ab_doopen ?d)) (open ?d)) (mon_open ?d)))

  ; Look at a door's sensor: a plan cannot count on reports that have not come
  ; yet, so it senses the door it will drive through (the report, when it has come,
  ; makes this a sensing of a known fluent).
  (:action senseOpen
     :parameters (?d - door)
     :observe (open ?d))

  (:action drive
     :parameters (?d - door ?from ?to - room)
     :precondition (and (at ?from) (connects ?d ?from ?to) (open ?d) (mon_open ?d))
     :effect (and (at ?to) (not (at ?from))))

  (:action move
     :parameters (?from ?to - room)
     :precondition (and (at ?from) (passage ?from ?to))
     :effect (and (at ?to) (not (at ?from))))

  ; Somebody (Mary) closes a door.
  (:exogenous exoClosed
     :parameters (?d - door)
     :effect (not (open ?d))))
