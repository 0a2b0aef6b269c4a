# Logic/Simulation/World: the magneto-optic world simulator around the EM field model: setup
# configuration, scenarios, trackers with noise and clocks, recordings with ground truth
# (README.md here describes the model and its numbers).
emtrust_add_library(emtrust_world
  SOURCES
    BendingTip.cc
    CalibrationScenarios.cc
    DeviceClock.cc
    FreehandScenario.cc
    Laparoscope.cc
    RandomPosesScenario.cc
    Scenario.cc
    ScenarioGeometry.cc
    SceneState.cc
    StationScenario.cc
    TrackingSequence.cc
    RecordLookup.cc
    TrackingSimulation.cc
    TrueCalibration.cc
    UltrasoundCalibrationScenario.cc
    World.cc
    WorldConfig.cc
    WorldConfigFile.cc
    WorldRandom.cc
  DEPENDS emtrust_emfield emtrust_render emtrust_tracking emtrust_calibration emtrust_plusconfig
          emtrust_sequence
  PRIVATE_DEPENDS tinyxml2::tinyxml2)
# Per-sample simulation runs at many times real time: fixed-size Eigen code, as in EmField.
target_compile_options(emtrust_world PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
