emtrust_add_test(emtrust_calibration_test
  SOURCES
    DualQuaternionTest.cc
    HandEyeClosedFormTest.cc
  DEPENDS emtrust_calibration emtrust_synthetic)
