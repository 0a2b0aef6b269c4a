# Logic/Core: plain C++17 numerics on Eigen and Ceres, one library per cohesive part.
emtrust_add_library(emtrust_geometry
  SOURCES
    Geometry/InputError.cc
    Geometry/MatrixText.cc
    Geometry/RigidTransform.cc
    Geometry/TransformName.cc
  DEPENDS Eigen3::Eigen)

emtrust_add_library(emtrust_tracking
  SOURCES
    Tracking/DetectionStatistics.cc
    Tracking/Distrust.cc
    Tracking/DistrustMonitor.cc
    Tracking/PoseTrack.cc
    Tracking/RedundancyCorrection.cc
    Tracking/TransformStatus.cc
  DEPENDS emtrust_geometry)
add_subdirectory(Calibration)
