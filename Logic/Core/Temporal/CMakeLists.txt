# emtrust_temporal: time lag between two position streams (temporal calibration, Treece 2003).
emtrust_add_library(emtrust_temporal
  SOURCES
    MotionSignal.cc
    TemporalCalibration.cc
    TransformPath.cc
  DEPENDS emtrust_geometry)
# The lag search runs over ~10^5 samples per lag; -O3 keeps the 5000-frame buffer well in budget.
target_compile_options(emtrust_temporal PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
