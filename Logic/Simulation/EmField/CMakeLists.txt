# Logic/Simulation/EmField: the physical EM field distortion model of the built-in simulator
# (README.md here derives it).
emtrust_add_library(emtrust_emfield
  SOURCES
    DipoleField.cc
    FieldMatrix.cc
    MeasuredPose.cc
    PoseSolver.cc
  DEPENDS emtrust_geometry)
# Runs per simulated EM sample, two sensors at 40 Hz at ≥ 50x real time: fixed-size Eigen code
# that gains from -O3 as the Core hot paths do.
target_compile_options(emtrust_emfield PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
