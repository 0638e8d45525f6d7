; The door is known to be closed at the start; the goal is to know it open.
(define (problem door1) (:domain door)
  (:objects d1 - door)
  (:init (not (open d1)))
  (:goal weak (open d1)))
