; To the office within 100 s.  By the ramp: 2 steps, 70 s; by the lift: 4 steps,
; 25 s at worst.  The planner (shortest horizon first) takes the ramp.
(define (problem commute1)
  (:domain commute)
  (:objects home hub floor1 floor2 office - loc)
  (:init (path home hub) (ramp hub office)
         (lift hub floor1) (lift floor1 floor2) (lift floor2 office)
         (at home) (not (at hub)) (not (at floor1)) (not (at floor2)) (not (at office)))
  (:goal (at office))
  (:deadline (at office) 100))
