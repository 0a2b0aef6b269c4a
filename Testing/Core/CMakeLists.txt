emtrust_add_test(emtrust_geometry_test
  SOURCES
    RigidTransformTest.cc
    TransformNameTest.cc
  DEPENDS emtrust_geometry)

emtrust_add_test(emtrust_tracking_test
  SOURCES
    DetectionStatisticsTest.cc
    DistrustMonitorTest.cc
    DistrustTest.cc
    PoseTrackTest.cc
    RedundancyCorrectionTest.cc
  DEPENDS emtrust_tracking emtrust_synthetic)

add_subdirectory(Calibration)
