emtrust_add_test(emtrust_plusconfig_test
  SOURCES
    CalibrationFileTest.cc
    CalibrationSummaryTest.cc
    MatrixTextTest.cc
    PlusConfigurationTest.cc
  DEPENDS emtrust_plusconfig emtrust_synthetic)
