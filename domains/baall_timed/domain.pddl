; The seed's case study with time (encodings/time.lp, `run.py plan --timed`): the same
; domain as domains/baall, plus the duration of each action in seconds (doOpen 5,
; monOpen 1, drive 20, move 10).
;
; The seed's case study (Eppe & Bhatt, "Case Study: Abnormality Aware Wheelchair
; Robot"): an autonomous wheelchair in the Bremen Ambient Assisted Living Lab.
; Doors are opened by the smart home; opening may fail for a reason nobody models
; (the abnormality ab_doopen), and a door may be closed by somebody else at any
; time (the exogenous action exoClosed).  The wheelchair only drives through a
; door whose open state it monitors ("safe" drive, as in the seed).
(define (domain baall)
  (:requirements :typing :conditional-effects)
  (:types room door)
  (:predicates
     (at ?r - room)                          ; the wheelchair (with Paul) is in ?r
     (open ?d - door)
     (ab_doopen ?d - door)                   ; abnormality: opening ?d does not work
     (connects ?d - door ?from ?to - room)   ; static
     (beside ?d - door ?r - room)            ; static: ?d can be reached from ?r
     (passage ?from ?to - room))             ; static: no door in between

  ; The smart home opens a door next to the wheelchair; it may fail.
  (:action doOpen
     :parameters (?d - door ?r - room)
     :duration 5
     :precondition (and (at ?r) (beside ?d ?r))
     :effect (when (not (ab_doopen ?d)) (open ?d)))

  ; Start monitoring the open state of a door next to the wheelchair (the
  ; door's sensor reports it from now on).
  (:action monOpen
     :parameters (?d - door ?r - room)
     :duration 1
     :precondition (and (at ?r) (beside ?d ?r))
     :monitor (open ?d))

  (:action drive
     :parameters (?d - door ?from ?to - room)
     :duration 20
     :precondition (and (at ?from) (connects ?d ?from ?to) (open ?d) (mon_open ?d))
     :effect (and (at ?to) (not (at ?from))))

  (:action move
     :parameters (?from ?to - room)
     :duration 10
     :precondition (and (at ?from) (passage ?from ?to))
     :effect (and (at ?to) (not (at ?from))))

  ; Somebody (Mary) closes a door.
  (:exogenous exoClosed
     :parameters (?d - door)
     :effect (not (open ?d))))
