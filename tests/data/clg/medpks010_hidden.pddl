; Hidden true states of benchmarks/contingent/medpks010 (CLG style): the illness.
(:hidden (ill i7))
(:hidden (ill i0))
