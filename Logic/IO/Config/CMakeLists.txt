# emtrust_plusconfig: PLUS configuration XML (device sets, CoordinateDefinitions, EMTrust element).
