# Logic/Core: plain C++17 numerics on Eigen and Ceres, one library per cohesive part.
emtrust_add_library(emtrust_geometry
  SOURCES
    Geometry/BendingModel.cc
    Geometry/InputError.cc
    Geometry/MatrixText.cc
    Geometry/RigidTransform.cc
    Geometry/TransformName.cc
  DEPENDS Eigen3::Eigen)

emtrust_add_library(emtrust_tracking
  SOURCES
    Tracking/ChiSquare.cc
    Tracking/DetectionStatistics.cc
    Tracking/Distrust.cc
    Tracking/DistrustMonitor.cc
    Tracking/PoseTrack.cc
    Tracking/RedundancyCorrection.cc
    Tracking/Roc.cc
    Tracking/TipEstimator.cc
    Tracking/TipModelFit.cc
    Tracking/TransformStatus.cc
  DEPENDS emtrust_geometry
  PRIVATE_DEPENDS Ceres::ceres)
add_subdirectory(Calibration)
add_subdirectory(Temporal)

# The per-EM-sample path lives in these two: Eigen's fixed-size products run about 1.5x faster
# at -O3 than at RelWithDebInfo's -O2 (measured on Isometry3d products), and the files are small.
foreach(hotPath emtrust_geometry emtrust_tracking)
  target_compile_options(${hotPath} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
endforeach()
