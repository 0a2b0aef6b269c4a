# emtrust_calibration: hand-eye co-calibration of the optical and EM trackers, single-wall
# ultrasound calibration and its accuracy check.
emtrust_add_library(emtrust_calibration
  SOURCES
    BendingCalibration.cc
    CircleFit.cc
    DualQuaternion.cc
    HandEyeCalibration.cc
    HandEyeClosedForm.cc
    HandEyeLoopNoise.cc
    HandEyeRefinement.cc
    HandEyeStation.cc
    HandEyeStaticRefinement.cc
    HandEyeTransmitter.cc
    SingleWallCalibration.cc
    SingleWallInitialisation.cc
    SingleWallObservation.cc
    SingleWallUncertainty.cc
    TipAxisCalibration.cc
    UltrasoundAccuracy.cc
  DEPENDS emtrust_geometry emtrust_tracking
  PRIVATE_DEPENDS Ceres::ceres)
