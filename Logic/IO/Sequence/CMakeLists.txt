# emtrust_sequence: PLUS sequence files (.igs.mha, .igs.nrrd).
