; medpks010 of the contingent benchmarks (../shared/benchmarks/contingent) with five
; illnesses instead of ten: 13 fluents, few enough for the possible-worlds reference
(define (domain medicalPKS5)
(:requirements :contingent)
(:constants i0 i1 i2 i3 i4 i5 - ILLNESS
            s0 s1 s2 s3 s4 s5 - STAIN)
(:predicates (ndead) (stained) (stain ?i - STAIN) (ill ?i - ILLNESS))

(:action inspect-stain
   :parameters (?i - STAIN)
   :precondition (and (ndead) (stained))
   :observe (stain ?i))

(:action medicate1 :precondition (and (ndead) (ill i1)) :effect (when (ill i1) (ill i0)))
(:action medicate2 :precondition (and (ndead) (ill i2)) :effect (when (ill i2) (ill i0)))
(:action medicate3 :precondition (and (ndead) (ill i3)) :effect (when (ill i3) (ill i0)))
(:action medicate4 :precondition (and (ndead) (ill i4)) :effect (when (ill i4) (ill i0)))
(:action medicate5 :precondition (and (ndead) (ill i5)) :effect (when (ill i5) (ill i0)))

(:action stain
   :parameters ()
   :precondition (ndead)
   :effect (and (stained)
                (when (ill i1) (stain s1)) (when (ill i2) (stain s2))
                (when (ill i3) (stain s3)) (when (ill i4) (stain s4))
                (when (ill i5) (stain s5))))
)
