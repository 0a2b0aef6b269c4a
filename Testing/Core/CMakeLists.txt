emtrust_add_test(emtrust_geometry_test
  SOURCES
    RigidTransformTest.cc
    TransformNameTest.cc
  DEPENDS emtrust_geometry)

emtrust_add_test(emtrust_tracking_test
  SOURCES
    ChiSquareTest.cc
    DetectionStatisticsTest.cc
    DistrustMonitorTest.cc
    DistrustTest.cc
    PoseTrackTest.cc
    RedundancyCorrectionTest.cc
    RocTest.cc
    TipEstimatorTest.cc
    TipModelFitTest.cc
    TipModelSearchTest.cc
  DEPENDS emtrust_tracking emtrust_synthetic)

add_subdirectory(Calibration)
add_subdirectory(Temporal)

emtrust_add_test(emtrust_tracking_allocation_test
  SOURCES
    DistrustMonitorAllocationTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_tracking emtrust_synthetic)
