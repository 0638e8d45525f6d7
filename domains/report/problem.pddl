; Two doors from the bedroom to the office; exactly one of them is open, which one
; is not known.  A strong plan asks the smart home about d1 and drives through
; whichever door is open.
(define (problem which-door) (:domain report)
  (:objects bedroom office - room d1 d2 - door)
  (:init
     (connects d1 bedroom office) (connects d2 bedroom office)
     (at bedroom) (not (at office))
     (oneof (open d1) (open d2)))
  (:goal (at office)))
