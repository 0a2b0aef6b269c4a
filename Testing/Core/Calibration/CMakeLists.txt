emtrust_add_test(emtrust_calibration_test
  SOURCES
    DualQuaternionTest.cc
    HandEyeCalibrationTest.cc
    HandEyeClosedFormTest.cc
    HandEyeLoopNoiseTest.cc
    HandEyeRefinementTest.cc
    HandEyeTestStations.cc
    HandEyeTransmitterTest.cc
  DEPENDS emtrust_calibration emtrust_synthetic)

# Accuracy against OpenCV's hand-eye methods: a test, since accuracy does not depend on the
# machine; HandEyeAccuracy.cc is shared with the benchmark.
emtrust_add_test(emtrust_handeye_accuracy_test
  SOURCES
    HandEyeAccuracy.cc
    HandEyeAccuracyTest.cc
    HandEyeTestStations.cc
  DEPENDS emtrust_calibration emtrust_synthetic ${OpenCV_LIBS})
target_include_directories(emtrust_handeye_accuracy_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
