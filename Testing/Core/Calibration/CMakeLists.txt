emtrust_add_test(emtrust_calibration_test
  SOURCES
    BendingCalibrationTest.cc
    DualQuaternionTest.cc
    HandEyeCalibrationTest.cc
    HandEyeClosedFormTest.cc
    HandEyeLoopNoiseTest.cc
    HandEyeRefinementTest.cc
    HandEyeTestStations.cc
    HandEyeTransmitterTest.cc
    SingleWallCalibrationTest.cc
    UltrasoundAccuracyTest.cc
  DEPENDS emtrust_calibration emtrust_synthetic)

# Accuracy against OpenCV's hand-eye methods: a test, since accuracy does not depend on the
# machine; the study itself (Testing/Support/HandEyeAccuracy) is shared with the benchmark.
emtrust_add_test(emtrust_handeye_accuracy_test
  SOURCES
    HandEyeAccuracyTest.cc
    HandEyeTestStations.cc
  DEPENDS emtrust_handeye_accuracy)

# Tip axis calibration from the calibration cylinder's two turns (robust 3D circle fits).
emtrust_add_test(emtrust_tipaxis_test
  SOURCES
    TipAxisCalibrationTest.cc
  DEPENDS emtrust_calibration)
