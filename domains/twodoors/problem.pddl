(define (problem leave) (:domain twodoors)
  (:objects d1 d2 - door)
  (:init (not (open d1)) (not (open d2)) (not (out)))
  (:goal weak (out)))
