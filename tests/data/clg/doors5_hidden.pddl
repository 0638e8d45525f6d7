; Hidden true states of benchmarks/contingent/doors5 in the CLG style: one
; (:hidden ...) clause per state, the open door of each column that :init leaves
; open (the oneof groups of columns 2 and 4).
(:hidden (opened p2-1) (opened p4-5))
(:hidden (opened p2-5) (opened p4-1))
(:hidden (opened p2-3) (opened p4-3))
