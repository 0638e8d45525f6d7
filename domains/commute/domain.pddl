; A wheelchair's way to the office, with time (durations in seconds).
; From home it rolls to the hub (10 s); from the hub either the ramp takes it to the
; office in one slow step (60 s), or the lift in three short ones (3-5 s each).
(define (domain commute)
  (:requirements :strips :typing)
  (:types loc)
  (:predicates (at ?l - loc) (path ?a ?b - loc) (ramp ?a ?b - loc) (lift ?a ?b - loc))
  (:action roll
     :parameters (?a ?b - loc)
     :duration 10
     :precondition (and (at ?a) (path ?a ?b))
     :effect (and (at ?b) (not (at ?a))))
  (:action takeRamp
     :parameters (?a ?b - loc)
     :duration 60
     :precondition (and (at ?a) (ramp ?a ?b))
     :effect (and (at ?b) (not (at ?a))))
  (:action takeLift
     :parameters (?a ?b - loc)
     :duration (3 5)
     :precondition (and (at ?a) (lift ?a ?b))
     :effect (and (at ?b) (not (at ?a)))))
