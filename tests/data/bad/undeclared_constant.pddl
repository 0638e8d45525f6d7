(define (domain door)
  (:predicates (open ?d))
  (:action look :effect (open x)))
